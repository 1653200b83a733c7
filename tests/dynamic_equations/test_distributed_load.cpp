// Tests of the caller's distributed and tip load (dyn::DistributedLoad, R-ASSY-10): the
// consistent load vector ∫ Nᵀ f dx by 4-point Gauss–Legendre, the tip force and moment, the
// hook on BeamSystem::matrices and its absence. Inputs: the Yuh & Young beam (ρA = 0.018389
// kg/m, EI = 0.098288 N m²), L = 1 m. Expected values: Euler–Bernoulli statics of the uniform
// cantilever (unit-load method, δ = ∫₀^L M(x)(L − x)/EI dx): a load q0 (X/L)^p gives the tip
// deflection 11 q0 L⁴/(120 EI) for p = 1 and 17 q0 L⁴/(336 EI) for p = 4; a tip force P and
// moment Q give P L³/(3EI) + Q L²/(2EI). Hermite cubics are nodally exact for these loads when
// the load vector is exact (integrand degree ≤ 7: exact for the 4-point rule).
#include "data_base/data_base.hpp"
#include "data_base/nested.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/loads.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"
#include "yuh_young_beam.hpp"

#include <cmath>

namespace {

using flexb::testing::kRoundOff;
using flexb::testing::kSolverRoundOff;
using flexb::testing::near;

constexpr double kBeamRhoA = flexb::testing::kYuhYoungRhoA;
constexpr double kBeamEI = flexb::testing::kYuhYoungEI;
constexpr double kLength = 1.0;  // m

flexb::db::Model distributed_cantilever(const int n) {
  flexb::db::ModelSpec s = flexb::db::protruding_beam_spec(n, kBeamRhoA, kBeamEI);
  s.profile = flexb::kin::polynomial(kLength, 0.0, 0.0);
  return flexb::db::Model(s);
}

/// The static tip deflection K Y = F of the stationary cantilever under load.
double distributed_static_tip(const flexb::db::Model& model,
                              const flexb::dyn::DistributedLoad& load) {
  const flexb::dyn::BeamSystem system(model, load);
  flexb::dyn::SystemMatrices m;
  if (!system.matrices(0.0, m).formed()) {
    return NAN;
  }
  const flexb::la::LuSolver lu(m.K);
  const flexb::la::Vector y = lu.solve(m.F);
  return y(model.free_dof(model.node_dof(model.tip_node(), 0)));
}

}  // namespace

// A load q0 (X/L)^p, p = 1 and 4 (integrand N f of degree 4 and 7: exact for the 4-point rule),
// gives the beam-theory tip deflection for any element count (nodally exact); LU round-off:
// kSolverRoundOff. p = 6 (degree 9, beyond the rule) is not exact on one element: the test of
// exactness can fail.
// @req R-ASSY-10
TEST(DistributedLoad, PolynomialLoadsGiveBeamTheoryDeflection) {
  const double q0 = -0.05;  // N/m
  const double scale = q0 * std::pow(kLength, 4) / kBeamEI;
  for (const int n : {1, 3, 8}) {
    const flexb::db::Model m = distributed_cantilever(n);
    const auto linear = [q0](double, const double X) { return q0 * X / kLength; };
    const auto quartic = [q0](double, const double X) { return q0 * std::pow(X / kLength, 4); };
    EXPECT_TRUE(near(distributed_static_tip(m, {linear, {}}), 11.0 / 120.0 * scale,
                     kSolverRoundOff))
        << n;
    EXPECT_TRUE(near(distributed_static_tip(m, {quartic, {}}), 17.0 / 336.0 * scale,
                     kSolverRoundOff))
        << n;
  }
  // p = 6: δ = 7 q0 L⁴/(180 EI); one element misses it by more than 1e-6 (the rule's error on
  // a degree-9 integrand), eight elements (quadrature error O(l⁹) per element) meet it to 1e-6.
  const auto sextic = [q0](double, const double X) { return q0 * std::pow(X / kLength, 6); };
  const double exact = 7.0 / 180.0 * scale;
  EXPECT_FALSE(near(distributed_static_tip(distributed_cantilever(1), {sextic, {}}), exact, 1e-6));
  EXPECT_TRUE(near(distributed_static_tip(distributed_cantilever(8), {sextic, {}}), exact, 1e-6));
}

// A tip force P and a moment Q through the hook give P L³/(3EI) + Q L²/(2EI) at the tip (the
// cubic element is exact for end loads); with a pinned tip the force falls on the constrained
// DOF and is dropped, the moment acts.
// @req R-ASSY-10
TEST(DistributedLoad, TipForceAndMomentGiveBeamTheoryDeflection) {
  const double P = 0.02;
  const double Q = -0.004;
  const flexb::dyn::DistributedLoad tip{
      {}, [P, Q](double) { return flexb::dyn::TipLoad{P, Q}; }};
  for (const int n : {1, 4}) {
    EXPECT_TRUE(near(distributed_static_tip(distributed_cantilever(n), tip),
                     P * kLength * kLength * kLength / (3.0 * kBeamEI) +
                         Q * kLength * kLength / (2.0 * kBeamEI),
                     kSolverRoundOff))
        << n;
  }
  flexb::db::ModelSpec pinned = flexb::db::protruding_beam_spec(4, kBeamRhoA, kBeamEI);
  pinned.profile = flexb::kin::polynomial(kLength, 0.0, 0.0);
  pinned.tip = flexb::db::TipSupport::pinned;
  pinned.effects = flexb::db::implied_effects(pinned);
  const flexb::db::Model model(pinned);
  flexb::la::Vector F = flexb::la::Vector::Zero(model.n_dofs());
  flexb::dyn::add_distributed_load(model, tip, 0.0, {kLength, 0.0, 0.0}, F);
  EXPECT_EQ(F.cwiseAbs().sum(), std::abs(Q));
}

// Absent, the hook forms nothing: an empty DistributedLoad gives M, C, K, F bit for bit equal to
// the system without one (no cost, no change); a load is refused on a nested model (X from the
// wall is defined for the one-region beam from the wall, accepts_distributed_load) and
// add_distributed_load checks F's size.
// @req R-ASSY-10
TEST(DistributedLoad, AbsentFormsNothingAndPreconditionsHold) {
  flexb::db::ModelSpec s = flexb::db::protruding_beam_spec(3, kBeamRhoA, kBeamEI);
  s.profile = flexb::kin::polynomial(0.8, 0.3, 0.5);
  const flexb::db::Model model(s);
  const flexb::dyn::BeamSystem plain(model);
  const flexb::dyn::BeamSystem hooked(model, flexb::dyn::DistributedLoad{});
  flexb::dyn::SystemMatrices a;
  flexb::dyn::SystemMatrices b;
  ASSERT_TRUE(plain.matrices(0.1, a).formed() && hooked.matrices(0.1, b).formed());
  EXPECT_TRUE(a.M == b.M && a.C == b.C && a.K == b.K && a.F == b.F);
  EXPECT_EQ(b.F.cwiseAbs().sum(), 0.0);
  // A constant unit load: F sums the consistent loads, Σ_y-rows ∫ N dx over the free DOFs is
  // L minus the root node's share l/2 (the root y is constrained), to round-off.
  const flexb::dyn::BeamSystem unit(model, {[](double, double) { return 1.0; }, {}});
  ASSERT_TRUE(unit.matrices(0.1, b).formed());
  const double L = 0.8 + 0.3 * 0.1 + 0.5 * 0.01 / 2.0;
  double sum_y = 0.0;
  for (int k = 1; k <= 3; ++k) {
    sum_y += b.F(model.free_dof(model.node_dof(k, 0)));
  }
  EXPECT_TRUE(near(sum_y, L - L / 6.0, kRoundOff));

  flexb::db::NestedSpec nested;
  nested.beam = {kBeamRhoA, kBeamEI};
  nested.envelope = {0.05, 1.5};
  nested.envelope_length = 0.3;
  nested.nested_elements = 2;
  nested.extruding_elements = 2;
  const flexb::db::Model two_regions(flexb::db::nested_beam_spec(nested));
  EXPECT_THROW(flexb::dyn::BeamSystem(two_regions, {[](double, double) { return 1.0; }, {}}),
               flexb::InvalidArgument);
  EXPECT_NO_THROW(flexb::dyn::BeamSystem(two_regions, flexb::dyn::DistributedLoad{}));
  EXPECT_TRUE(flexb::dyn::accepts_distributed_load(model));
  // 49 elements: (1/49)·49 is 1 − 2⁻⁵³ in floating point, still the beam from the wall.
  EXPECT_TRUE(flexb::dyn::accepts_distributed_load(
      flexb::db::Model(flexb::db::protruding_beam_spec(49, kBeamRhoA, kBeamEI))));
  EXPECT_FALSE(flexb::dyn::accepts_distributed_load(two_regions));
  flexb::db::ModelSpec offset = s;  // one region, but its left end is not at the wall
  offset.regions[0].distance_offset = 0.1;
  EXPECT_FALSE(flexb::dyn::accepts_distributed_load(flexb::db::Model(offset)));
  flexb::la::Vector wrong = flexb::la::Vector::Zero(model.n_dofs() + 1);
  EXPECT_THROW(flexb::dyn::add_distributed_load(model, {[](double, double) { return 1.0; }, {}},
                                                0.0, {1.0, 0.0, 0.0}, wrong),
               flexb::InvalidArgument);
}
