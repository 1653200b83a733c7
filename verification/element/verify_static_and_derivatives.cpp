// Verification: the static tip load (exact for the cubic element), and the assembled time
// derivatives Ṁ, Ċ2 along each axial profile of docs/scenes.md against central differences of
// the assembled M and C2.
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb_test_support.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "verification_catalogue/beam_data.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace {

using flexb::db::AxialState;
using flexb::testing::near;

// Yuh & Young's beam (the catalogue's data); the checks hold for any beam.
constexpr double kBeamRhoA = flexb::verify::kYuhYoungRhoA;  // kg/m
constexpr double kBeamEI = flexb::verify::kYuhYoungEI;      // N m²

}  // namespace

// Static tip load P on a cantilever: the exact deflection is a cubic in X, which the Hermite
// cubics reproduce exactly, so the tip deflection is P L³/(3EI) with any element count.
// Tolerance: round-off of an LU solve of a matrix of condition ~ (n L/l)⁴ ≤ 1e7 (kSolverRoundOff
// relative is 100× above it).
// @req R-ASSY-1 R-MODEL-1
TEST(ElementStatic, TipLoadDeflectionIsExactForAnyElementCount) {
  const double L = 1.3;
  const double P = 0.02;  // N
  for (const int n : {1, 2, 3, 7, 12}) {
    flexb::db::ModelSpec spec = flexb::db::protruding_beam_spec(n, kBeamRhoA, kBeamEI);
    const flexb::dyn::BeamSystem sys{flexb::db::Model(spec)};
    flexb::dyn::SystemMatrices out;
    (void)sys.assemble(AxialState{L, 0.0, 0.0}, out);
    flexb::la::Vector f = flexb::la::zeros(sys.n_dofs());
    const flexb::la::Index tip_y = sys.model().free_dof(sys.model().node_dof(sys.model().tip_node(), 0));
    f(tip_y) = P;
    const flexb::la::LuSolver lu(out.K);
    ASSERT_EQ(lu.status(), flexb::la::Status::success);
    const flexb::la::Vector u = lu.solve(f);
    EXPECT_TRUE(near(u(tip_y), P * L * L * L / (3.0 * kBeamEI), flexb::testing::kSolverRoundOff))
        << n << " elements";
    // and the tip slope P L²/(2EI)
    EXPECT_TRUE(near(u(tip_y + 1), P * L * L / (2.0 * kBeamEI), flexb::testing::kSolverRoundOff));
  }
}

namespace {

struct Profile {
  flexb::kin::AxialProfile profile;
  double t;  // instant checked (L̇ ≠ 0 and L̈ ≠ 0 there)
};

/// The axial profiles of docs/scenes.md (kinematic parameters), at instants with L̇, L̈ ≠ 0.
std::vector<Profile> profiles() {
  return {{flexb::kin::polynomial(0.44, 0.008, 0.015), 0.8},       // (4.3), test case 4
          {flexb::kin::smooth_ramp(0.35, 0.7, 1.2, false), 0.4},  // (4.4), simulation 1
          {flexb::kin::parabolic(2.0), 0.3},                      // (4.8)
          {flexb::kin::perturbed(0.5, -0.05, 0.1, 9.0), 0.15}};   // (4.16)
}

double max_abs(const flexb::la::Matrix& a) { return a.cwiseAbs().maxCoeff(); }

}  // namespace

// Along every profile, a root-force model with a tip mass and a pinned tip (all effects that
// enter M and C2), assembled at t ± h: (M(t+h) − M(t−h))/2h = Ṁ(t) and likewise Ċ2, over the
// free and over all DOFs. h = 1e-5 s: truncation h²/6·|M'''| relative to |M|/T³ with the
// profiles' time scales T ≥ 0.1 s is ≤ 2e-6·... ≈ 1e-7; round-off ε|M|/h ≈ 2e-11. Bound 1e-6
// relative to max(|Ṁ|, |M|/1 s): a missing chain-rule term (O(1) relative) fails it.
// @req R-ASSY-2
TEST(ElementAssembly, AssembledTimeDerivativesAgreeWithCentralDifferences) {
  for (const Profile& prof : profiles()) {
    flexb::db::ModelSpec spec = flexb::db::protruding_beam_spec(5, kBeamRhoA, kBeamEI);
    spec.cause = flexb::db::Cause::root_force;
    spec.tip = flexb::db::TipSupport::pinned;
    spec.tip_mass = 0.1 * kBeamRhoA * prof.profile.at(prof.t).L;
    spec.profile = prof.profile;
    spec.effects = flexb::db::implied_effects(spec);
    const flexb::dyn::BeamSystem sys{flexb::db::Model(spec)};
    const double h = 1e-5;
    for (const bool constrained : {true, false}) {
      flexb::dyn::SystemParts p0;
      flexb::dyn::SystemParts pp;
      flexb::dyn::SystemParts pm;
      (void)sys.assemble_parts(prof.profile.at(prof.t), constrained, p0);
      (void)sys.assemble_parts(prof.profile.at(prof.t + h), constrained, pp);
      (void)sys.assemble_parts(prof.profile.at(prof.t - h), constrained, pm);
      const flexb::la::Matrix md = (pp.M - pm.M) / (2.0 * h);
      const flexb::la::Matrix cd = (pp.C2 - pm.C2) / (2.0 * h);
      EXPECT_LE(max_abs(md - p0.M_dot), 1e-6 * std::max(max_abs(p0.M_dot), max_abs(p0.M)))
          << prof.profile.name();
      EXPECT_LE(max_abs(cd - p0.C2_dot), 1e-6 * std::max(max_abs(p0.C2_dot), max_abs(p0.C2)))
          << prof.profile.name();
    }
  }
}
