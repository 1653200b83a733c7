// Time responses of the nested beam of Sec. 4.3 (Fig. 4.20): L_B = 1.7 m, L_E = 0.3 m,
// 4 + 4 + 4 + 4 elements, the profile of Yuh & Young's simulation 1 (smooth ramp (4.4),
// L0 = 0.35 m, c = 0.7 m, τ = 1.2 s), root force, 0.024 m initial deflection of each tip (the
// static shape of a tip force), no physical damping (the rigid-wall runs' modal damping (5.13)
// refers to one cantilever; undamped runs compare the structures alone).
// Expected values: the rigid-wall runs of simulation 1 (extruding right tip) and simulation 3
// (L0 = 1.05 m, c = −0.7 m: the retracting left tip), 4 elements each, same step (Sec. 4.3:
// "this configuration gives us Yuh and Young's first and third simulations simultaneously").
#include "data_base/data_base.hpp"
#include "data_base/nested.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "time_integration/time_integration.hpp"

#include "flexb_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

namespace db = flexb::db;
namespace integ = flexb::integ;
namespace la = flexb::la;

constexpr db::Section kBeam{0.018389, 0.098288};
constexpr double kTip = 0.024;  // m


/// Tip deflections at the nodes, every 10 ms (constant step 1e-3 s lands on the samples), up to
/// t_end (s; the profile's τ = 1.2 s unless a test needs less).
std::vector<std::vector<double>> run(const db::ModelSpec& spec, const std::vector<int>& nodes,
                                     const double t_end = 1.2) {
  const db::Model model(spec);
  const flexb::dyn::BeamSystem system{model};
  const double L0 = spec.profile->at(0.0).L;
  integ::Options o;
  o.t_end = t_end;
  o.dt = 1e-3;
  o.output_interval = 0.01;
  std::vector<std::vector<double>> out(nodes.size());
  const auto r = integ::integrate(
      system, flexb::dyn::tip_load_shape(model, L0, kTip, nodes), la::zeros(model.n_dofs()), o,
      [&](const integ::Sample& s) {
        for (std::size_t i = 0; i < nodes.size(); ++i) {
          out[i].push_back(s.state.y(model.free_dof(model.node_dof(nodes[i], 0))));
        }
      });
  EXPECT_EQ(r.status, integ::Status::completed) << r.message;
  return out;
}

db::ModelSpec rigid_wall(const double L0, const double c) {
  db::ModelSpec s = db::protruding_beam_spec(4, kBeam.rho_A, kBeam.EI);
  s.cause = db::Cause::root_force;
  s.effects.axial_load = true;
  s.profile = flexb::kin::smooth_ramp(L0, c, 1.2, false);
  return s;
}

db::ModelSpec nested(const db::Section& envelope) {
  db::NestedSpec n;
  n.support = db::EnvelopeSupport::simply_supported;
  n.beam = kBeam;
  n.envelope = envelope;
  n.envelope_length = 0.3;
  n.beam_length = 1.7;
  db::ModelSpec s = db::nested_beam_spec(n);
  s.cause = db::Cause::root_force;
  s.effects.axial_load = true;
  s.profile = flexb::kin::smooth_ramp(0.35, 0.7, 1.2, false);
  return s;
}

double max_abs(const std::vector<double>& a) {
  double m = 0.0;
  for (const double x : a) {
    m = std::max(m, std::abs(x));
  }
  return m;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    m = std::max(m, std::abs(a[i] - b[i]));
  }
  return m;
}

/// The time of the first downward zero crossing after t = 0 (s), from the 10 ms samples.
double first_crossing(const std::vector<double>& y) {
  for (std::size_t i = 1; i < y.size(); ++i) {
    if (y[i - 1] > 0.0 && y[i] <= 0.0) {
      return 0.01 * (static_cast<double>(i) - 1.0 + y[i - 1] / (y[i - 1] - y[i]));
    }
  }
  return -1.0;
}

}  // namespace

// An envelope made rigid (EI_E = 10⁶ EI) reproduces the rigid-wall runs: the extruding right
// tip follows simulation 1 and the retracting left tip simulation 3 to 1 % of their amplitude
// (the residual is the envelope's compliance, O(10⁻⁶), and its stiff modes' share of the
// initial shape).
// @req R-NEST-3
TEST(NestedRuns, RigidEnvelopeReproducesSimulations1And3) {
  const auto both = run(nested({kBeam.rho_A, 1e6 * kBeam.EI}), {12, 0});
  const auto sim1 = run(rigid_wall(0.35, 0.7), {4});
  const auto sim3 = run(rigid_wall(1.05, -0.7), {4});
  ASSERT_EQ(both[0].size(), sim1[0].size());
  EXPECT_LT(max_difference(both[0], sim1[0]), 0.01 * max_abs(sim1[0]));
  EXPECT_LT(max_difference(both[1], sim3[0]), 0.01 * max_abs(sim3[0]));
}

// The flexibility of the envelope lowers the frequency (Sec. 4.3, conclusion 2: period
// elongation, Figs. 4.22, 4.23): the first zero crossing of each tip comes later with the soft
// envelope than with the stiff one, and later with the stiff one than with the rigid one.
// Envelopes: the sections inferred from Table 5.3 (docs/nested-envelope-fit.md).
// @req R-NEST-3
TEST(NestedRuns, SofterEnvelopeLengthensThePeriod) {
  const auto rigid = run(nested({kBeam.rho_A, 1e6 * kBeam.EI}), {12, 0});
  const auto stiff = run(nested({0.326, 63.5}), {12, 0});
  const auto soft = run(nested({0.0396, 0.985}), {12, 0});
  for (std::size_t tip = 0; tip < 2; ++tip) {
    EXPECT_GT(first_crossing(stiff[tip]), first_crossing(rigid[tip])) << tip;
    EXPECT_GT(first_crossing(soft[tip]), first_crossing(stiff[tip])) << tip;
  }
}

// The hard case of Sec. 4.3: with the stiff envelope the thesis's jerk rule chose steps "many
// orders of magnitude smaller than necessary". The error-controlled step (tolerance 1e-3, the
// thesis's modal damping (5.13) on both structures) completes with a smallest step no smaller
// than 10⁻³ of the rigid-wall simulation 1's under the same control.
// @req R-NEST-3
TEST(NestedRuns, StiffEnvelopeKeepsTheErrorControlledStep) {
  const auto adaptive = [](db::ModelSpec s, const std::vector<int>& nodes) {
    s.damping.kind = db::DampingKind::yuh_young;
    s.effects.physical_damping = true;
    const db::Model model(s);
    const flexb::dyn::BeamSystem system{model};
    integ::Options o;
    o.t_end = 1.2;
    o.control = integ::StepControl::error;
    o.tolerance = 1e-3;
    o.dt = 1e-4;
    const double L0 = s.profile->at(0.0).L;
    return integ::integrate(system, flexb::dyn::tip_load_shape(model, L0, kTip, nodes),
                            la::zeros(model.n_dofs()), o);
  };
  const auto stiff = adaptive(nested({0.326, 63.5}), {12, 0});
  const auto wall = adaptive(rigid_wall(0.35, 0.7), {4});
  ASSERT_EQ(stiff.status, integ::Status::completed) << stiff.message;
  ASSERT_EQ(wall.status, integ::Status::completed) << wall.message;
  EXPECT_GE(stiff.dt_min, 1e-3 * wall.dt_min);
}

// Sec. 4.3, Figs. 4.22, 4.23: "tip masses to the extruding right-hand and retracting left-hand
// tips (one at a time)", each 10 % of its part's mass at t = 0 (right: 0.35 m, left: L_B − L0 −
// L_E = 1.05 m). A mass on an end lowers that end's frequency: with the stiff envelope, the tip
// carrying the mass crosses zero later than without it, and later than it would with the
// mass on the other end (the other tip's frequency moves less: the envelope couples the parts).
// The crossings come from the 10 ms samples, interpolated linearly (first_crossing).
// @req R-NEST-3
TEST(NestedRuns, TipMassOnEitherEndSlowsThatEnd) {
  const db::NestedSpec ns = [] {
    db::NestedSpec n;
    n.support = db::EnvelopeSupport::simply_supported;
    n.beam = kBeam;
    n.envelope = {0.326, 63.5};
    n.envelope_length = 0.3;
    n.beam_length = 1.7;
    return n;
  }();
  constexpr double kSpan = 0.4;  // s: both tips' first crossings (≤ 0.28 s) lie within it
  const auto with_mass = [&](const bool left) {
    db::ModelSpec s = nested(ns.envelope);
    s.tip_mass = 0.1 * kBeam.rho_A * (left ? 1.05 : 0.35);
    s.tip_node = left ? db::left_tip_node(ns) : -1;
    s.effects.tip_mass = true;
    return run(s, {12, 0}, kSpan);
  };
  const auto none = run(nested(ns.envelope), {12, 0}, kSpan);
  const auto right = with_mass(false);
  const auto left = with_mass(true);
  EXPECT_GT(first_crossing(right[0]), first_crossing(none[0]));
  EXPECT_GT(first_crossing(left[1]), first_crossing(none[1]));
  EXPECT_GT(first_crossing(right[0]), first_crossing(left[0]));
  EXPECT_GT(first_crossing(left[1]), first_crossing(right[1]));
}

// Fig. 4.24: a transverse field a_Y = −1 m/s² on both beams raises the retracting left tip's
// amplitude beyond that without the field (Fig. 4.23), with either envelope. The field's static
// sag of the 1.05 m left part, ρA a_Y L⁴/(8EI) ≈ 28 mm at t = 0 (shrinking as L⁴ while the part
// retracts), is released from the same initial shape; the amplitude is the largest |y|.
// @req R-LOAD-2
TEST(NestedRuns, FieldRaisesTheRetractingTipAmplitude) {
  for (const db::Section& e : {db::Section{0.326, 63.5}, db::Section{0.0396, 0.985}}) {
    db::ModelSpec with = nested(e);
    with.field_y = -1.0;
    with.effects.transverse_field = true;
    const auto plain = run(nested(e), {12, 0});
    const auto field = run(with, {12, 0});
    EXPECT_GT(max_abs(field[1]), max_abs(plain[1])) << e.EI;
  }
}
