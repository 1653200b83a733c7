// Driver test of the invariants module. Test plan: identities against the assembled system
// matrices of dynamic equations — the quadrature energy equals the discrete (4.5) built from
// M, K, K1, C2 for random states, stationary and moving; the transverse momentum rate equals the
// consistent root reaction when the free rows are in equilibrium (Ÿ from M Ÿ = −C Ẏ − K Y); the
// time derivative along the trajectory is checked against a closed-form case (a rigid-body-like
// state whose integral is linear in t); contract violations name the argument.
#include "invariants/invariants.hpp"

#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "data_base/nested.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb_test_support.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <cmath>

namespace inv = flexb::inv;
namespace db = flexb::db;
namespace la = flexb::la;
namespace kin = flexb::kin;

namespace {

// Yuh–Young's aluminium strip (SRS Sec. 5.3.1): EI/ρA = 5.345 m⁴/s².
constexpr double kRhoA = 0.018389;
constexpr double kEI = 0.098288;

db::Model beam(const int n, const kin::AxialProfile& profile, const db::Cause cause,
               const double tip_mass = 0.0) {
  db::ModelSpec spec = db::protruding_beam_spec(n, kRhoA, kEI);
  spec.profile = profile;
  spec.cause = cause;
  spec.tip_mass = tip_mass;
  spec.effects = db::implied_effects(spec);
  return db::Model(spec);
}

/// The discrete energy (4.5): ½ẎᵀMẎ + ½YᵀK1Y + ½YᵀC1Ẏ + ½ẎᵀC2Y + ½YᵀKY, C1 = C2ᵀ.
double discrete_energy(const db::Model& model, const double t, const la::Vector& y,
                       const la::Vector& v) {
  const flexb::dyn::BeamSystem sys(model);
  flexb::dyn::SystemParts p;
  (void)sys.assemble_parts(model.axial_state(t), true, p);
  return 0.5 * v.dot(p.M * v) + 0.5 * y.dot(p.K1 * y) + v.dot(p.C2 * y) + 0.5 * y.dot(p.K * y);
}

la::Vector equilibrium_acceleration(const db::Model& model, const double t, const la::Vector& y,
                                    const la::Vector& v) {
  const flexb::dyn::BeamSystem sys(model);
  flexb::dyn::SystemMatrices m;
  EXPECT_TRUE(sys.matrices(t, m).formed());
  const la::LuSolver lu(m.M);
  return lu.solve(la::Vector(m.F - m.C * v - m.K * y));
}

}  // namespace

// The quadrature energy is the discrete energy (4.5) of the model's own matrices: an identity
// (both integrate the same degree-6 polynomials exactly), to round-off.
// @req R-INV-1
TEST(Invariants, EnergyEqualsDiscreteFormOfSystemMatrices) {
  for (const auto& profile : {kin::polynomial(0.6, 0.0, 0.0), kin::polynomial(0.525, -0.1145, 0.0),
                              kin::polynomial(0.44, 0.8, 1.5)}) {
    for (const double tip : {0.0, 0.002}) {
      const db::Model model = beam(4, profile, db::Cause::root_force, tip);
      const la::Vector y = 0.01 * la::Vector::Random(model.n_dofs());
      const la::Vector v = 0.1 * la::Vector::Random(model.n_dofs());
      const double t = 0.3;
      const double e = inv::energy(model, inv::StateView{t, y, v, v});
      EXPECT_TRUE(flexb::testing::near(e, discrete_energy(model, t, y, v), 1e-12));
      EXPECT_GT(e, 0.0);
    }
  }
}

// The same identity for a nested beam (Sec. 4.3, Fig. 4.20: left, nested, extruding regions and
// the simply-supported envelope sharing the nested nodes) and for the cantilevered envelope of
// Sec. 5.2.3, moving, with a tip mass on the right or on the left tip: the energy sums every
// region and the envelope, and the mass at whichever free end carries it. Round-off (1e-12
// relative: 24 DOFs of sums of O(1) terms).
// @req R-INV-1 R-NEST-3
TEST(Invariants, NestedEnergyEqualsDiscreteForm) {
  for (const auto support : {db::EnvelopeSupport::simply_supported, db::EnvelopeSupport::cantilever}) {
    for (const int tip_end : {-1, 0}) {  // the mass on the right (last node) or the left tip
      if (tip_end == 0 && support == db::EnvelopeSupport::cantilever) {
        continue;  // no left tip
      }
      db::NestedSpec n;
      n.support = support;
      n.beam = {kRhoA, kEI};
      n.envelope = {0.0396, 0.985};
      n.envelope_length = 0.3;
      n.beam_length = 1.7;
      db::ModelSpec spec = db::nested_beam_spec(n);
      spec.profile = kin::smooth_ramp(0.35, 0.7, 1.2, false);
      spec.cause = db::Cause::root_force;
      spec.tip_node = tip_end;
      spec.tip_mass = 0.002;
      spec.effects = db::implied_effects(spec);
      const db::Model model(spec);
      const la::Vector y = 0.01 * la::Vector::Random(model.n_dofs());
      const la::Vector v = 0.1 * la::Vector::Random(model.n_dofs());
      const double t = 0.4;
      const double e = inv::energy(model, inv::StateView{t, y, v, v});
      EXPECT_TRUE(flexb::testing::near(e, discrete_energy(model, t, y, v), 1e-12))
          << e << " vs " << discrete_energy(model, t, y, v);
      EXPECT_EQ(inv::deflection(model, y, db::free_ends(model).right),
                y(model.free_dof(model.node_dof(model.n_nodes() - 1, 0))));
    }
  }
}

// For the FE model the rate of transverse momentum is the consistent root reaction when the
// free rows are in equilibrium (rigid translation leaves the Lagrangian (3.19) unchanged), for
// extrusion, retraction, acceleration and a tip mass. Tolerance 1e-9 relative: the Richardson-
// extrapolated central difference leaves O(ε⁴) ≈ 1e-14 from the coefficients and a round-off of
// ~1e-16·|P|/ε ≈ 1e-10 of the rate (measured without Richardson: 6e-9 at ε = 1e-6, falling as ε²).
// @req R-INV-3
TEST(Invariants, MomentumRateEqualsConsistentRootReaction) {
  for (const auto& profile : {kin::polynomial(0.525, -0.1145, 0.0), kin::polynomial(0.5, 10.0, 9.81),
                              kin::smooth_ramp(0.35, 0.7, 0.2, false)}) {
    for (const auto cause : {db::Cause::root_force, db::Cause::acceleration_field}) {
      const db::Model model = beam(4, profile, cause, cause == db::Cause::root_force ? 0.001 : 0.0);
      const la::Vector y = 0.01 * la::Vector::Random(model.n_dofs());
      const la::Vector v = 0.1 * la::Vector::Random(model.n_dofs());
      const double t = 0.05;
      const la::Vector a = equilibrium_acceleration(model, t, y, v);
      const inv::Balance b = inv::transverse_momentum(model, inv::StateView{t, y, v, a});
      const double r = inv::root_reaction(model, inv::StateView{t, y, v, a});
      EXPECT_TRUE(flexb::testing::near(b.lhs, r, 1e-9, 1e-12 * std::abs(b.integral)))
          << b.lhs << " vs " << r;
    }
  }
}

namespace {

/// The model of beam() with Yuh–Young's damping (5.13): C_p = α_c M + β_c K refitted at L(t).
db::Model damped_beam(const kin::AxialProfile& profile) {
  db::ModelSpec spec = db::protruding_beam_spec(4, kRhoA, kEI);
  spec.profile = profile;
  spec.cause = db::Cause::root_force;
  spec.damping.kind = db::DampingKind::yuh_young;
  spec.effects = db::implied_effects(spec);
  return db::Model(spec);
}

/// The invariants' options with the Rayleigh coefficients the system fits at t.
inv::Options damping_of(const db::Model& model, const double t) {
  const flexb::dyn::BeamSystem sys(model);
  flexb::dyn::SystemParts parts;
  const flexb::dyn::FormedTerms f = sys.assemble_parts(model.axial_state(t), true, parts);
  inv::Options o;
  o.alpha_c = f.alpha_c;
  o.beta_c = f.beta_c;
  return o;
}

}  // namespace

// The damping terms (interfaces/invariants.md). On a stationary beam (L̇ = l̇ = ḋ = 0) the test
// function Y_t is N Ẏ itself, so the damping's power on (2.41) is the discrete dissipation
// −ẎᵀC_pẎ = −(α_c ẎᵀMẎ + β_c ẎᵀKẎ) of the assembled matrices, and on (2.35) it is −α_c P (k
// annihilates a rigid translation; P = ∫ρA NẎ dX). Both to round-off (1e-12 relative: the same
// degree-6 integrands, exactly integrated). On moving beams (retraction, extrusion with
// acceleration) with Ÿ from the damped equations (C_p in the free rows), dP/dt equals the damped
// root reaction plus D_P to the 1e-9 of R-INV-3's identity (same central difference); without
// D_P it misses by more than 1e-4 of the rate. A negative α_c or β_c is refused by name.
// @req R-INV-5
TEST(Invariants, DampingTermsAreTheDiscreteDissipation) {
  const db::Model still = damped_beam(kin::polynomial(0.6, 0.0, 0.0));
  const la::Vector y = 0.01 * la::Vector::Random(still.n_dofs());
  const la::Vector v = 0.1 * la::Vector::Random(still.n_dofs());
  const inv::Options o = damping_of(still, 0.1);
  ASSERT_GT(o.alpha_c, 0.0);
  ASSERT_GT(o.beta_c, 0.0);
  const flexb::dyn::BeamSystem sys(still);
  flexb::dyn::SystemParts parts;
  (void)sys.assemble_parts(still.axial_state(0.1), true, parts);
  const double dissipation = o.alpha_c * v.dot(parts.M * v) + o.beta_c * v.dot(parts.K * v);
  const la::Vector a = equilibrium_acceleration(still, 0.1, y, v);
  const inv::Balance h = inv::hamiltonian_tt(still, inv::StateView{0.1, y, v, a}, o);
  EXPECT_TRUE(flexb::testing::near(h.damping, -dissipation, flexb::testing::kRoundOff));
  const inv::Balance p = inv::transverse_momentum(still, inv::StateView{0.1, y, v, a}, o);
  EXPECT_TRUE(flexb::testing::near(p.damping, -o.alpha_c * p.integral, flexb::testing::kRoundOff));
  for (const auto& profile : {kin::polynomial(0.525, -0.1145, 0.0), kin::polynomial(0.5, 1.0, 9.81)}) {
    const db::Model model = damped_beam(profile);
    const double t = 0.05;
    const inv::Options od = damping_of(model, t);
    const la::Vector am = equilibrium_acceleration(model, t, y, v);
    const inv::StateView x{t, y, v, am};
    const inv::Balance b = inv::transverse_momentum(model, x, od);
    const double r = inv::root_reaction(model, x, od);
    EXPECT_TRUE(flexb::testing::near(b.lhs, r + b.damping, 1e-9, 1e-12 * std::abs(b.integral)))
        << b.lhs << " vs " << r + b.damping;
    EXPECT_FALSE(flexb::testing::near(b.lhs, inv::root_reaction(model, x), 1e-4));
  }
  inv::Options bad;
  bad.alpha_c = -1.0;
  using flexb::testing::throws_with;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::hamiltonian_tt(still, inv::StateView{0.1, y, v, a}, bad); }, "alpha_c"));
  bad = {};
  bad.beta_c = NAN;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::root_reaction(still, inv::StateView{0.1, y, v, a}, bad); }, "beta_c"));
}

// The derivative along the trajectory: for a state whose nodal values move with constant
// velocity on a stationary beam, P = ∫ρA (N Ẏ) dX is constant (Ÿ = 0) and Q grows linearly.
// Both sides of both balances are checked: the left-hand sides dP/dt, dQ/dt against these
// closed forms, the right-hand sides against the boundary terms evaluated by hand from the root
// element's Hermite cubic (l = L/3, root clamped, nodal values y1, θ1 at X = l):
// Y_XX(0) = 6y1/l² − 2θ1/l, Y_XXX(0) = −12y1/l³ + 6θ1/l²; (4.7): dP/dt = EI Y_XXX(0) (the
// root shear, the tip being free); (4.6): dQ/dt = ½ρA w²|tip − ½EI Y_XX(0)², w = Ẏ (L̇ = 0).
// Tolerances: round-off of a few products (1e-12 relative) for the right-hand sides; 1e-8
// relative for dQ/dt (the central difference in t of R-INV-3's test, O(ε²) with ε = 1e-6).
// @req R-INV-2 R-INV-3
TEST(Invariants, TrajectoryDerivativeOfKnownCases) {
  const db::Model model = beam(3, kin::polynomial(0.9, 0.0, 0.0), db::Cause::acceleration_field);
  const la::Vector y = 0.01 * la::Vector::Random(model.n_dofs());
  const la::Vector v = 0.1 * la::Vector::Random(model.n_dofs());
  const la::Vector a = la::zeros(model.n_dofs());
  const inv::Balance p = inv::transverse_momentum(model, inv::StateView{0.0, y, v, a});
  EXPECT_NEAR(p.lhs, 0.0, 1e-9 * std::abs(p.integral) + 1e-15);
  const double l = 0.9 / 3.0;
  const double y1 = y(model.free_dof(model.node_dof(1, 0)));
  const double th1 = y(model.free_dof(model.node_dof(1, 1)));
  const double y_xx0 = 6.0 * y1 / (l * l) - 2.0 * th1 / l;
  const double y_xxx0 = -12.0 * y1 / (l * l * l) + 6.0 * th1 / (l * l);
  EXPECT_TRUE(flexb::testing::near(p.rhs, kEI * y_xxx0, 1e-12)) << p.rhs << " vs " << kEI * y_xxx0;
  // Q = ∫ρA (NẎ)(N'Y) dX: d/dt = ∫ρA (NẎ)(N'Ẏ) dX exactly (Ÿ = 0, stationary).
  const inv::Balance q = inv::tangential_momentum(model, inv::StateView{0.0, y, v, a});
  const inv::Balance q_rate_as_integral =
      inv::tangential_momentum(model, inv::StateView{0.0, v, v, a});
  EXPECT_TRUE(flexb::testing::near(q.lhs, q_rate_as_integral.integral, 1e-8));
  const double w_tip = v(model.free_dof(model.node_dof(model.tip_node(), 0)));
  const double q_rhs = 0.5 * kRhoA * w_tip * w_tip - 0.5 * kEI * y_xx0 * y_xx0;
  EXPECT_TRUE(flexb::testing::near(q.rhs, q_rhs, 1e-12)) << q.rhs << " vs " << q_rhs;
  // Stationary: H_tt = E, and the right-hand side of (2.41) vanishes with L̇ = 0.
  const inv::Balance h = inv::hamiltonian_tt(model, inv::StateView{0.0, y, v, a});
  EXPECT_TRUE(flexb::testing::near(h.integral, inv::energy(model, inv::StateView{0.0, y, v, a}),
                                   1e-12));
  EXPECT_EQ(h.rhs, 0.0);
}

// The tip deflection is the tip node's y; contract violations name the argument.
// @req R-INV-1 R-ERR-1
TEST(Invariants, TipDeflectionAndContracts) {
  const db::Model model = beam(2, kin::polynomial(1.0, 0.0, 0.0), db::Cause::acceleration_field);
  la::Vector y = la::zeros(model.n_dofs());
  y(model.free_dof(model.node_dof(model.tip_node(), 0))) = 0.024;
  EXPECT_EQ(inv::tip_deflection(model, y), 0.024);
  using flexb::testing::throws_with;
  const la::Vector bad = la::zeros(3);
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::tip_deflection(model, bad); }, "y.size() = 3"));
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::energy(model, inv::StateView{0.0, bad, bad, bad}); }, "y.size()"));
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::energy(model, inv::StateView{0.0, y, bad, bad}); }, "v.size()"));
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::transverse_momentum(model, inv::StateView{0.0, y, y, bad}); }, "a.size()"));
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::root_reaction(model, inv::StateView{0.0, y, y, bad}); }, "a.size()"));
  inv::Options o;
  o.epsilon = 0.0;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::tangential_momentum(model, inv::StateView{0.0, y, y, y}, o); }, "epsilon"));
  o = {};
  o.quadrature_points = 11;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::energy(model, inv::StateView{0.0, y, y, y}, o); }, "quadrature_points"));
  db::ModelSpec pinned = db::protruding_beam_spec(2, kRhoA, kEI);
  pinned.tip = db::TipSupport::pinned;
  pinned.profile = kin::polynomial(1.0, 0.0, 0.0);
  pinned.effects = db::implied_effects(pinned);
  const db::Model pm(pinned);
  const la::Vector yp = la::zeros(pm.n_dofs());
  EXPECT_EQ(inv::energy(pm, inv::StateView{0.0, yp, yp, yp}), 0.0);  // any supports
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::transverse_momentum(pm, inv::StateView{0.0, yp, yp, yp}); }, "free tip"));
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)inv::deflection(model, y, model.n_nodes()); }, "node = 3"));
}

// Fewer quadrature points than the integrands' degree need give a different (inexact) energy;
// 4 and 6 points agree to round-off (degree 6 is integrated exactly from 4 points on).
// @req R-INV-1
TEST(Invariants, QuadratureIsExactFromFourPoints) {
  const db::Model model = beam(4, kin::polynomial(0.525, -0.1145, 0.0), db::Cause::root_force);
  const la::Vector y = 0.01 * la::Vector::Random(model.n_dofs());
  const la::Vector v = 0.1 * la::Vector::Random(model.n_dofs());
  inv::Options o4;
  inv::Options o6;
  o6.quadrature_points = 6;
  inv::Options o1;
  o1.quadrature_points = 1;
  const inv::StateView x{0.2, y, v, v};
  EXPECT_TRUE(flexb::testing::near(inv::energy(model, x, o4), inv::energy(model, x, o6), 1e-13));
  EXPECT_FALSE(flexb::testing::near(inv::energy(model, x, o1), inv::energy(model, x, o6), 1e-6));
}
