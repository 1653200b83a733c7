// Driver test of the work-precision module (interfaces/work_precision.md, test plan).
//
// The scene: Yuh–Young test case 1 (L = 0.525 − 0.1145 t, root force, Yuh–Young's damping,
// 0.024 m tip-load shape released at rest), shortened to 0.2 s (about one period) so that the coverage and
// ASan builds run it in seconds; 2 and 4 elements for the study, 2, 4, 8 for the mesh order.
#include "work_precision/work_precision.hpp"

#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "flexb_test_support.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "verification_catalogue/beam_runs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace wp = flexb::wp;
namespace db = flexb::db;
using flexb::testing::near;

namespace {

/// Test case 1's beam and profile, undamped, started from the first natural mode of each mesh
/// at L(0) (scaled to a 0.024 m tip deflection, at rest). The mode excites (almost) only the
/// low modes, which the reference resolves: the convergence is clean at small cost, without
/// the eigen-solve per step that damping needs. (Released from the tip-load shape, the undamped
/// beam rings in its high modes, which neither the reference nor h⁴ resolve: see the MIS.)
wp::StudySpec tc1(const double t_end, std::vector<int> elements) {
  wp::StudySpec s;
  s.model = db::protruding_beam_spec(4, flexb::verify::kYuhYoungRhoA, flexb::verify::kYuhYoungEI);
  s.model.profile = flexb::kin::polynomial(0.525, -0.1145, 0.0);
  s.model.cause = db::Cause::root_force;
  s.model.effects = db::implied_effects(s.model);
  s.reference_steps_per_period = 1024;  // the reference's uncertainty is checked where it matters
  s.initial = [](const db::Model& m) {
    const flexb::dyn::ModalResult modes = flexb::dyn::natural_frequencies(m, m.axial_state(0.0).L);
    const flexb::la::Vector phi = modes.modes.col(0);
    const flexb::la::Index tip = m.free_dof(m.node_dof(m.tip_node(), 0));
    return flexb::la::Vector((0.024 / phi(tip)) * phi);
  };
  s.t_end = t_end;
  s.elements = std::move(elements);
  s.tolerances = 5;
  return s;
}

/// Test case 1 as the thesis ran it: Yuh–Young's damping, released from the tip-load shape.
/// The damping (β_c K) removes the high modes the release excites, so that the time error is
/// in the asymptotic range; it costs an eigen-solve per step (ω_1, ω_2 at each L).
wp::StudySpec tc1_damped(const double t_end, std::vector<int> elements) {
  wp::StudySpec s = tc1(t_end, std::move(elements));
  s.model.damping.kind = db::DampingKind::yuh_young;
  s.model.effects = db::implied_effects(s.model);
  s.initial = [](const db::Model& m) {
    return flexb::dyn::tip_load_shape(m, m.axial_state(0.0).L, 0.024);
  };
  return s;
}

std::vector<const wp::Row*> rows_of(const wp::StudyResult& r, const wp::Method m, const int n) {
  std::vector<const wp::Row*> out;
  for (const wp::Row& row : r.rows) {
    if (row.method == m && row.elements == n) {
      out.push_back(&row);
    }
  }
  return out;
}

}  // namespace

// @req R-ACC-1 R-ACC-3
// The study of 2 elements (test case 1 damped, tip-load release, 0.05 s): every method at 5
// tolerances (sequences started one step coarser: tolerance_offset = −1); the steps rise and the time error falls strictly as the tolerance
// is tightened (each method's step shrinks by a factor 2 (constant), 10^(1/3) (jerk and error
// controls) per tolerance) wherever the error is resolvable against the reference (10× its
// estimated uncertainty, a conservative bound); the total
// error obeys the triangle inequality. The CSV has the contract's columns first, in order,
// then the separation columns, one row per run, the stable method names.
TEST(WorkPrecision, StudyOfTwoMeshesErrorsFallWithTolerance) {
  wp::StudySpec spec = tc1_damped(0.05, {2});
  spec.reference_steps_per_period = 2048;
  spec.tolerance_offset = -1;  // one step coarser: half the steps of the adaptive runs
  const wp::StudyResult r = wp::run_study(spec);
  ASSERT_FALSE(r.reference_failed) << r.message;
  EXPECT_EQ(r.rows.size(), 7U * 5U);
  EXPECT_EQ(r.grid.size(), 1001U);
  EXPECT_FALSE(r.extrapolated) << "one mesh: it is its own mesh reference";
  ASSERT_EQ(r.references.size(), 1U);
  EXPECT_EQ(r.references[0].mesh_error, 0.0);
  std::map<int, double> uncertainty;
  for (const wp::MeshReference& ref : r.references) {
    uncertainty[ref.elements] = ref.uncertainty;
  }
  int resolved = 0;
  for (const wp::Method m : wp::all_methods()) {
    for (const int n : {2}) {
      const auto rows = rows_of(r, m, n);
      ASSERT_EQ(rows.size(), 5U) << wp::to_string(m) << ", " << n;
      for (std::size_t k = 0; k < rows.size(); ++k) {
        EXPECT_EQ(rows[k]->status, flexb::integ::Status::completed);
        EXPECT_GT(rows[k]->steps, 0);
        EXPECT_GE(rows[k]->cpu_seconds, 0.0);
        // Triangle inequality: |y − R_∞| ≤ |y − R_n| + |R_n − R_∞| pointwise, so also in max.
        EXPECT_LE(rows[k]->error, rows[k]->time_error + rows[k]->mesh_error + 1e-15);
        if (k > 0) {
          EXPECT_GT(rows[k]->steps, rows[k - 1]->steps);
          // Resolvable: the error exceeds 10× the reference's own estimated error.
          if (rows[k]->time_error > 10.0 * uncertainty[n]) {
            ++resolved;
            EXPECT_LT(rows[k]->time_error, rows[k - 1]->time_error)
                << wp::to_string(m) << ", " << n << " elements, tolerance " << rows[k]->tolerance;
          }
        }
      }
    }
  }
  // Most of the 28 refinements (7 methods, 4 each) must be resolvable, or the check above says
  // little: three in four, as before Radau IIA joined (15 of 20); measured 22.
  EXPECT_GE(resolved, 21);
  std::ostringstream out;
  wp::write_csv(r, out);
  std::istringstream in(out.str());
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("method,elements,tolerance,steps,cpu_seconds,error,time_error,mesh_error,"
                         "reference,",
                         0),
            0U)
      << header;
  const auto commas = std::count(header.begin(), header.end(), ',');
  EXPECT_EQ(wp::csv_columns().size(), static_cast<std::size_t>(commas + 1));
  std::set<std::string> methods;
  std::string line;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    methods.insert(line.substr(0, line.find(',')));
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), commas) << line;
  }
  EXPECT_EQ(rows, r.rows.size());
  EXPECT_EQ(methods, (std::set<std::string>{"newmark-constant", "newmark-jerk", "newmark-error",
                                            "galpha-constant", "galpha-error", "radau-constant",
                                            "radau-error"}));
}

// @req R-ACC-1 R-ACC-3
// Newmark's and generalised-α's order on test case 1 as the thesis ran it (damped, tip-load
// release, 2 elements, 0.2 s ≈ one period): the time error of the constant step falls as Δt²
// (second order, R-INT-1, R-INT-4). The two finest steps (T/128, T/256: ω_1Δt ≤ 0.05) must
// give an observed order in [1.9, 2.1] (the MFEM rule p − 0.1, and no super-convergence: a
// reference polluted by the study's own error would raise it), and the reference's estimated
// error must stay below 5 % of the finest time error (so that it cannot move p by more than
// log2(1.05/0.95) ≈ 0.15 even at its conservative bound).
TEST(WorkPrecision, NewmarkConstantStepIsSecondOrder) {
  wp::StudySpec s = tc1_damped(0.2, {2});
  s.methods = {wp::Method::newmark_constant, wp::Method::galpha_constant};
  s.reference_steps_per_period = 2048;
  const wp::StudyResult r = wp::run_study(s);
  ASSERT_FALSE(r.reference_failed) << r.message;
  for (const wp::Method m : s.methods) {
    const auto rows = rows_of(r, m, 2);
    ASSERT_EQ(rows.size(), 5U);
    EXPECT_DOUBLE_EQ(rows[4]->tolerance, 0.5 * rows[3]->tolerance);
    const double p = flexb::testing::observed_order(rows[3]->time_error, rows[4]->time_error, 2.0);
    // Absolute bound 1e-4 m on the finest time error (measured 2.5e-5, 2.7e-5 m).
    EXPECT_TRUE(flexb::testing::converges_at_order(rows[3]->time_error, rows[4]->time_error, 2.0,
                                                   1.9, 1e-4))
        << wp::to_string(m);
    EXPECT_LE(p, 2.1) << wp::to_string(m);
    EXPECT_LT(r.references[0].uncertainty, 0.05 * rows[4]->time_error) << wp::to_string(m);
  }
}

// @req R-ACC-3
// The mesh error and its order. Expected: the Hermite cubic's frequencies converge as h⁴
// (Strang & Fix: λ_h − λ = O(h^{2(k+1−m)}), k = 3, m = 2), and the tip deflection's error is
// their phase error, so p = 4 where the low modes carry the response — as here, started from
// the first mode (measured 3.94 on 2, 4, 8 elements at 0.05 s; 4.18 for the damped tip-load
// release on 4, 8, 16 over 1.4 s). (The undamped release of the tip-load shape converges only
// as h²: its high modes, tip amplitudes ∝ j⁻⁴ with phase errors (jh)⁴ω_j t, sum to
// (t h⁴)^{1/2}; measured 1.9.) The window 3.5 ≤ p ≤ 4.5 allows for the 2-element mesh being
// pre-asymptotic and for the references' unresolved high-mode part (their uncertainty); the
// premise that the coarse difference max|R_2 − R_4| is resolved (uncertainties < 10 % of it)
// is checked. The mesh errors fall by ≥ 2^3.5 per halving of h.
TEST(WorkPrecision, MeshErrorFallsAtTheHermiteOrder) {
  wp::StudySpec s = tc1(0.05, {2, 4, 8});
  s.methods = {wp::Method::newmark_constant};
  const wp::StudyResult r = wp::run_study(s);
  ASSERT_FALSE(r.reference_failed) << r.message;
  EXPECT_TRUE(r.extrapolated);
  EXPECT_TRUE(r.mesh_order_estimated);
  EXPECT_GE(r.mesh_order, 3.5);
  EXPECT_LE(r.mesh_order, 4.5);
  ASSERT_EQ(r.references.size(), 3U);
  const double factor = std::pow(2.0, 3.5);
  EXPECT_GT(r.references[0].mesh_error, factor * r.references[1].mesh_error);
  EXPECT_GT(r.references[1].mesh_error, factor * r.references[2].mesh_error);
  const double d_coarse = wp::max_difference(r.references[0].tip, r.references[1].tip);
  for (const wp::MeshReference& ref : r.references) {
    EXPECT_LT(ref.uncertainty, 0.1 * d_coarse) << ref.elements << " elements";
  }
  // A given order is used as given (no estimate).
  s.mesh_order = 4.0;
  s.elements = {2, 4};
  const wp::StudyResult given = wp::run_study(s);
  EXPECT_TRUE(given.extrapolated);
  EXPECT_FALSE(given.mesh_order_estimated);
  EXPECT_EQ(given.mesh_order, 4.0);
  // R_∞ = R_4 + (R_4 − R_2)/15: the mesh error of 4 elements is 1/15 of the R_2 − R_4 distance,
  // that of 2 elements 16/15 of it (exact identities of the extrapolation, up to round-off).
  const double d = wp::max_difference(given.references[0].tip, given.references[1].tip);
  EXPECT_TRUE(near(given.references[1].mesh_error, d / 15.0, flexb::testing::kRoundOff * 1e3));
  EXPECT_TRUE(near(given.references[0].mesh_error, 16.0 * d / 15.0, flexb::testing::kRoundOff * 1e3));
}

// @req R-ACC-3
// Cubic Hermite interpolation reproduces a cubic exactly (its defining property), so sampling
// y = t³ − 2t from a few uneven steps gives the exact values at every grid time.
TEST(WorkPrecision, HermiteSamplerIsExactForCubics) {
  const auto y = [](const double t) { return t * t * t - 2.0 * t; };
  const auto v = [](const double t) { return 3.0 * t * t - 2.0; };
  std::vector<double> grid;
  for (int k = 0; k <= 20; ++k) {
    grid.push_back(0.05 * k);
  }
  wp::HermiteSampler s(grid);
  for (const double t : {0.0, 0.13, 0.4, 0.41, 0.77, 1.0}) {
    s.add(t, y(t), v(t));
  }
  for (std::size_t k = 0; k < grid.size(); ++k) {
    EXPECT_TRUE(near(s.samples()[k], y(grid[k]), 0.0, flexb::testing::kRoundOff)) << grid[k];
  }
  wp::HermiteSampler partial(grid);
  partial.add(0.0, 0.0, 0.0);
  partial.add(0.5, 1.0, 0.0);
  EXPECT_TRUE(std::isnan(partial.samples().back())) << "not reached: NaN";
  EXPECT_TRUE(std::isnan(wp::max_difference(partial.samples(), grid)));
  EXPECT_THROW(wp::HermiteSampler({0.0, 0.0}), flexb::InvalidArgument);
  EXPECT_THROW(wp::HermiteSampler(std::vector<double>{}), flexb::InvalidArgument);
}

// @req R-ACC-3
// The observed order of exact h^p data is p; the equal-accuracy step ratio interpolates
// log(steps) linearly in log(error) (exact for power laws).
TEST(WorkPrecision, OrderAndEqualAccuracyRatioOnSyntheticData) {
  const auto field = [](const double h) {
    return std::vector<double>{1.0 + 3.0 * std::pow(h, 4), 2.0 - 0.5 * std::pow(h, 4)};
  };
  EXPECT_TRUE(near(wp::observed_order(field(0.5), field(0.25), field(0.125), 2.0), 4.0, 1e-9));
  EXPECT_TRUE(std::isnan(wp::observed_order(field(0.5), field(0.5), field(0.5), 2.0)));
  EXPECT_THROW((void)wp::observed_order(field(0.5), field(0.25), field(0.125), 1.0),
               flexb::InvalidArgument);
  EXPECT_THROW((void)wp::max_difference(field(0.5), std::vector<double>{1.0}),
               flexb::InvalidArgument);

  wp::StudyResult r;
  // Baseline: 1000 steps at error 1e-4. Faster method: error = 1e2 · steps⁻² (second order).
  r.rows.push_back({.method = wp::Method::newmark_jerk, .elements = 4, .tolerance = 1e-5,
                    .steps = 1000, .time_error = 1e-4});
  for (const long steps : {100L, 400L, 1600L}) {
    r.rows.push_back({.method = wp::Method::newmark_error, .elements = 4, .tolerance = 1.0,
                      .steps = steps, .time_error = 1e2 / std::pow(static_cast<double>(steps), 2)});
  }
  // At 1e-4 the faster method needs √(1e2/1e-4) = 1000 steps: ratio 1.
  EXPECT_TRUE(near(wp::equal_accuracy_step_ratio(r, 4, wp::Method::newmark_error,
                                                 wp::Method::newmark_jerk, 1e-5),
                   1.0, 1e-12));
  EXPECT_TRUE(std::isnan(wp::equal_accuracy_step_ratio(r, 8, wp::Method::newmark_error,
                                                       wp::Method::newmark_jerk, 1e-5)));
  r.rows[0].time_error = 1e-9;  // outside the faster method's range
  EXPECT_TRUE(std::isnan(wp::equal_accuracy_step_ratio(r, 4, wp::Method::newmark_error,
                                                       wp::Method::newmark_jerk, 1e-5)));
}

// @req R-ACC-4
// The cheapest constant step at equal time error, on power laws (where log–log interpolation is
// exact, so the tolerance is round-off): Newmark's constant step costs cpu = 1e-4 · e^(−1/2) s
// (second order), Radau IIA's 4e-4 · e^(−1/5) s (fifth order); the cheaper one at each error is
// taken; an adaptive run is measured against it; outside both ranges, NaN.
TEST(WorkPrecision, CheapestConstantStepAtEqualAccuracy) {
  wp::StudyResult r;
  for (const double e : {1e-3, 1e-5, 1e-7}) {
    r.rows.push_back({.method = wp::Method::newmark_constant, .elements = 4, .tolerance = 1.0,
                      .steps = 10, .cpu_seconds = 1e-4 * std::pow(e, -0.5), .time_error = e});
    r.rows.push_back({.method = wp::Method::radau_constant, .elements = 4, .tolerance = 1.0,
                      .steps = 10, .cpu_seconds = 4e-4 * std::pow(e, -0.2), .time_error = e});
  }
  r.rows.push_back({.method = wp::Method::radau_error, .elements = 4, .tolerance = 1e-6,
                    .steps = 10, .cpu_seconds = 2e-3, .time_error = 1e-6});
  // At 1e-4: Newmark 1e-2 s, Radau 4e-4 · 10^0.8 = 2.52e-3 s, the cheaper.
  EXPECT_TRUE(near(wp::constant_step_cpu_at(r, 4, 1e-4), 4e-4 * std::pow(1e-4, -0.2), 1e-12));
  // At 1e-3 (the end of both ranges): Newmark 3.16e-3 s, Radau 1.59e-3 s; 2e-3 is outside both.
  EXPECT_TRUE(near(wp::constant_step_cpu_at(r, 4, 1e-3), 4e-4 * std::pow(1e-3, -0.2), 1e-12));
  EXPECT_TRUE(std::isnan(wp::constant_step_cpu_at(r, 4, 2e-3)));
  EXPECT_TRUE(std::isnan(wp::constant_step_cpu_at(r, 8, 1e-4)));  // no rows of 8 elements
  // Newmark is the cheaper where the errors are large: make Radau's constant step dearer.
  wp::StudyResult dear = r;
  for (wp::Row& row : dear.rows) {
    if (row.method == wp::Method::radau_constant) {
      row.cpu_seconds *= 100.0;
    }
  }
  EXPECT_TRUE(near(wp::constant_step_cpu_at(dear, 4, 1e-4), 1e-4 * std::pow(1e-4, -0.5), 1e-12));
  // The adaptive run: 2e-3 s against Radau's constant 4e-4 · 10^1.2 = 6.34e-3 s.
  const wp::Row& adaptive = r.rows.back();
  EXPECT_TRUE(near(wp::cpu_versus_constant(r, adaptive), 2e-3 / (4e-4 * std::pow(1e-6, -0.2)),
                   1e-12));
  EXPECT_TRUE(std::isnan(wp::cpu_versus_constant(r, r.rows[0])));  // a constant-step row
  wp::Row failed = adaptive;
  failed.status = flexb::integ::Status::step_collapse;
  EXPECT_TRUE(std::isnan(wp::cpu_versus_constant(r, failed)));
}

// @req R-ACC-1 R-ACC-3 R-ACC-5
// Names, tolerance sequences and run options. A peer's relative tolerances run two decades
// beyond the error controls' (R-ACC-5: 5 tolerances 1e-3 … 1e-7 for flexb, 7 to 1e-9 for
// the peers; tolerances() needs no SUNDIALS).
TEST(WorkPrecision, MethodsTolerancesAndOptions) {
  for (const wp::Method m : wp::all_methods()) {
    EXPECT_EQ(wp::method_from_string(wp::to_string(m)), m);
  }
  EXPECT_FALSE(wp::method_from_string("euler").has_value());
  EXPECT_EQ(wp::tolerance_kind(wp::Method::newmark_constant), "dt");
  EXPECT_EQ(wp::tolerance_kind(wp::Method::newmark_jerk), "J_cr");
  EXPECT_EQ(wp::tolerance_kind(wp::Method::galpha_error), "relative");
  const wp::StudySpec s = tc1(0.1, {2});
  const auto dt = wp::tolerances(s, wp::Method::galpha_constant, 0.16);
  ASSERT_EQ(dt.size(), 5U);
  EXPECT_DOUBLE_EQ(dt[0], 0.01);
  EXPECT_DOUBLE_EQ(dt[4], 0.01 / 16.0);
  const auto jerk = wp::tolerances(s, wp::Method::newmark_jerk, 0.16);
  EXPECT_TRUE(near(jerk[2], s.jerk_critical, 1e-15)) << "the scene's J_cr is the middle value";
  auto rel = wp::tolerances(s, wp::Method::newmark_error, 0.16);
  EXPECT_TRUE(near(rel[0], 1e-3, 1e-15));
  EXPECT_TRUE(near(rel[4], 1e-7, 1e-15));
  for (const wp::Method p : wp::peer_methods()) {
    const auto peer = wp::tolerances(s, p, 0.16);
    ASSERT_EQ(peer.size(), 7U) << wp::to_string(p);
    EXPECT_TRUE(near(peer[0], 1e-3, 1e-15)) << wp::to_string(p);
    EXPECT_TRUE(near(peer[6], 1e-9, 1e-15)) << wp::to_string(p);
  }
  wp::StudySpec coarser = s;
  coarser.tolerance_offset = -1;
  rel = wp::tolerances(coarser, wp::Method::newmark_error, 0.16);
  EXPECT_TRUE(near(rel[0], 1e-2, 1e-15));
  EXPECT_DOUBLE_EQ(wp::tolerances(coarser, wp::Method::newmark_constant, 0.16)[0], 0.02);

  const flexb::integ::Options ga = wp::run_options(s, wp::Method::galpha_error, 1e-6);
  EXPECT_EQ(ga.method, flexb::integ::Method::generalized_alpha);
  EXPECT_EQ(ga.control, flexb::integ::StepControl::error);
  EXPECT_EQ(ga.tolerance, 1e-6);
  EXPECT_EQ(ga.rho_infinity, 0.8);
  EXPECT_EQ(ga.dt, s.initial_dt);
  // Each method's integrator, control and the field its tolerance sets (Δt, J_cr or tolerance).
  namespace integ = flexb::integ;
  struct Expected {
    wp::Method study;
    double tolerance;
    integ::Method method;
    integ::StepControl control;
  };
  for (const Expected& e : {Expected{wp::Method::newmark_constant, 1e-3, integ::Method::newmark,
                                     integ::StepControl::constant},
                            Expected{wp::Method::newmark_jerk, 1e-4, integ::Method::newmark,
                                     integ::StepControl::jerk},
                            Expected{wp::Method::radau_error, 1e-7, integ::Method::radau_iia,
                                     integ::StepControl::error},
                            Expected{wp::Method::radau_constant, 2e-3, integ::Method::radau_iia,
                                     integ::StepControl::constant}}) {
    const integ::Options o = wp::run_options(s, e.study, e.tolerance);
    EXPECT_EQ(o.method, e.method) << wp::to_string(e.study);
    EXPECT_EQ(o.control, e.control) << wp::to_string(e.study);
    const double set = e.control == integ::StepControl::constant ? o.dt
                       : e.control == integ::StepControl::jerk   ? o.jerk_critical
                                                                 : o.tolerance;
    EXPECT_EQ(set, e.tolerance) << wp::to_string(e.study);
  }
  EXPECT_EQ(wp::tolerance_kind(wp::Method::radau_constant), "dt");
  EXPECT_EQ(wp::tolerance_kind(wp::Method::radau_error), "relative");

  const db::ModelSpec refined = wp::with_elements(s.model, 16);
  EXPECT_EQ(refined.regions[0].n_elements, 16);
  EXPECT_DOUBLE_EQ(refined.regions[0].length_per_L, 1.0 / 16.0);
}

// @req R-ACC-1
// Pre-conditions: each field out of range names itself.
TEST(WorkPrecision, SpecIsCheckedAtTheBoundary) {
  using flexb::testing::throws_with;
  const auto bad = [](auto change, const std::string& field) {
    wp::StudySpec s = tc1(0.1, {2, 4});
    change(s);
    return throws_with<flexb::InvalidArgument>([&] { wp::check_spec(s); }, field);
  };
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.initial = nullptr; }, "initial"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.t_end = 0.0; }, "t_end"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.t_start = NAN; }, "t_start"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.elements = {}; }, "elements.size()"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.elements = {4, 2}; }, "elements[1]"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.elements = {0}; }, "elements[0]"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.methods = {}; }, "methods.size()"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.rho_infinity = 1.5; }, "rho_infinity"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.initial_dt = 0.0; }, "initial_dt"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.jerk_critical = -1.0; }, "jerk_critical"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.tolerances = 4; }, "tolerances"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.tolerance_offset = 11; }, "tolerance_offset"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.output_intervals = 5; }, "output_intervals"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.reference_steps_per_period = 10; },
                  "reference_steps_per_period"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.mesh_order = -1.0; }, "mesh_order"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.min_cpu_seconds = -1.0; }, "min_cpu_seconds"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.model.profile.reset(); }, "model.profile"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.model.tip = db::TipSupport::pinned; }, "model.tip"));
  EXPECT_TRUE(bad(
      [](wp::StudySpec& s) {
        s.model.regions.push_back(s.model.regions[0]);
        s.model.regions.back().nodes = {0, 2, 1};  // shares no earlier region's node list
      },
      "regions[1].nodes[0]"));
  // The one-element mesh of the pre-condition check has no node 1 of the two-element mesh.
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.model.extra_constraints.push_back({1, 0}); },
                  "extra_constraints[].node"));
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [] { (void)wp::with_elements(tc1(0.1, {2}).model, 0); }, "n"));
}

// @req R-SPAT-7
// A study on a system factory (the way a spatial scene is studied): the planar beam measuring
// its tip deflection twice, under two names, gives the planar study's rows, each DOF's error
// that row's error (the same arithmetic: exact equality), and the per-DOF CSV columns; a
// given time scale is taken as it is. The factory's MeshSystem and the new fields are checked
// at the boundary. 2 elements, 50 ms, one method, 64 reference steps per period.
TEST(WorkPrecision, StudyOnAFactoryMeasuresEachDof) {
  using flexb::testing::throws_with;
  wp::StudySpec planar = tc1(0.05, {2});
  planar.methods = {wp::Method::newmark_constant};
  planar.reference_steps_per_period = 64;
  const wp::StudyResult p = wp::run_study(planar);
  wp::StudySpec twice = planar;
  twice.system = [initial = planar.initial](const db::Model& m) {
    const flexb::la::Index tip = m.free_dof(m.node_dof(m.tip_node(), 0));
    return wp::MeshSystem{std::make_unique<flexb::dyn::BeamSystem>(m), initial(m), {tip, tip}};
  };
  twice.initial = nullptr;
  twice.measured = {"a", "b"};
  twice.time_scale = p.time_scale;
  const wp::StudyResult t = wp::run_study(twice);
  EXPECT_EQ(t.time_scale, p.time_scale);
  ASSERT_EQ(t.rows.size(), 5U);
  ASSERT_EQ(p.rows.size(), t.rows.size());
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    EXPECT_GT(t.rows[k].error, 0.0);
    EXPECT_EQ(t.rows[k].error, p.rows[k].error) << k;
    EXPECT_EQ(t.rows[k].time_error, p.rows[k].time_error) << k;
    EXPECT_EQ(t.rows[k].dof_errors, (std::vector<double>{p.rows[k].error, p.rows[k].error}));
    EXPECT_EQ(t.rows[k].dof_time_errors.size(), 2U);
  }
  std::ostringstream csv;
  wp::write_csv(t, csv);
  EXPECT_NE(csv.str().find(",error_a,time_error_a,error_b,time_error_b\n"), std::string::npos);
  EXPECT_EQ(wp::csv_columns().size() + 4, wp::csv_columns(t.measured).size());

  const auto bad = [&](auto change, const std::string& field) {
    wp::StudySpec s = twice;
    change(s);
    return throws_with<flexb::InvalidArgument>([&] { (void)wp::run_study(s); }, field);
  };
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.system = nullptr; }, "initial"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.measured = {}; }, "measured.size()"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.time_scale = -1.0; }, "time_scale"));
  EXPECT_TRUE(bad([](wp::StudySpec& s) { s.measured = {"a"}; }, "measured DOFs"));
  EXPECT_TRUE(bad(
      [](wp::StudySpec& s) {
        s.system = [](const db::Model& m) {
          return wp::MeshSystem{std::make_unique<flexb::dyn::BeamSystem>(m),
                                flexb::la::zeros(m.n_dofs()), {0, m.n_dofs()}};
        };
      },
      "measured DOF"));
}

// @req R-ACC-1
// A failing reference run ends the study with the reason; a failing study run is a row with
// its status. The initial shape of the wrong size is refused.
TEST(WorkPrecision, FailuresAreReportedNotThrown) {
  wp::StudySpec s = tc1(0.05, {2});
  s.initial = [](const db::Model&) { return flexb::la::Vector(flexb::la::zeros(3)); };
  EXPECT_THROW((void)wp::run_study(s), flexb::InvalidArgument);
  s = tc1(0.05, {2});
  s.initial = [](const db::Model& m) {
    flexb::la::Vector y = flexb::la::zeros(m.n_dofs());
    y(0) = NAN;  // integ::integrate refuses non-finite initial states
    return y;
  };
  EXPECT_THROW((void)wp::run_study(s), flexb::InvalidArgument);
}

// @req R-ACC-2
// The progress counts as the result does: the references "k of <meshes>", then the study runs
// "k of <rows>" (not one count of references and runs together, which ended at the rows plus
// the meshes while the command then reported the rows).
TEST(WorkPrecision, ProgressCountsTheRunsAsTheResultDoes) {
  wp::StudySpec s = tc1(0.05, {2, 4});
  s.methods = {wp::Method::newmark_constant, wp::Method::newmark_error};
  std::vector<wp::StudyProgress> calls;
  std::vector<std::string> what;
  const wp::StudyResult r = wp::run_study(s, [&](const wp::StudyProgress& p) {
    calls.push_back(p);
    what.emplace_back(p.what);
  });
  ASSERT_EQ(r.rows.size(), 2U * 2U * 5U);
  ASSERT_EQ(calls.size(), 2U + r.rows.size());
  for (std::size_t k = 0; k < calls.size(); ++k) {
    const bool reference = k < 2;
    EXPECT_EQ(calls[k].reference, reference) << k;
    EXPECT_EQ(calls[k].index, static_cast<int>(reference ? k : k - 2)) << k;
    EXPECT_EQ(calls[k].total, reference ? 2 : static_cast<int>(r.rows.size())) << k;
  }
  EXPECT_EQ(what.front(), "2 elements");
  EXPECT_EQ(what[2].rfind("newmark-constant, 2 elements, tolerance ", 0), 0U) << what[2];
  EXPECT_EQ(calls.back().index + 1, calls.back().total);
}

#if FLEXB_TEST_PEERS  // built with SUNDIALS
// @req R-ACC-5
// The peers in the study (test case 1 undamped from its first mode, 2 elements, 0.03 s;
// Radau IIA's error rule at tolerances 1e-4 … 1e-8, CVODE and IDA over their ladder two
// decades longer, 1e-4 … 1e-10 (tolerances()); a fine time reference,
// 8192 steps per time scale, uncertainty 1.0e-9 m): the same systems, initial states and
// output grid as flexb's runs, so every peer row is measured against the same references.
// Each run completes; CVODE's and IDA's time errors fall with the tolerance wherever they
// exceed 10× the reference's uncertainty (the resolvable range, as for flexb's methods;
// measured CVODE 1.0e-6 … 5.2e-10 m, IDA 1.1e-6 … 2.9e-10 m at 1e-4 … 1e-8); at the finest
// tolerance each of the three agrees with the time reference R_n to within the reference's own
// tolerance (its uncertainty plus the run's error at 1e-8: 1e-8 × 0.024 m × 10, a BDF run's
// global error being a small multiple of its tolerance; the peers' finest is 1e-10, so their
// bound is looser still): flexb and the peers agree on the reference. The CSV names the peers;
// the equal-accuracy ratio of flexb over CVODE exists at some time error.
TEST(WorkPrecision, PeersRunOnTheSameSystems) {
  wp::StudySpec spec = tc1(0.03, {2});
  spec.methods = {wp::Method::radau_error, wp::Method::cvode_bdf, wp::Method::ida};
  spec.tolerance_offset = 1;  // 1e-4 … 1e-8
  spec.reference_steps_per_period = 8192;
  const wp::StudyResult r = wp::run_study(spec);
  ASSERT_FALSE(r.reference_failed) << r.message;
  ASSERT_EQ(r.rows.size(), 19U);
  const double uncertainty = r.references[0].uncertainty;
  const double bound = uncertainty + 1e-8 * 0.024 * 10.0;
  for (const wp::Method m : {wp::Method::radau_error, wp::Method::cvode_bdf, wp::Method::ida}) {
    const std::vector<const wp::Row*> rows = rows_of(r, m, 2);
    ASSERT_EQ(rows.size(), wp::is_peer(m) ? 7U : 5U) << wp::to_string(m);
    EXPECT_NEAR(rows.back()->tolerance, wp::is_peer(m) ? 1e-10 : 1e-8, 1e-20)
        << wp::to_string(m);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      ASSERT_EQ(rows[i]->status, flexb::integ::Status::completed) << wp::to_string(m);
      if (i > 0 && rows[i - 1]->time_error > 10.0 * uncertainty && wp::is_peer(m)) {
        EXPECT_LT(rows[i]->time_error, rows[i - 1]->time_error)
            << wp::to_string(m) << " tolerance " << rows[i]->tolerance;
      }
    }
    EXPECT_LT(rows.back()->time_error, bound) << wp::to_string(m);
  }
  std::ostringstream csv;
  wp::write_csv(r, csv);
  EXPECT_NE(csv.str().find("\ncvode-bdf,2,"), std::string::npos);
  EXPECT_NE(csv.str().find("\nida,2,"), std::string::npos);
  EXPECT_FALSE(wp::peer_ratios(r, 2, wp::Method::cvode_bdf).empty());
  EXPECT_TRUE(wp::is_peer(wp::Method::ida));
  EXPECT_EQ(wp::method_from_string("cvode-bdf"), wp::Method::cvode_bdf);
  EXPECT_EQ(wp::peer_methods().size(), 2U);
}
#endif

#if !FLEXB_TEST_PEERS  // built without SUNDIALS
// @req R-ACC-5
// A study that asks for a peer in a build without SUNDIALS is refused, naming the package.
TEST(WorkPrecision, PeersRefusedWithoutTheLibrary) {
  wp::StudySpec spec = tc1(0.05, {2});
  spec.methods = {wp::Method::cvode_bdf};
  try {
    wp::check_spec(spec);
    ADD_FAILURE() << "accepted";
  } catch (const flexb::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("libsundials-dev"), std::string::npos) << e.what();
  }
}
#endif
