// A load applied suddenly to a beam at rest, under the error-controlled step (R-INT-3): Yuh &
// Young's test-case beam (ρA = 1 kg/m, EI = 5.345 N m², stationary at L = 0.525 m, 4 elements),
// a tip force P = 0.1 N from t = 0, Rayleigh damping ξ1 = ξ2 = 0.5 (its top modes overdamped).
// Expected values: beam theory's static tip deflection P L³/(3 EI), which the Hermite-cubic
// elements reproduce exactly at the nodes (a cubic is in their span), once the motion has
// decayed: e^(−ξ1 ω1 t) ≈ e^(−29) at t = 2 s (ω1 = 1.875² √(EI/ρA)/L² ≈ 29.5 rad/s).
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "time_integration/time_integration.hpp"

#include "flexb_test_support.hpp"

namespace {

namespace db = flexb::db;
namespace integ = flexb::integ;
namespace la = flexb::la;

constexpr double kL = 0.525;   // m
constexpr double kEI = 5.345;  // N m²
constexpr double kP = 0.1;     // N

integ::Summary sudden_tip_load(const double t_end, double& tip) {
  db::ModelSpec s = db::protruding_beam_spec(4, 1.0, kEI);
  s.profile = flexb::kin::polynomial(kL, 0.0, 0.0);
  s.loads.push_back({4, 0, {}, {kP}});
  s.damping.kind = db::DampingKind::constant_ratios;
  s.damping.xi1 = 0.5;
  s.damping.xi2 = 0.5;
  s.effects = db::implied_effects(s);
  const db::Model model(s);
  const flexb::dyn::BeamSystem system{model};
  integ::Options o;
  o.t_end = t_end;
  o.control = integ::StepControl::error;
  o.tolerance = 1e-6;
  o.dt = 1e-4;
  const integ::Summary r =
      integ::integrate(system, la::zeros(model.n_dofs()), la::zeros(model.n_dofs()), o);
  tip = r.final_state.y(model.free_dof(model.node_dof(4, 0)));
  return r;
}

}  // namespace

// From rest, ‖Y‖∞ after the first step is O(Δt²), so an error measured against it alone is
// large at any Δt (~Δt |M⁻¹C Ÿ_0| / |Ÿ_0|, the overdamped top modes): the step collapsed to
// 2.3e-11 s in 25 rejections. The error rule's scale S includes the loading's static deflection
// ‖K⁻¹F‖∞: the smallest step stays above 1e-6 s (the accepted steps then resolve the top
// modes' transient, ~1/(β_c ω_top²) ≈ 1e-5 s), the run needs fewer than 50 rejections, and the
// beam settles to P L³/(3 EI): to 1e-6 relative (the tolerance; the transient has decayed to
// e^(−29)).
// @req R-INT-3
TEST(SuddenLoad, ErrorControlledStepDoesNotCollapseAtRest) {
  double tip = 0.0;
  const integ::Summary r = sudden_tip_load(2.0, tip);
  ASSERT_EQ(r.status, integ::Status::completed) << r.message;
  EXPECT_GT(r.dt_min, 1e-6);
  EXPECT_LT(r.rejected, 50);
  const double exact = kP * kL * kL * kL / (3.0 * kEI);
  EXPECT_NEAR(tip, exact, 1e-6 * exact);
}
