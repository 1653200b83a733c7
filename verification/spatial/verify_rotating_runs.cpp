// Verification of the rotating runs of Sec. 6.7 against the thesis: the shipped scenes carry the
// data of Tables 6.1–6.3 (the `flexb run` of a scene is the run the text describes), and the
// catalogue's App. C Table 1 rows of the rotating runs reproduce the table (jerk rule of App. C,
// J_cr = 1e-5, Δt_0 = 1e-6 s) or are known disagreements with their evidence.
//
// The catalogue rows are read from the output of the CTest fixture verify_report (the whole
// catalogue, `flexb verify --json --report`, run once per test run): the six rotating runs take
// seconds under the sanitizers, and running them again here would double that.
#include "coordinate_transformation/coordinate_transformation.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "flexb_test_support.hpp"
#include "invariants/invariants.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "time_integration/time_integration.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One check of `flexb verify --json`: its verdict and computed value (verdict empty when the
/// id is absent).
struct JsonCheck {
  std::string verdict;
  double computed = std::nan("");
};

JsonCheck find_check(const std::string& json, const std::string& id) {
  JsonCheck c;
  const auto at = json.find(R"("id": ")" + id + "\"");
  if (at == std::string::npos) {
    return c;
  }
  const auto end = json.find('}', at);  // a check's own fields precede "expected": {…}
  const std::string computed = R"("computed": )";
  const auto ci = json.find(computed, at);
  if (ci != std::string::npos && ci < end) {
    c.computed = std::stod(json.substr(ci + computed.size(), 32));
  }
  const std::string verdict = R"("verdict": ")";
  const auto vi = json.find(verdict, at);
  if (vi != std::string::npos && vi < end) {
    const auto v0 = vi + verdict.size();
    c.verdict = json.substr(v0, json.find('"', v0) - v0);
  }
  return c;
}

/// The tip of simulation 4 (Table 6.3: (6.64) with L_o = 1.05 m, c = −0.7 m, τ = 1.2 s; (6.65)
/// with d = 1.57 rad) sampled every 1e-3 s, full or quasi-static; the scene's data (Yuh–Young's
/// beam of SRS Sec. 5.3.1, 4 elements, root force, damping (5.13), 0.024 m, jerk rule).
std::vector<double> simulation4_tip(const bool quasi_static) {
  namespace db = flexb::db;
  db::ModelSpec spec = db::protruding_beam_spec(4, 0.018389, 0.098288);
  spec.cause = db::Cause::root_force;
  spec.damping.kind = db::DampingKind::yuh_young;
  spec.profile = flexb::kin::smooth_ramp(1.05, -0.7, 1.2, false);
  spec.quasi_static = quasi_static;
  const flexb::frames::AngleProfile still = flexb::frames::constant_rate(0.0, 0.0);
  spec.rotation =
      db::RotationSpec{{still, still, flexb::frames::smooth_ramp(0.0, 1.57, 1.2, false)}, 0.0};
  spec.effects = db::implied_effects(spec);
  const flexb::dyn::BeamSystem sys{db::Model(spec)};
  const db::Model& model = sys.model();
  flexb::integ::Options o;
  o.control = flexb::integ::StepControl::jerk;
  o.dt = 1e-6;
  o.jerk_critical = 1e-5;
  o.t_end = 1.2;
  o.output_interval = 1e-3;
  std::vector<double> tip;
  const flexb::integ::Sink sink = [&](const flexb::integ::Sample& x) {
    tip.push_back(flexb::inv::tip_deflection(model, x.state.y));
  };
  const auto y0 = flexb::dyn::tip_load_shape(model, 1.05, 0.024);
  const auto s = flexb::integ::integrate(sys, y0, flexb::la::zeros(model.n_dofs()), o, sink);
  EXPECT_EQ(s.status, flexb::integ::Status::completed);
  return tip;
}

toml::table scene(const std::string& name) {
  return toml::parse_file((fs::path(FLEXB_SOURCE_DIR) / "scenes" / (name + ".toml")).string());
}

}  // namespace

// App. C Table 1, the rows of the rotating runs (test cases 5, 6 of Table 6.2; simulations 2,
// 4, 6, 8 of Table 6.3). Published values: the table's "Number of Steps (Variable Time-Step
// Size)" and Δt_min (printed in 10⁻³ s). Tolerances: ±10 % on the steps (the beam data, end time
// and initial shape are inferred: SRS Sec. 5.3.1, Sec. 6.7.2), ±2 % on Δt_min (3 printed digits),
// as for the planar rows (R-RUN-5). Eight entries are reproduced; four are not and must be the
// catalogue's known disagreements (test cases 5 and 6's Δt_min, simulation 6's steps,
// simulation 8's Δt_min: their evidence is in the catalogue and in the MIS), so that a change
// that moves them — into the table's tolerance or away from flexb's expected value — fails here.
// @req R-ROT-3 R-ROT-2
TEST(RotatingRuns, TableOneRowsOfTheRotatingRuns) {
  const fs::path file = fs::path(FLEXB_BINARY_DIR) / "verify-report.json";
  ASSERT_TRUE(fs::exists(file)) << "no output of the fixture test verify_report: run with ctest";
  const std::string json = read_text(file);
  struct Row {
    const char* id;
    double steps;
    double dt_min;  // s
    bool steps_known;
    bool dt_min_known;
  };
  const std::vector<Row> rows{{"TC5", 1197, 0.0020e-3, false, true},
                              {"TC6", 1437, 0.0016e-3, false, true},
                              {"SIM2", 1077, 0.0188e-3, false, false},
                              {"SIM4", 1065, 0.2410e-3, false, false},
                              {"SIM6", 328, 0.0188e-3, true, false},
                              {"SIM8", 435, 0.2410e-3, false, true}};
  for (const Row& row : rows) {
    const std::string id = std::string("TableC1/") + row.id;
    const JsonCheck steps = find_check(json, id + "/steps");
    const JsonCheck dt_min = find_check(json, id + "/dt_min");
    EXPECT_EQ(steps.verdict, row.steps_known ? "known disagreement" : "pass") << id;
    EXPECT_EQ(dt_min.verdict, row.dt_min_known ? "known disagreement" : "pass") << id;
    EXPECT_EQ(static_cast<bool>(flexb::testing::near(steps.computed, row.steps, 0.10)),
              !row.steps_known) << id;
    EXPECT_EQ(static_cast<bool>(flexb::testing::near(dt_min.computed, row.dt_min, 0.02)),
              !row.dt_min_known) << id;
  }
  // Sec. 6.7.2, simulation 8: "the ratio y_tip/L(t) reaching 0.6" (one digit: ±0.1).
  const JsonCheck ratio = find_check(json, "S6.7.2/SIM8/tip-ratio");
  EXPECT_EQ(ratio.verdict, "pass");
  EXPECT_NEAR(ratio.computed, 0.6, 0.1);
}

// The shipped scenes of Sec. 6.7.1–6.7.2 carry the tables' data, so that `flexb run` on them is
// the run the text describes (and the catalogue's, R-ROT-3). Expected values: Table 6.1 (E =
// 207.0 GPa, I_z = 277.0e-12 m⁴, L = 0.6096 m; (6.62) with Θ_o = 0.3 rad, τ = 0.3 s, four
// elements), Table 6.2 (L_o, v; ω_z = 2.6 rad/s), Table 6.3 (L_o, c, d, τ; Θ_o = 0), the jerk
// rule of App. C (J_cr = 1e-5, Δt_0 = 1e-6 s). EI = E I_z to 1e-4 relative: the scene prints it
// to 5 digits (57.339 against 57.3390).
// @req R-ROT-3
TEST(RotatingRuns, ScenesCarryTheTablesData) {
  const toml::table link = scene("ch6-link");
  EXPECT_TRUE(flexb::testing::near(link["beam"]["EI"].value_or(0.0), 207.0e9 * 277.0e-12, 1e-4));
  EXPECT_EQ(link["beam"]["elements"].value_or(0), 4);
  EXPECT_EQ(link["axial"]["L0"].value_or(0.0), 0.6096);
  EXPECT_EQ(link["axial"]["v"].value_or(1.0), 0.0);
  EXPECT_EQ(link["rotation"]["z"]["profile"].value_or(std::string()), "link");
  EXPECT_EQ(link["rotation"]["z"]["theta0"].value_or(0.0), 0.3);
  EXPECT_EQ(link["rotation"]["z"]["tau"].value_or(0.0), 0.3);
  struct Case {
    const char* name;
    double L0;
    double rate;  // v (m/s) for the test cases, c (m) for the simulations
    double d;     // rad; 0 for the test cases (constant rate)
    double tau;   // s; the end time of the test cases otherwise
  };
  const std::vector<Case> cases{{"tc5", 0.51, -0.072, 0.0, 1.2}, {"tc6", 0.40, 0.035, 0.0, 1.2},
                                {"sim2", 0.35, 0.7, 1.57, 1.2},   {"sim4", 1.05, -0.7, 1.57, 1.2},
                                {"sim6", 0.35, 0.7, 1.57, 0.2},   {"sim8", 1.05, -0.7, 0.50, 0.2}};
  for (const Case& c : cases) {
    const toml::table t = scene(std::string("ch6-yuh-young-") + c.name);
    const bool test_case = c.d == 0.0;
    EXPECT_EQ(t["beam"]["elements"].value_or(0), 4) << c.name;
    EXPECT_EQ(t["axial"]["L0"].value_or(0.0), c.L0) << c.name;
    EXPECT_EQ(t["axial"][test_case ? "v" : "c"].value_or(0.0), c.rate) << c.name;
    EXPECT_EQ(t["axial"]["cause"].value_or(std::string()), "root-force") << c.name;
    EXPECT_EQ(t["damping"]["model"].value_or(std::string()), "yuh-young") << c.name;
    EXPECT_EQ(t["initial"]["tip_deflection"].value_or(0.0), 0.024) << c.name;
    const auto z = t["rotation"]["z"];
    if (test_case) {
      EXPECT_EQ(z["profile"].value_or(std::string()), "constant") << c.name;
      EXPECT_EQ(z["omega"].value_or(0.0), 2.6) << c.name;
    } else {
      EXPECT_EQ(z["profile"].value_or(std::string()), "smooth-ramp") << c.name;
      EXPECT_EQ(z["theta0"].value_or(1.0), 0.0) << c.name;
      EXPECT_EQ(z["d"].value_or(0.0), c.d) << c.name;
      EXPECT_EQ(z["tau"].value_or(0.0), c.tau) << c.name;
      EXPECT_EQ(t["axial"]["tau"].value_or(0.0), c.tau) << c.name;
    }
    EXPECT_EQ(t["time"]["end"].value_or(0.0), c.tau) << c.name;
    EXPECT_EQ(t["time"]["step"].value_or(std::string()), "adaptive") << c.name;
    EXPECT_EQ(t["time"]["dt"].value_or(0.0), 1.0e-6) << c.name;
    EXPECT_EQ(t["time"]["jerk_critical"].value_or(0.0), 1.0e-5) << c.name;
  }
}

// Sec. 6.7.2, Fig. 6.11: simulation 4 (retraction and rotation) with the quasi-static
// formulation (L̇ = L̈ = 0 in the equations, L from (6.64)) against the full model. The text:
// "the quasi-static and complete dynamic models initially yield identical results. However, as
// time progresses, the amplitude of the oscillations predicted by the complete dynamic model are
// larger". Initially: over the first 0.1 s (L̇ ≤ 0.08 m/s there, against its 1.17 m/s peak) the
// tips differ by less than 1 % of the initial 0.024 m (measured 0.24 %: the terms the quasi-static
// model drops grow with L̇, which starts at 0; 1 % leaves 4x room). Later: the
// largest |tip| over the last 20 % of the run (the "final stages" of Sec. 4.4) is smaller for the
// quasi-static model. The figure is missing from the text, so only these two statements are
// compared (measured late amplitudes 0.060 m quasi-static, 0.109 m full). The runs: the jerk
// rule of App. C, rows every 1e-3 s.
// @req R-ROT-4
TEST(RotatingRuns, QuasiStaticAgreesEarlyAndHasTheSmallerLateAmplitude) {
  const std::vector<double> full = simulation4_tip(false);
  const std::vector<double> quasi = simulation4_tip(true);
  ASSERT_EQ(full.size(), quasi.size());
  ASSERT_GT(full.size(), 1000U);
  double early = 0.0;
  for (std::size_t k = 0; k <= 100; ++k) {
    early = std::max(early, std::abs(full[k] - quasi[k]));
  }
  EXPECT_LT(early, 0.01 * 0.024) << "max early |tip difference| " << early << " m";
  const auto late = [](const std::vector<double>& tip) {
    double a = 0.0;
    for (std::size_t k = tip.size() * 4 / 5; k < tip.size(); ++k) {
      a = std::max(a, std::abs(tip[k]));
    }
    return a;
  };
  EXPECT_LT(late(quasi), late(full)) << "late amplitude quasi-static " << late(quasi)
                                     << " m, full " << late(full) << " m";
}
