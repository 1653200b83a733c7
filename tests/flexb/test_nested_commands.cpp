// Tests of the nested beams of Sec. 4.3 through the commands (`flexb run`, `flexb accuracy`):
// the real binary on short copies of the shipped scenes scenes/ch4-nested-*.toml (time.end cut to
// a few hundredths of a second with --set, the modal damping dropped where an eigen-solve per
// step would cost seconds in the instrumented builds).
// Expected values: the contract of the history (a left_tip_y column with a simply-supported
// envelope), the initial shape's definition (the static shape of tip forces with the scene's
// deflection at both tips: exact up to the LU solve's round-off), the energy's definition
// (the first row's energy is the summary's energy_start: same function, same state).
#include "flexb_runner.hpp"
#include "flexb_test_support.hpp"
#include "yuh_young_beam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace flexb::testing {
namespace {

namespace fs = std::filesystem;

const TestDirs test_dir{"test_nested_commands"};

/// Round-off of the static shape's solves (a 24-DOF LU and the 2×2 solve of the tip forces).
constexpr double kShapeRoundOff = 1e-12;

// `flexb run` on the nested beam of Fig. 4.20 writes both tips (Figs. 4.22, 4.23): history.csv
// has tip_y (the extruding right tip) and left_tip_y (the retracting left tip), both starting at
// initial.tip_deflection; the energy (4.5) over both beams is finite and positive; the run
// completes, with the 10 % tip mass on the left tip of Fig. 4.23 (tip.at = "left-tip") and with
// the field of Fig. 4.24; --field writes the moving beam's nodes. --invariants is refused with an
// envelope (the balances of Sec. 2.2 are stated for a
// beam protruding from a rigid wall), naming the key.
// @req R-NEST-3 R-CLI-8 R-OUT-8
TEST(FlexbNested, RunWritesBothTips) {
  const fs::path dir = test_dir("run");
  const fs::path field = kScenes / "ch4-nested-soft-field.toml";
  const auto f = run_flexb({"run", field.string(), "--out", (dir / "field").string(), "-q",
                            "--set", "time.end=0.02"});
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_TRUE(contains(slurp(dir / "field" / "summary.json"), "\"transverse-field\""));
  const fs::path scene = kScenes / "ch4-nested-stiff-left-tip-mass.toml";  // Fig. 4.23
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string(), "-q", "--set",
                            "time.end=0.02", "--field"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv h = read_csv(dir / "out" / "history.csv");
  EXPECT_EQ(h.header, (std::vector<std::string>{"t", "L", "tip_y", "energy", "dt",
                                                "error_estimate", "left_tip_y"}));
  ASSERT_GE(h.rows.size(), 3U);
  EXPECT_NEAR(h.rows.front()[h.col("tip_y")], 0.024, kShapeRoundOff * 0.024);
  EXPECT_NEAR(h.rows.front()[h.col("left_tip_y")], 0.024, kShapeRoundOff * 0.024);
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_EQ(json_string(summary, "status"), "completed");
  EXPECT_TRUE(contains(summary, "\"tip-mass\"")) << "the left tip's mass is modelled";
  EXPECT_EQ(json_number(summary, "energy_start"), h.rows.front()[h.col("energy")]);
  for (const auto& row : h.rows) {
    EXPECT_TRUE(std::isfinite(row[h.col("energy")]) && row[h.col("energy")] > 0.0);
  }
  EXPECT_NE(h.rows.back()[h.col("left_tip_y")], h.rows.back()[h.col("tip_y")])
      << "two tips moving differently, not one column twice";
  // field.csv: the moving beam's 13 nodes (4 left + 4 nested + 4 extruding elements) per row,
  // from the left tip (X = -(L_B - L - L_E)) to the right tip (X = L_E + L), with the history's
  // tips exactly (the same DOF values, the same formatter); X to the round-off of summed
  // element lengths.
  const Csv field_rows = read_csv(dir / "out" / "field.csv");
  ASSERT_EQ(field_rows.rows.size(), 13 * h.rows.size());
  for (std::size_t k = 0; k < h.rows.size(); ++k) {
    const double L = h.rows[k][h.col("L")];
    const std::vector<double>& left = field_rows.rows[13 * k];
    const std::vector<double>& right = field_rows.rows[13 * k + 12];
    EXPECT_EQ(left[field_rows.col("node")], 0.0);
    EXPECT_EQ(left[field_rows.col("y")], h.rows[k][h.col("left_tip_y")]) << "row " << k;
    EXPECT_EQ(right[field_rows.col("y")], h.rows[k][h.col("tip_y")]) << "row " << k;
    EXPECT_NEAR(left[field_rows.col("X")], -(1.7 - L - 0.3), 1e-14) << "row " << k;
    EXPECT_NEAR(right[field_rows.col("X")], 0.3 + L, 1e-14) << "row " << k;
  }
  const auto refused = run_flexb({"run", scene.string(), "--out", (dir / "inv").string(), "-q",
                                  "--invariants"});
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(contains(refused.err, "envelope")) << refused.err;
}

// The nested beam's reach (Fig. 4.20): the left part's length L_B − L − L_E (4.12) is used up
// when L(t) passes L_B − L_E = 1.4 m. Simulation 1's beam extended by c = 1.5 m instead of 0.7 m
// (L = 1.85 m at τ = 1.2 s) under a constant 1 ms step, undamped (no eigen-solve per step): the
// run ends "system-failure" (exit 1) with the history written up to its last good state, where
// L < 1.4 m, and the message names the left part — not an internal error or bad input (exit 2).
// @req R-NEST-4
TEST(FlexbNested, LeftPartUsedUpIsAStatus) {
  const fs::path dir = test_dir("reach");
  std::string text = shipped_scene("ch4-nested-stiff.toml");
  const std::size_t damping = text.find("[damping]");
  ASSERT_NE(damping, std::string::npos);
  text.erase(damping, text.find("[initial]") - damping);
  const std::size_t tolerance = text.find("tolerance =");  // the error control's, not used here
  ASSERT_NE(tolerance, std::string::npos);
  text.erase(tolerance, text.find('\n', tolerance) - tolerance);
  const fs::path scene = dir / "reach.toml";
  std::ofstream(scene) << text;
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string(), "-q",
                            "--set", "axial.c=1.5", "--set", "time.step=constant", "--set",
                            "time.dt=1e-3"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "could not be formed")) << r.err;
  EXPECT_TRUE(contains(r.err, "left part")) << r.err;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_EQ(json_string(summary, "status"), "system-failure");
  const Csv h = read_csv(dir / "out" / "history.csv");
  ASSERT_GE(h.rows.size(), 100U) << "the run went most of the way";
  EXPECT_LT(h.rows.back()[h.col("L")], 1.4);
  EXPECT_GT(h.rows.back()[h.col("L")], 1.3) << "it stopped near the reach, not at the start";
}

// `flexb accuracy` on a nested scene: the study refines every region (2 and 4 elements per
// region) and completes with an error for each run; the constant step's error falls as the
// step is halved (Newmark is second order: each halving divides the time error by about 4,
// asserted as > 2 to leave room for the reference's own error).
// @req R-NEST-3 R-ACC-1
TEST(FlexbNested, AccuracyStudyOfANestedScene) {
  const fs::path dir = test_dir("accuracy");
  const fs::path scene = kScenes / "ch4-nested-stiff.toml";
  const auto r = run_flexb({"accuracy", scene.string(), "--out", (dir / "out").string(), "-q",
                            "--no-plot", "--elements", "2", "4", "--methods", "newmark-constant",
                            "newmark-error", "--tolerances", "5", "--reference-steps", "64",
                            "--min-cpu", "0", "--set", "time.end=0.05"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv c = read_csv(dir / "out" / "work-precision.csv");
  ASSERT_EQ(c.rows.size(), 20U);  // 2 methods × 2 meshes × 5 tolerances
  for (const auto& row : c.rows) {
    EXPECT_TRUE(std::isfinite(row[c.col("error")])) << "a run without an error";
  }
  // Rows 5..9: newmark-constant on 4 elements per region, the step halved row by row.
  for (std::size_t k = 6; k < 9; ++k) {
    EXPECT_EQ(c.rows[k][c.col("elements")], 4.0);
    EXPECT_GT(c.rows[k - 1][c.col("time_error")], 2.0 * c.rows[k][c.col("time_error")]) << k;
  }
}

// A [[load]] of zero force, constant or as a history, is no load: the histories are
// byte-identical to the scene without it, and the effect is not listed (SRS Sec. 4.4).
// @req R-LOAD-1 R-EFF-2
TEST(FlexbNested, ZeroLoadIsNoLoad) {
  const fs::path dir = test_dir("zero-load");
  const std::string text = slurp(kScenes / "ch4-nested-stiff.toml");
  const auto history = [&](const std::string& extra, const std::string& name) {
    const fs::path p = dir / (name + ".toml");
    std::ofstream(p) << text << "\n" << extra;
    const auto r = run_flexb({"run", p.string(), "--out", (dir / name).string(), "-q", "--set",
                              "time.end=0.01"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(contains(slurp(dir / name / "summary.json"), "transverse-loads")) << name;
    return slurp(dir / name / "history.csv");
  };
  const std::string none = history("", "none");
  ASSERT_FALSE(none.empty());
  EXPECT_EQ(history("[[load]]\nnode = \"tip\"\nforce = 0.0\n", "constant"), none);
  EXPECT_EQ(history("[[load]]\non = \"envelope\"\nnode = 2\ntime = [0.0, 1.0]\n"
                    "force = [0.0, 0.0]\n",
                    "history"),
            none);
}

// The static limit of a constant tip force (Sec. 4.3 loads; Euler–Bernoulli statics): a
// stationary cantilever (L = 0.5 m, 4 elements) with ξ1 = ξ2 = 0.95, released from rest under
// P = 0.01 N at the tip, settles to P L³/(3EI) (the cubic element is nodally exact for end
// loads). By t = 1 s the slowest transient e^{−ξ1 ω1 t}, ω1 = 3.516/L² √(EI/ρA) ≈ 32.5 rad/s, is
// below 1e-13 (the overdamped higher modes decay faster still); a constant Newmark step is exact
// for the static equilibrium, so what remains is round-off (measured 2.5e-13 relative; bound
// 1e-9). A piecewise-linear force ramped from 0 to P over 0.1 s settles to the same.
// @req R-LOAD-1
TEST(FlexbNested, ConstantTipLoadSettlesToTheStaticDeflection) {
  const fs::path dir = test_dir("static");
  const std::string scene = std::string("title = \"static tip load\"\n") + kYuhYoungBeamToml +
                            R"([axial]
profile = "polynomial"
L0 = 0.5
v = 0.0
[damping]
modal_ratios = [0.95, 0.95]
[initial]
tip_deflection = 0.0
[time]
end = 1.0
step = "constant"
dt = 1.0e-3
output_interval = 0.1
)";
  const double expected = 0.01 * 0.125 / (3.0 * 0.098288);  // P L³/(3EI), m
  for (const std::string& load : {std::string("force = 0.01\n"),
                                 std::string("time = [0.0, 0.1]\nforce = [0.0, 0.01]\n")}) {
    const fs::path p = dir / "static.toml";
    std::ofstream(p) << scene << "[[load]]\nnode = \"tip\"\n" << load;
    const auto r = run_flexb({"run", p.string(), "--out", (dir / "out").string(), "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Csv h = read_csv(dir / "out" / "history.csv");
    EXPECT_NEAR(h.rows.back()[h.col("tip_y")], expected, 1e-9 * expected) << load;
    EXPECT_TRUE(contains(slurp(dir / "out" / "summary.json"), "\"transverse-loads\""));
  }
}

}  // namespace
}  // namespace flexb::testing
