// Method "auto" (R-INT-23): the choice of method and tolerance for an absolute error target,
// the error scale it is taken relative to, and the achieved tip error of a short run of Yuh &
// Young's test case 1 against a converged reference run.
#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "time_integration/time_integration.hpp"

#include "flexb_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

namespace db = flexb::db;
namespace integ = flexb::integ;
namespace la = flexb::la;

constexpr double kTargetTip = 0.024;  // m, the scenes' initial tip deflection

/// Test case 1 (scenes/ch4-yuh-young-tc1.toml): L = 0.525 − 0.1145 t m, root force, the modal
/// damping (5.13) refitted each instant, Yuh & Young's strip on 2 elements.
db::ModelSpec target_tc1_spec() {
  db::ModelSpec s = db::protruding_beam_spec(2, 0.018389, 0.098288);
  s.cause = db::Cause::root_force;
  s.effects.axial_load = true;
  s.profile = flexb::kin::polynomial(0.525, -0.1145, 0.0);
  s.damping.kind = db::DampingKind::yuh_young;
  s.effects.physical_damping = true;
  return s;
}

/// The tip deflection on the 1 ms grid of a run of options o (output_interval 1 ms).
std::vector<double> target_tip_history(const flexb::dyn::BeamSystem& system, const la::Vector& y0,
                                       integ::Options o, integ::Summary& summary) {
  const db::Model& model = system.model();
  const la::Index tip = model.free_dof(model.node_dof(model.tip_node(), 0));
  o.output_interval = 1e-3;
  std::vector<double> h;
  summary = integ::integrate(system, y0, la::zeros(model.n_dofs()), o,
                             [&](const integ::Sample& s) { h.push_back(s.state.y(tip)); });
  return h;
}

}  // namespace

// The choice for a few targets (pure): Radau IIA's error rule at kTargetCalibration · target/S;
// the ratio target/S clamped to [1e-10, 0.1]; non-positive or non-finite inputs refused.
// Expected values: the rule's definition (docs/integrators.md), exact in floating point up to
// one rounding of the product (tolerance 1e-15 relative).
// @req R-INT-23
TEST(TargetMethod, ChoiceForAFewTargets) {
  for (const double target : {1e-4, 1e-6, 1e-8}) {
    const integ::TargetChoice c = integ::choose_for_target(target, 0.0686);
    EXPECT_EQ(c.method, integ::Method::radau_iia);
    EXPECT_EQ(c.control, integ::StepControl::error);
    EXPECT_NEAR(c.tolerance, integ::kTargetCalibration * target / 0.0686,
                1e-15 * c.tolerance);
  }
  EXPECT_DOUBLE_EQ(integ::choose_for_target(1.0, 0.01).tolerance,
                   integ::kTargetCalibration * integ::kTargetRelativeMax);
  EXPECT_DOUBLE_EQ(integ::choose_for_target(1e-15, 1.0).tolerance,
                   integ::kTargetCalibration * integ::kTargetRelativeMin);
  EXPECT_THROW((void)integ::choose_for_target(0.0, 1.0), flexb::InvalidArgument);
  EXPECT_THROW((void)integ::choose_for_target(NAN, 1.0), flexb::InvalidArgument);
  EXPECT_THROW((void)integ::choose_for_target(1e-6, 0.0), flexb::InvalidArgument);
  integ::Options o;
  o.error_target = -1e-6;
  EXPECT_THROW(integ::check_options(o), flexb::InvalidArgument);
}

// The scale S of the choice is the error rule's: max(‖Y(0)‖∞, the loading's static deflection):
// without loads, the largest DOF of the tip-load shape, a slope 3δ/(2L) = 0.0686 rad at the tip
// of the 0.525 m cantilever (Euler–Bernoulli statics; the cubic element is nodally exact).
// A target DOF outside the system is refused.
// @req R-INT-23
TEST(TargetMethod, ErrorScaleAndTargetDofs) {
  const db::Model model(target_tc1_spec());
  const flexb::dyn::BeamSystem system{model};
  const la::Vector y0 = flexb::dyn::tip_load_shape(model, 0.525, kTargetTip);
  const double s = integ::error_scale(system, y0, 0.0, 0.1);
  EXPECT_NEAR(s, 1.5 * kTargetTip / 0.525, 1e-12);
  EXPECT_EQ(s, y0.cwiseAbs().maxCoeff());
  integ::Options o;
  o.t_end = 0.1;
  o.error_target = 1e-6;
  o.target_dofs = {model.n_dofs()};
  EXPECT_THROW((void)integ::integrate(system, y0, la::zeros(model.n_dofs()), o),
               flexb::InvalidArgument);
}

// Test case 1 on 2 elements over 0.1 s: the tip error of method "auto" at the targets 1e-5 and
// 1e-7 m, against a reference of Radau IIA at a constant 2e-4 s (its error: order 5, about
// 1e-12 m here, from the 1e-4 s reference's 2e-12 m over 1.4 s, docs/integrators.md), lies in
// [0.1, 10] × the target: the fit criterion of R-INT-23 on a short run. The summary names the
// method and tolerance chosen and at least one check run.
// @req R-INT-23
TEST(TargetMethod, AchievedTipErrorWithinTheRangeOfTheTarget) {
  const db::Model model(target_tc1_spec());
  const flexb::dyn::BeamSystem system{model};
  const la::Vector y0 = flexb::dyn::tip_load_shape(model, 0.525, kTargetTip);
  integ::Options ref;
  ref.t_end = 0.1;
  ref.method = integ::Method::radau_iia;
  ref.dt = 2e-4;
  integ::Summary rs;
  const std::vector<double> reference = target_tip_history(system, y0, ref, rs);
  ASSERT_EQ(rs.status, integ::Status::completed) << rs.message;
  const la::Index tip = model.free_dof(model.node_dof(model.tip_node(), 0));
  for (const double target : {1e-5, 1e-7}) {
    integ::Options o;
    o.t_end = 0.1;
    o.dt = 1e-6;
    o.error_target = target;
    o.target_dofs = {tip};
    integ::Summary r;
    const std::vector<double> h = target_tip_history(system, y0, o, r);
    ASSERT_EQ(r.status, integ::Status::completed) << r.message;
    ASSERT_EQ(h.size(), reference.size());
    double err = 0.0;
    for (std::size_t k = 0; k < h.size(); ++k) {
      err = std::max(err, std::abs(h[k] - reference[k]));
    }
    EXPECT_GE(err, 0.1 * target) << target;
    EXPECT_LE(err, 10.0 * target) << target;
    EXPECT_EQ(r.method, integ::Method::radau_iia);
    EXPECT_GE(r.target_runs, 2);
    EXPECT_LE(r.target_estimate, integ::kTargetAccept * target);
    EXPECT_GT(r.error_scale, 0.0);
  }
}
