// Tests of `flexb run` (requirements/functional/command.md R-CLI-8…11, R-OUT-6; R-INT-6, R-INT-7,
// R-OUT-1, R-OUT-2, R-OUT-4, R-EFF-2, R-CLI-2, R-CLI-7).
//
// Test plan: the real binary runs on short copies of the shipped Chapter 4 scenes (time.end cut
// to a few hundredths of a second, written into the test's own directory) so that each test
// takes seconds in the coverage and ASan builds. Expected values come from the contract
// (SRS Sec. 3.4: the columns, the keys, the statuses, the exit statuses), from the integrator's
// stated output rule (one row at t_start, one at the first step at or after each multiple of
// time.output_interval, one at the end) and from identities (tip.mass = 0 and no [tip] must give
// byte-identical histories; the consistent root reaction equals dP/dt at every row). Early stops
// are provoked through scenes: a J_cr of 1e-300 makes every step a quarter of the last (step
// collapse), ρA = 1e-300 with EI = 1e12 makes the initial accelerations overflow (nan), SIGINT
// and SIGTERM sent to the running process (interrupted). The scene keys of [time] added for
// `flexb run` are read in-process.
#include "flexb_runner.hpp"
#include "flexb_test_support.hpp"
#include "problem_definition/scene.hpp"
#include "time_integration/time_integration.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using flexb::testing::contains;
using flexb::testing::Csv;
using flexb::testing::json_number;
using flexb::testing::json_string;
using flexb::testing::kScenes;
using flexb::testing::read_csv;
using flexb::testing::run_flexb;
using flexb::testing::slurp;

namespace {
/// A two-element beam of constant length over 1 s: the scene the reader's [time] rules are
/// tried on, its [time] table last (line 9 its first key).
constexpr const char* kTwoElementScene =
    "[beam]\nrho_A = 1.0\nEI = 1.0\nelements = 2\n[axial]\nprofile = \"polynomial\"\nL0 = "
    "1.0\n[time]\nend = 1.0\n";

/// A fresh directory for one test.
const flexb::testing::TestDirs test_dir{"test_run"};

/// A copy of a shipped scene with [time] keys replaced (key → value text; a key the scene lacks
/// is added at the end of [time], the last table of every ch4 scene) and extra tables appended.
fs::path scene_copy(const fs::path& dir, const std::string& shipped,
                    const std::map<std::string, std::string>& time_keys,
                    const std::string& extra_tables = {}, const std::string& name = {}) {
  std::string text = slurp(kScenes / shipped);
  for (const auto& [key, value] : time_keys) {
    text = flexb::testing::set_key(text, key, value);
  }
  const fs::path p = dir / (name.empty() ? shipped : name);
  std::ofstream(p) << text << "\n" << extra_tables;
  return p;
}

/// Names in dir, hidden ones included.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

const std::vector<std::string> kSummaryKeys{
    "status",      "effects",      "steps",      "dt_min",         "dt_max",
    "cpu_seconds", "energy_start", "energy_end", "error_estimate", "max_local_error",
    "growth",      "t_reached",    "version"};

}  // namespace

// @req R-CLI-8 R-INT-7 R-OUT-2 R-OUT-1 R-OUT-7
// A short test case 1: history.csv has the contract's header, a row at t = 0, one at exactly
// each multiple of output_interval and the end; summary.json has every key of
// the contract; the directory holds exactly the two files (no temporary left), beside a file of
// the user's: the plots an earlier run left there are gone.
TEST(FlexbRun, WritesTheStreamedHistoryAndTheSummary) {
  const fs::path dir = test_dir("history");
  const double end = 0.05;
  const double interval = 1e-3;
  const fs::path scene = scene_copy(dir, "ch4-yuh-young-tc1.toml",
                                    {{"end", "0.05"}, {"output_interval", "1.0e-3"}});
  fs::create_directories(dir / "out");
  for (const char* earlier :
       {"balances.png", "energy.png", "snapshots.png", "animation.gif", "field.csv", "mine.txt"}) {
    std::ofstream(dir / "out" / earlier) << "from an earlier run";
  }
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << "no progress line in a run shorter than 10 s when stderr is "
                                  "not a terminal: " << r.err;
  EXPECT_EQ(listing(dir / "out"),
            (std::vector<std::string>{"history.csv", "mine.txt", "summary.json"}));

  const Csv h = read_csv(dir / "out" / "history.csv");
  EXPECT_EQ(h.header, (std::vector<std::string>{"t", "L", "tip_y", "energy", "dt",
                                                "error_estimate"}));
  const std::string summary = slurp(dir / "out" / "summary.json");
  for (const auto& key : kSummaryKeys) {
    EXPECT_TRUE(contains(summary, "\"" + key + "\":")) << key << " missing:\n" << summary;
  }
  EXPECT_EQ(json_string(summary, "status"), "completed");
  EXPECT_TRUE(contains(summary, "\"axial-motion\"")) << summary;
  EXPECT_TRUE(contains(summary, "\"physical-damping\"")) << summary;
  const double dt_max = json_number(summary, "dt_max");
  const double steps = json_number(summary, "steps");
  // Every step is shorter than the interval here (dt_max < 1e-3), so each of the
  // N = end/interval = 50 multiples gives exactly one row, the 50th being the end itself.
  ASSERT_LT(dt_max, interval) << summary;
  ASSERT_EQ(h.rows.size(), 51U);
  EXPECT_EQ(h.rows.front()[h.col("t")], 0.0);
  EXPECT_NEAR(h.rows.back()[h.col("t")], end, 1e-12 * end) << "the last step lands on t_end";
  for (std::size_t k = 1; k + 1 < h.rows.size(); ++k) {
    // Exactly on the output grid t_0 + k·interval (interpolated within its step), written with
    // 17 significant digits: the value read back is the double itself.
    EXPECT_EQ(h.rows[k][h.col("t")], static_cast<double>(k) * interval) << "row " << k;
  }
  EXPECT_GT(steps, static_cast<double>(h.rows.size())) << "rows are a sample of the steps";
  EXPECT_EQ(json_number(summary, "history_rows"), 51.0);
  // The summary's energies are the first and last rows' (same function, same state: exact).
  EXPECT_EQ(json_number(summary, "energy_start"), h.rows.front()[h.col("energy")]);
  EXPECT_EQ(json_number(summary, "energy_end"), h.rows.back()[h.col("energy")]);
  EXPECT_EQ(h.rows.front()[h.col("L")], 0.525);
  EXPECT_EQ(h.rows.front()[h.col("tip_y")], 0.024);
  // L = L0 + v t exactly up to round-off of the profile's evaluation.
  EXPECT_NEAR(h.rows.back()[h.col("L")], 0.525 - 0.1145 * end, 1e-14);
}

// @req R-OUT-8
// --field on a short test case 1 (4 elements, a row every 1 ms): per history row the 5 nodes
// from the clamped root (X = 0, y = 0, slope 0 exactly) to the tip, at X = L(t) (the sum of the
// element lengths: round-off of 4 additions, 1e-15 m) with the history's tip_y (the same DOF
// value, written by the same shortest round-trip formatter: equal).
TEST(FlexbRun, FieldWritesEveryNodeAtEveryRow) {
  const fs::path dir = test_dir("field");
  const fs::path scene = scene_copy(dir, "ch4-yuh-young-tc1.toml", {{"end", "0.01"}});
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string(), "--field"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "wrote " + (dir / "out" / "field.csv").string())) << r.out;
  const Csv h = read_csv(dir / "out" / "history.csv");
  const Csv f = read_csv(dir / "out" / "field.csv");
  EXPECT_EQ(f.header, (std::vector<std::string>{"t", "node", "X", "y", "slope"}));
  ASSERT_EQ(f.rows.size(), 5 * h.rows.size());
  for (std::size_t k = 0; k < h.rows.size(); ++k) {
    const std::vector<double>& root = f.rows[5 * k];
    const std::vector<double>& tip = f.rows[5 * k + 4];
    EXPECT_EQ(root[f.col("t")], h.rows[k][h.col("t")]);
    EXPECT_EQ(root[f.col("node")], 0.0);
    EXPECT_EQ(root[f.col("X")], 0.0);
    EXPECT_EQ(root[f.col("y")], 0.0);
    EXPECT_EQ(root[f.col("slope")], 0.0);
    EXPECT_EQ(tip[f.col("node")], 4.0);
    EXPECT_NEAR(tip[f.col("X")], h.rows[k][h.col("L")], 1e-15) << "row " << k;
    EXPECT_EQ(tip[f.col("y")], h.rows[k][h.col("tip_y")]) << "row " << k;
  }
  // Without --field no field.csv, and a reused directory loses the earlier one (R-OUT-7).
  ASSERT_EQ(run_flexb({"run", scene.string(), "--out", (dir / "out").string()}).status, 0);
  EXPECT_FALSE(fs::exists(dir / "out" / "field.csv"));
}

// @req R-INT-9 R-CLI-8
// The interpolated tip against a step-aligned run: short test case 1 with a constant step of
// 1e-5 s (100 steps per 1e-3 s interval: every row a step end) and of 1.7e-5 s (not aligned:
// rows interpolated). Both are Newmark runs of the same scene; their tips differ by their own
// global errors (O(Δt²)) plus the interpolation's (O(Δt⁴)): measured 3.7e-9 m; the bound 1e-7 m
// leaves a factor 25 for round-off across platforms and is far below what the old rule — the
// first step at or after each row's time, up to 1.7e-5 s late — made of it: up to
// |tip velocity| · 1.7e-5 s ≈ 6e-6 m (the tip moves at up to 0.36 m/s in these rows).
TEST(FlexbRun, InterpolatedTipAgreesWithAStepAlignedRun) {
  const fs::path dir = test_dir("grid");
  const auto history = [&](const std::string& dt, const std::string& name) {
    const fs::path scene = scene_copy(dir, "ch4-yuh-young-tc1.toml",
                                      {{"end", "0.02"}, {"step", "\"constant\""}, {"dt", dt}},
                                      {}, name + ".toml");
    const auto r = run_flexb({"run", scene.string(), "--out", (dir / name).string()});
    EXPECT_EQ(r.status, 0) << r.err;
    return read_csv(dir / name / "history.csv");
  };
  const Csv aligned = history("1.0e-5", "aligned");
  const Csv interpolated = history("1.7e-5", "interpolated");
  ASSERT_EQ(aligned.rows.size(), 21U);
  ASSERT_EQ(interpolated.rows.size(), 21U);
  double worst = 0.0;
  for (std::size_t k = 0; k < aligned.rows.size(); ++k) {
    EXPECT_EQ(interpolated.rows[k][interpolated.col("t")], aligned.rows[k][aligned.col("t")]);
    worst = std::max(worst, std::abs(interpolated.rows[k][interpolated.col("tip_y")] -
                                     aligned.rows[k][aligned.col("tip_y")]));
  }
  EXPECT_LT(worst, 1e-7);
}

// @req R-CLI-8 R-CLI-7
// --invariants adds both sides of (4.7), (4.6) and (2.42); the consistent root reaction equals
// dP/dt at every row (the FE identity of Sec. 4.1.3 that the invariants module states; it holds
// without physical damping, which the reaction leaves out: the undamped similarity scene, 0.02 s
// from its start at L = 1 m).
TEST(FlexbRun, InvariantsAddTheBalances) {
  const fs::path dir = test_dir("invariants");
  const fs::path scene = scene_copy(dir, "ch4-similarity-n4.toml",
                                    {{"end", "0.0885563"}, {"output_interval", "5.0e-3"}});
  const auto r =
      run_flexb({"run", scene.string(), "--out", (dir / "out").string(), "--invariants", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv h = read_csv(dir / "out" / "history.csv");
  EXPECT_EQ(h.header, (std::vector<std::string>{"t", "L", "tip_y", "energy", "dt",
                                                "error_estimate", "P", "dP_dt", "shear_root",
                                                "root_reaction", "Q", "dQ_dt", "Q_rhs", "H_tt",
                                                "dH_dt", "H_rhs"}));
  ASSERT_GE(h.rows.size(), 4U);
  for (const auto& row : h.rows) {
    const double lhs = row[h.col("dP_dt")];
    const double reaction = row[h.col("root_reaction")];
    // dP/dt is a Richardson central difference (O(ε⁴), ε = 1e-6 s) of an exact quadrature, and
    // the reaction equals it when the free rows are in equilibrium, which Newmark enforces at
    // every accepted state to the LU solve's round-off: 1e-6 relative leaves orders of room.
    EXPECT_NEAR(lhs, reaction, 1e-6 * std::abs(reaction)) << "t = " << row[0];
  }
}

// @req R-EFF-2 R-CLI-8
// tip.mass = 0 and no [tip] give byte-identical histories (an effect of zero magnitude is its
// absence).
TEST(FlexbRun, ZeroTipMassIsNoTipMass) {
  const fs::path dir = test_dir("tipmass");
  const std::map<std::string, std::string> keys{{"end", "0.03"}};
  const fs::path plain = scene_copy(dir, "ch4-yuh-young-tc4.toml", keys);
  const fs::path zero =
      scene_copy(dir, "ch4-yuh-young-tc4.toml", keys, "[tip]\nmass = 0.0\n", "zero-tip.toml");
  const auto a = run_flexb({"run", plain.string(), "--out", (dir / "a").string()});
  const auto b = run_flexb({"run", zero.string(), "--out", (dir / "b").string()});
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const std::string ha = slurp(dir / "a" / "history.csv");
  EXPECT_GT(ha.size(), 100U);
  EXPECT_EQ(ha, slurp(dir / "b" / "history.csv"));
  EXPECT_FALSE(contains(slurp(dir / "b" / "summary.json"), "tip-mass"));
}

// @req R-INT-10 R-CLI-12 R-CLI-20
// Regression (hard case 1, a constant step that can never reach the end): time.dt = 1e-300 s
// over 0.02 s needs 2e298 steps, more than time.max_steps (default 10⁷): refused at the start
// with exit 2 naming the key, before any file is written. time.max_steps = 50 with the
// adaptive step stops with "budget-exceeded" after 50 steps, exit 1, both files final; the
// run said so at its start (its probe of 50 steps reached less than time.end).
TEST(FlexbRun, StepBudgetRefusesAndStops) {
  const fs::path dir = test_dir("budget");
  const fs::path tiny = scene_copy(dir, "ch4-yuh-young-tc1.toml",
                                   {{"end", "0.02"}, {"step", "\"constant\""}, {"dt", "1.0e-300"}});
  const auto r = run_flexb({"run", tiny.string(), "--out", (dir / "tiny").string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "time.max_steps")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "tiny" / "history.csv"));
  const fs::path few =
      scene_copy(dir, "ch4-yuh-young-tc1.toml", {{"end", "0.02"}, {"max_steps", "50"}},
                 {}, "few.toml");
  const auto f = run_flexb({"run", few.string(), "--out", (dir / "few").string()});
  EXPECT_EQ(f.status, 1) << f.err;
  EXPECT_TRUE(contains(f.err, "flexb run: warning: time.max_steps = 50: the run needs about"))
      << f.err;
  const std::string summary = slurp(dir / "few" / "summary.json");
  EXPECT_EQ(json_string(summary, "status"), "budget-exceeded");
  EXPECT_EQ(json_number(summary, "steps"), 50.0);
  EXPECT_TRUE(contains(summary, "max_steps = 50")) << summary;
  EXPECT_EQ(listing(dir / "few"), (std::vector<std::string>{"history.csv", "summary.json"}));
  const fs::path fraction = scene_copy(dir, "ch4-yuh-young-tc1.toml", {{"max_steps", "2.5"}},
                                       {}, "fraction.toml");
  const auto g = run_flexb({"run", fraction.string(), "--out", (dir / "fraction").string()});
  EXPECT_EQ(g.status, 2) << g.err;
  EXPECT_TRUE(contains(g.err, "time.max_steps")) << g.err;
}

// @req R-INT-13
// time.max_rows reaches the integrator: test case 1 over 0.05 s with a row per step (about 60
// jerk steps) and max_rows = 10 writes at most 12 rows, the last at time.end; a run within its
// budget draws no warning.
TEST(FlexbRun, MaxRowsBoundsTheHistory) {
  const fs::path dir = test_dir("max_rows");
  const fs::path scene = scene_copy(dir, "ch4-yuh-young-tc1.toml", {{"end", "0.05"}});
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string(), "--set",
                            "time.output_interval=0", "--set", "time.max_rows=10"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(contains(r.err, "warning")) << r.err;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_GT(json_number(summary, "steps"), 12.0);
  EXPECT_LE(json_number(summary, "history_rows"), 12.0);
  EXPECT_GE(json_number(summary, "history_rows"), 10.0);
}

// @req R-CLI-12
// Regression (hard case 11): --out "" is refused (exit 2), not the current directory.
TEST(FlexbRun, EmptyOutIsRefused) {
  const fs::path dir = test_dir("empty-out");
  const fs::path scene = scene_copy(dir, "ch4-yuh-young-tc1.toml", {{"end", "0.01"}});
  const auto r = run_flexb({"run", scene.string(), "--out", ""}, dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir / "history.csv"));
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
}

// @req R-CLI-9 R-INT-6 R-CLI-2
// A J_cr of 1e-300 asks every step to shrink by the factor limit 4 until it is below the floor:
// status "step-collapse", exit 1, the history up to the last accepted state, both files final.
TEST(FlexbRun, StepCollapseIsAStatus) {
  const fs::path dir = test_dir("collapse");
  const fs::path scene = scene_copy(dir, "ch4-yuh-young-tc1.toml", {{"jerk_critical", "1.0e-300"}});
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "step collapse")) << r.err;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_EQ(json_string(summary, "status"), "step-collapse");
  EXPECT_TRUE(contains(summary, "below the floor")) << summary;
  const Csv h = read_csv(dir / "out" / "history.csv");
  ASSERT_EQ(h.rows.size(), 2U) << "t = 0 and the last accepted state";
  EXPECT_EQ(h.rows.back()[h.col("t")], json_number(summary, "t_reached"));
  // The last row carries the step that reached it and its estimate, not nan.
  EXPECT_GT(h.rows.back()[h.col("dt")], 0.0);
  EXPECT_FALSE(contains(slurp(dir / "out" / "history.csv"), "nan"));
  EXPECT_EQ(listing(dir / "out"), (std::vector<std::string>{"history.csv", "summary.json"}));
  // The same through an explicit floor: the first step of 1e-6 s wants to grow ×4 (R-INT-2),
  // then shrinks; a floor just below the initial step is crossed within a few steps.
  const fs::path floor = scene_copy(dir, "ch4-yuh-young-tc1.toml",
                                    {{"jerk_critical", "1.0e-300"}, {"dt_floor", "9.9e-7"}});
  const auto f = run_flexb({"run", floor.string(), "--out", (dir / "floor").string()});
  EXPECT_EQ(f.status, 1) << f.err;
  const std::string fs_summary = slurp(dir / "floor" / "summary.json");
  EXPECT_EQ(json_string(fs_summary, "status"), "step-collapse");
  EXPECT_TRUE(contains(fs_summary, "floor 9.9e-07 s")) << fs_summary;
}

// @req R-HARD-3 R-CLI-9
// A beam of a micrometre (axial.L0 = 1e-6 m, inside the reader's range; 4 elements, ρA = 1,
// EI = 5.345, tip_deflection = 1e-7 m, time.end = 1e-3 s, the default step): its solves are
// equilibrated, so the static tip-load shape is formed and the run steps before it stops with
// its reason — the default jerk step of 1e-6 s spans a million periods of the first mode
// (7.7e-13 s), so the step does not resolve the motion — not singular-system at t = 0.
// energy_start is the tip load's strain energy 3 EI y²/(2 L³) = 80175 J (the FE static shape is
// the exact cubic): 1e-9 relative for the round-off of the solve and summary.json's digits.
TEST(FlexbRun, MicrometreBeamStartsFromItsTipLoadShape) {
  const fs::path dir = test_dir("micrometre");
  const fs::path scene = dir / "micrometre.toml";
  std::ofstream(scene) << "title = \"1 um\"\n[beam]\nrho_A = 1.0\nEI = 5.345\nelements = 4\n"
                          "[axial]\nprofile = \"polynomial\"\nL0 = 1.0e-6\nv = 0.0\na = 0.0\n"
                          "[initial]\ntip_deflection = 1.0e-7\n[time]\nend = 1.0e-3\n";
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string()});
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_NE(json_string(summary, "status"), "singular-system") << r.err;
  EXPECT_GE(json_number(summary, "steps"), 1.0) << r.err;
  EXPECT_NEAR(json_number(summary, "energy_start"), 80175.0, 80175.0 * 1e-9);
  const Csv h = read_csv(dir / "out" / "history.csv");
  EXPECT_GE(h.rows.size(), 2U) << "t = 0 and at least one step";
}

// @req R-CLI-9 R-INT-6
// ρA = 1e-300 kg/m with EI = 1e12 N m² (both inside the reader's ranges) makes K Y / M overflow:
// the first step is non-finite; status "nan", exit 1, the row at t = 0 kept.
TEST(FlexbRun, NonFiniteStateIsAStatus) {
  const fs::path dir = test_dir("nan");
  const fs::path scene = dir / "overflow.toml";
  std::ofstream(scene) << "[beam]\nrho_A = 1e-300\nEI = 1e12\nelements = 2\n"
                          "[axial]\nprofile = \"polynomial\"\nL0 = 0.5\n"
                          "[initial]\ntip_deflection = 0.01\n[time]\nend = 0.01\n";
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_EQ(json_string(summary, "status"), "nan");
  EXPECT_TRUE(contains(summary, "non-finite")) << summary;
  const Csv h = read_csv(dir / "out" / "history.csv");
  ASSERT_EQ(h.rows.size(), 1U);
  EXPECT_EQ(h.rows.front()[h.col("t")], 0.0);
}

// @req R-CLI-8 R-INT-6
// App. F: L = 0.2 + t through U1 = 4.01 (t = 9 s); the growth of the tip deflection is physics:
// status "completed", exit 0, growth = max |tip_y| / |tip_y(t_0)| reported. Started at
// t = 2 s (L = 2.2 m, U = 0.95) from the scene's 0.024 m tip-load shape at rest: this skips the
// stiff short-beam start (24 368 of the full run's steps are spent there) and keeps the test to
// about 10³ steps. Observed: growth 2.82 with the maximum at t = 14 s; the full run from t = 0
// grows 4.7-fold. 2 is a floor well above the 1.0 of a response that does not grow.
TEST(FlexbRun, DivergenceGrowthIsPhysics) {
  const fs::path dir = test_dir("divergence");
  const fs::path scene = scene_copy(dir, "ch4-divergence-appf.toml",
                                    {{"start", "2.0"}, {"output_interval", "0.1"}});
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_EQ(json_string(summary, "status"), "completed");
  const double growth = json_number(summary, "growth");
  EXPECT_GT(growth, 2.0) << summary;
  const Csv h = read_csv(dir / "out" / "history.csv");
  double max_tip = 0.0;
  double t_at_max = 0.0;
  for (const auto& row : h.rows) {
    if (std::abs(row[h.col("tip_y")]) > max_tip) {
      max_tip = std::abs(row[h.col("tip_y")]);
      t_at_max = row[h.col("t")];
    }
  }
  EXPECT_DOUBLE_EQ(growth, max_tip / 0.024);
  EXPECT_EQ(h.rows.front()[h.col("t")], 2.0);
  EXPECT_GT(t_at_max, 9.0) << "the largest deflection comes after U1 is passed (t = 9 s)";
}

namespace {

/// Starts flexb asynchronously with stdout/stderr to files in dir; returns its pid.
pid_t spawn_flexb(const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<std::string> argv{FLEXB_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  return flexb::testing::start_process(std::move(argv), dir / "stdout", dir / "stderr");
}

/// Runs test case 1 with a constant step of 1e-7 s and a row every step (1.4e7 steps, so
/// time.max_steps is raised past the default 1e7, and time.max_rows = 0 keeps every row: long in
/// every build), waits until its hidden temporary history has rows on disk (written while the run
/// goes on: streamed), sends sig and returns the exit status. (With the default max_rows the rows
/// come every 1,400 steps and the wait for the first buffer on disk took 27 s under ASan.)
int interrupt_run(const fs::path& dir, const int sig, std::uintmax_t& streamed_bytes) {
  const fs::path out = dir / "out";
  const fs::path scene =
      scene_copy(dir, "ch4-yuh-young-tc1.toml",
                 {{"step", "\"constant\""}, {"dt", "1.0e-7"}, {"output_interval", "0.0"},
                  {"max_steps", "20000000"}, {"max_rows", "0"}});
  const pid_t pid = spawn_flexb({"run", scene.string(), "--out", out.string()}, dir);
  if (pid < 0) {
    return -2;
  }
  const fs::path temporary = out / (".history.csv.tmp-" + std::to_string(pid));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  streamed_bytes = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(temporary, ec);
    if (!ec && size > 1000) {  // more than the header: rows reach the file
      streamed_bytes = size;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, sig);
  return flexb::testing::exit_status(pid);
}

}  // namespace

// @req R-CLI-9 R-OUT-1 R-OUT-2
// SIGINT and SIGTERM during a run: the run stops at the next step with status "interrupted",
// exit status 1, the history up to that instant and the summary committed, no hidden temporary
// left. The history grows on disk while the run goes on (streamed, not kept in memory).
TEST(FlexbRun, InterruptFinishesTheFiles) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGTERM");
    const fs::path dir = test_dir(sig == SIGINT ? "sigint" : "sigterm");
    std::uintmax_t streamed = 0;
    const int status = interrupt_run(dir, sig, streamed);
    EXPECT_EQ(status, 1) << slurp(dir / "stderr");
    EXPECT_GT(streamed, 1000U) << "the temporary history grew while the run went on";
    ASSERT_TRUE(fs::exists(dir / "out" / "summary.json")) << slurp(dir / "stderr");
    const std::string summary = slurp(dir / "out" / "summary.json");
    EXPECT_EQ(json_string(summary, "status"), "interrupted");
    EXPECT_EQ(json_number(summary, "signal"), static_cast<double>(sig));
    const double t_reached = json_number(summary, "t_reached");
    EXPECT_LT(t_reached, 1.4) << "stopped before time.end";
    const Csv h = read_csv(dir / "out" / "history.csv");
    ASSERT_GE(h.rows.size(), 2U);
    EXPECT_EQ(h.rows.back()[h.col("t")], t_reached) << "the history ends where the run stopped";
    EXPECT_EQ(listing(dir / "out"), (std::vector<std::string>{"history.csv", "summary.json"}));
  }
}

// @req R-CLI-13
// SIGINT and SIGTERM during flexb stability (a 100-element sweep of the full spectrum: each
// of hundreds of samples of U a 400 x 400 eigen-solve): the sweep stops at its next sample,
// exit status 1, the message names the command and the signal, and neither the loci file nor
// a temporary of it exists. The signal is sent 1.5 s after the start (the scene is read and
// the handler installed well within it; the sweep lasts far longer).
TEST(FlexbStability, InterruptWritesNothing) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGTERM");
    const fs::path dir = test_dir(sig == SIGINT ? "stability-sigint" : "stability-sigterm");
    const fs::path loci = dir / "out" / "loci.csv";
    fs::create_directories(loci.parent_path());
    const pid_t pid = spawn_flexb({"stability", (kScenes / "ch5-table5.1-n10.toml").string(),
                                   "--set", "beam.elements=100", "--modes", "0", "--loci",
                                   loci.string(), "--quiet"},
                                  dir);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ::kill(pid, sig);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping";
    EXPECT_EQ(WEXITSTATUS(status), 1) << slurp(dir / "stderr");
    EXPECT_TRUE(contains(slurp(dir / "stderr"), "flexb stability: interrupted by signal " +
                                                    std::to_string(sig)))
        << slurp(dir / "stderr");
    EXPECT_TRUE(listing(loci.parent_path()).empty());
  }
}

// @req R-CLI-2 R-CLI-8 R-OUT-9
// Bad arguments and scenes flexb run cannot integrate: exit 2 with a message naming the cause
// (also an animation that would replace the scene).
TEST(FlexbRun, BadInputExitsTwo) {
  const fs::path dir = test_dir("bad");
  const std::string tc1 = (kScenes / "ch4-yuh-young-tc1.toml").string();
  const auto no_out = run_flexb({"run", tc1});
  EXPECT_EQ(no_out.status, 2);
  EXPECT_TRUE(contains(no_out.err, "--out")) << no_out.err;
  const auto no_scene = run_flexb({"run", "--out", (dir / "x").string()});
  EXPECT_EQ(no_scene.status, 2);
  EXPECT_TRUE(contains(no_scene.err, "scene")) << no_scene.err;
  const auto missing = run_flexb({"run", (dir / "none.toml").string(), "--out", dir.string()});
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(contains(missing.err, "none.toml")) << missing.err;
  const auto pipe = run_flexb({"run", (kScenes / "example-pipe.toml").string(), "--out",
                               (dir / "pipe").string()});
  EXPECT_EQ(pipe.status, 2);
  EXPECT_TRUE(contains(pipe.err, "pipe")) << pipe.err;
  const auto animate_scene = run_flexb({"run", tc1, "--out", (dir / "a").string(),
                                        "--animate=" + tc1});
  EXPECT_EQ(animate_scene.status, 2);
  EXPECT_TRUE(contains(animate_scene.err, "--animate")) << animate_scene.err;
  EXPECT_FALSE(fs::exists(dir / "a")) << "refused before anything is written";
  const fs::path no_time = dir / "no-time.toml";
  std::ofstream(no_time) << "[beam]\nrho_A = 1.0\nEI = 1.0\nelements = 2\n"
                            "[axial]\nprofile = \"polynomial\"\nL0 = 1.0\n";
  const auto t = run_flexb({"run", no_time.string(), "--out", (dir / "t").string()});
  EXPECT_EQ(t.status, 2);
  EXPECT_TRUE(contains(t.err, "no-time.toml")) << t.err;
  EXPECT_TRUE(contains(t.err, "[time]")) << t.err;
  const fs::path pinned = dir / "pinned.toml";
  std::ofstream(pinned) << "[beam]\nrho_A = 1.0\nEI = 1.0\nelements = 2\n"
                           "[axial]\nprofile = \"polynomial\"\nL0 = 1.0\n"
                           "[tip]\nsupport = \"pinned\"\n[time]\nend = 0.01\n";
  const auto inv = run_flexb(
      {"run", pinned.string(), "--out", (dir / "p").string(), "--invariants"});
  EXPECT_EQ(inv.status, 2);
  EXPECT_TRUE(contains(inv.err, "pinned.toml:9: tip.support")) << inv.err;
  const fs::path deflected = dir / "deflected.toml";
  std::ofstream(deflected) << slurp(pinned) << "[initial]\ntip_deflection = 0.01\n";
  const auto d = run_flexb({"run", deflected.string(), "--out", (dir / "d").string()});
  EXPECT_EQ(d.status, 2);
  EXPECT_TRUE(contains(d.err, "initial.tip_deflection")) << d.err;
  // The output directory is a file: an OutputError naming it, exit 2, nothing written.
  const fs::path file = dir / "a-file";
  std::ofstream(file) << "x";
  const auto o = run_flexb({"run", tc1, "--out", file.string()});
  EXPECT_EQ(o.status, 2);
  EXPECT_TRUE(contains(o.err, "a-file")) << o.err;
  // A pinned tip without --invariants runs; its energy (stated for a free tip) is null.
  const auto ok = run_flexb({"run", pinned.string(), "--out", (dir / "ok").string()});
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(contains(slurp(dir / "ok" / "summary.json"), "\"energy_start\": null"));
}

// @req R-CLI-11
// The [time] keys added to the original ones: step = "error" with tolerance, method =
// "generalized-alpha" with rho_inf, dt_floor; read, written back by the resolved TOML, refused
// where they would be ignored.
TEST(FlexbRun, TimeKeysOfTheIntegrator) {
  namespace sc = flexb::scene;
  const std::string base = kTwoElementScene;
  const sc::Scene d = sc::read_scene(base, "default.toml");
  EXPECT_EQ(d.time->method, sc::Method::newmark);
  EXPECT_EQ(d.time->step, sc::StepControl::adaptive);
  EXPECT_EQ(d.time->dt_floor, 0.0);
  const sc::Scene e = sc::read_scene(base +
                                         "step = \"error\"\ntolerance = 1e-6\nmethod = "
                                         "\"generalized-alpha\"\nrho_inf = 0.5\ndt_floor = 1e-9\n",
                                     "error.toml");
  EXPECT_EQ(e.time->step, sc::StepControl::error);
  EXPECT_EQ(e.time->tolerance, 1e-6);
  EXPECT_EQ(e.time->method, sc::Method::generalized_alpha);
  EXPECT_EQ(e.time->rho_inf, 0.5);
  EXPECT_EQ(e.time->dt_floor, 1e-9);
  const sc::Scene back = sc::read_scene(sc::resolved_toml(e), "back.toml");
  EXPECT_EQ(back.time->step, e.time->step);
  EXPECT_EQ(back.time->tolerance, e.time->tolerance);
  EXPECT_EQ(back.time->method, e.time->method);
  EXPECT_EQ(back.time->rho_inf, e.time->rho_inf);
  EXPECT_EQ(back.time->dt_floor, e.time->dt_floor);
  EXPECT_STREQ(sc::to_string(sc::Method::generalized_alpha), "generalized-alpha");
  EXPECT_STREQ(sc::to_string(sc::StepControl::error), "error");
  const auto refused = [&](const std::string& extra, const std::string& key, const int line) {
    try {
      (void)sc::read_scene(base + extra, "bad.toml");
      ADD_FAILURE() << extra << " accepted";
    } catch (const sc::SceneError& err) {
      EXPECT_EQ(err.key(), key) << err.what();
      EXPECT_EQ(err.line(), line) << err.what();
    }
  };
  refused("tolerance = 1e-6\n", "time.tolerance", 10);  // only with step = "error"
  refused("rho_inf = 0.5\n", "time.rho_inf", 10);       // only with generalised-α
  refused("step = \"constant\"\ndt_floor = 1e-9\n", "time.dt_floor", 11);
  refused("method = \"runge-kutta\"\n", "time.method", 10);
  refused("step = \"error\"\ntolerance = 0.0\n", "time.tolerance", 11);
  refused("method = \"generalized-alpha\"\nrho_inf = 1.5\n", "time.rho_inf", 11);
  refused("dt_floor = 1e-6\n", "time.dt_floor", 10);  // not below dt = 1e-6
}

// @req R-INT-20
// time.method = "radau-iia" reads (with step = "error" or "constant"), is written back by the
// resolved TOML, and the default step = "adaptive" (the jerk rule, Newmark's) is refused with it,
// naming time.method at its line.
TEST(FlexbRun, TimeMethodRadauIIA) {
  namespace sc = flexb::scene;
  const std::string base = kTwoElementScene;
  const sc::Scene e = sc::read_scene(
      base + "step = \"error\"\ntolerance = 1e-8\nmethod = \"radau-iia\"\n", "radau.toml");
  EXPECT_EQ(e.time->method, sc::Method::radau_iia);
  EXPECT_EQ(sc::read_scene(sc::resolved_toml(e), "back.toml").time->method, sc::Method::radau_iia);
  EXPECT_STREQ(sc::to_string(sc::Method::radau_iia), "radau-iia");
  try {
    (void)sc::read_scene(base + "method = \"radau-iia\"\n", "bad.toml");
    ADD_FAILURE() << "radau-iia with the jerk rule accepted";
  } catch (const sc::SceneError& err) {
    EXPECT_EQ(err.key(), "time.method") << err.what();
    EXPECT_EQ(err.line(), 10) << err.what();
  }
}

// @req R-INT-23
// time.method = "auto" (the reader's rules): it reads with step = "error", time.tolerance then
// a tip-error target in m in [1e-12, 1] (a relative tolerance's range (0, 1] does not apply),
// and is written back by the resolved TOML; without step = "error" it is refused naming
// time.method at its line, a target outside its range naming time.tolerance.
TEST(FlexbRun, TimeMethodAutoReaderRules) {
  namespace sc = flexb::scene;
  const std::string base = kTwoElementScene;
  const sc::Scene e = sc::read_scene(
      base + "step = \"error\"\ntolerance = 1e-7\nmethod = \"auto\"\n", "auto.toml");
  EXPECT_EQ(e.time->method, sc::Method::automatic);
  EXPECT_EQ(e.time->tolerance, 1e-7);
  const sc::Scene back = sc::read_scene(sc::resolved_toml(e), "back.toml");
  EXPECT_EQ(back.time->method, sc::Method::automatic);
  EXPECT_EQ(back.time->tolerance, 1e-7);
  EXPECT_STREQ(sc::to_string(sc::Method::automatic), "auto");
  const auto refused = [&](const std::string& extra, const std::string& key, const int line) {
    try {
      (void)sc::read_scene(base + extra, "bad.toml");
      ADD_FAILURE() << "accepted: " << extra;
    } catch (const sc::SceneError& err) {
      EXPECT_EQ(err.key(), key) << err.what();
      EXPECT_EQ(err.line(), line) << err.what();
    }
  };
  refused("method = \"auto\"\n", "time.method", 10);  // the default step = "adaptive"
  refused("step = \"constant\"\nmethod = \"auto\"\n", "time.method", 11);
  refused("step = \"error\"\nmethod = \"auto\"\ntolerance = 2.0\n", "time.tolerance", 12);
  refused("step = \"error\"\nmethod = \"auto\"\ntolerance = 1e-13\n", "time.tolerance", 12);
}

// @req R-INT-23
// A run with time.method = "auto" (test case 1, 20 ms): summary.json names the method and the
// relative tolerance chosen (target / S with S = 3 × 0.024 / (2 × 0.525) m, the tip slope of the
// initial shape, times the calibration), the request, the target, the check runs and that the
// estimate met the target (docs/outputs.md).
TEST(FlexbRun, TimeMethodAutoSummary) {
  const fs::path dir = test_dir("auto-method");
  const fs::path scene = scene_copy(dir, "ch4-yuh-young-tc1.toml",
                                    {{"end", "0.02"},
                                     {"step", "\"error\""},
                                     {"tolerance", "1.0e-6"},
                                     {"method", "\"auto\""}});
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string(), "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_EQ(json_string(summary, "method"), "radau-iia");
  EXPECT_EQ(json_string(summary, "method_requested"), "auto");
  EXPECT_EQ(json_string(summary, "step_control"), "error");
  EXPECT_EQ(json_number(summary, "error_target"), 1e-6);
  const double scale = 1.5 * 0.024 / 0.525;
  EXPECT_NEAR(json_number(summary, "error_scale"), scale, 1e-12);
  EXPECT_GE(json_number(summary, "target_runs"), 2.0);
  EXPECT_LE(json_number(summary, "target_estimate"), 3e-6);
  EXPECT_TRUE(contains(summary, "\"target_met\": true")) << summary;
}

// @req R-CLI-11 R-CLI-8
// A run with the error-controlled step and generalised-α: the summary names both, and every
// accepted step's estimate is within the tolerance (the control rejects the others).
TEST(FlexbRun, ErrorControlledGeneralizedAlphaRun) {
  const fs::path dir = test_dir("error-control");
  const fs::path scene = scene_copy(dir, "ch4-yuh-young-tc2.toml",
                                    {{"end", "0.05"},
                                     {"step", "\"error\""},
                                     {"tolerance", "1.0e-5"},
                                     {"method", "\"generalized-alpha\""},
                                     {"rho_inf", "0.6"}});
  const auto r = run_flexb({"run", scene.string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_EQ(json_string(summary, "method"), "generalized-alpha");
  EXPECT_EQ(json_string(summary, "step_control"), "error");
  EXPECT_EQ(json_number(summary, "tolerance"), 1e-5);
  EXPECT_EQ(json_number(summary, "rho_inf"), 0.6);
  EXPECT_LE(json_number(summary, "max_local_error"), 1e-5);
  EXPECT_GT(json_number(summary, "error_estimate"), 0.0);
  const Csv h = read_csv(dir / "out" / "history.csv");
  for (const auto& row : h.rows) {
    EXPECT_LE(row[h.col("error_estimate")], 1e-5) << "t = " << row[0];
  }
}

// @req R-INT-11 R-CLI-8
// A hard case (generalised-α reporting a wrong result as completed), shortened: test case 1's
// beam retracting from L0 = 0.02 m to 1 mm under generalised-α with ρ∞ = 0 and error control
// (tolerance 1e-2, so a few hundred steps). Newmark's error control keeps the energy at ~1 J there (measured 1.00 J, 390 884
// steps: too long for a test); ρ∞ = 0 lets the accepted steps annihilate it (1e-20 J at the
// end before the check). The run must end "unresolved-step" (exit 1) at its last good state,
// not "completed"; over the first 5 ms (before the state is far below its peak) it completes.
TEST(FlexbRun, AnnihilatingStepIsNotCompleted) {
  const fs::path dir = test_dir("annihilation");
  const std::map<std::string, std::string> keys{{"end", "0.16593886462882096"},
                                                {"step", "\"error\""},
                                                {"tolerance", "1.0e-2"},
                                                {"method", "\"generalized-alpha\""},
                                                {"rho_inf", "0.0"}};
  const fs::path scene = scene_copy(dir, "example-retraction.toml", keys);
  const std::vector<std::string> shorter{"--set", "axial.L0=0.02", "--set",
                                         "initial.tip_deflection=0.0004"};
  std::vector<std::string> args{"run", scene.string(), "--out", (dir / "out").string()};
  args.insert(args.end(), shorter.begin(), shorter.end());
  const auto r = run_flexb(args);
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_EQ(json_string(summary, "status"), "unresolved-step");
  EXPECT_TRUE(contains(json_string(summary, "message"), "rho_inf")) << summary;
  EXPECT_LT(json_number(summary, "t_reached"), 0.16593886462882096);
  std::vector<std::string> early = args;
  early[3] = (dir / "early").string();
  early.insert(early.end(), {"--set", "time.end=0.005"});
  const auto e = run_flexb(early);
  EXPECT_EQ(e.status, 0) << e.err;
}

namespace {
bool has_matplotlib() {
  const char* env = std::getenv("FLEXB_PYTHON");
  const std::string python = env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
  return std::system((python + " -c 'import matplotlib' 2>/dev/null").c_str()) == 0;
}
bool is_png(const fs::path& p) {
  const std::string head = slurp(p).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}
}  // namespace

// @req R-OUT-6 R-OUT-9 R-CLI-7 R-CLI-17
// --plot draws history.png, energy.png and snapshots.png beside the outputs (balances.png with
// --invariants), writing field.csv for the snapshots; --plot=FILE draws one figure into FILE, a
// relative FILE inside --out, and --animate=FILE a GIF there (its signature). Each PNG has the
// PNG signature and the scene's title; every file written is named on standard output.
TEST(FlexbRun, PlotsArePngs) {
  if (!has_matplotlib()) {
    GTEST_SKIP() << "python3-matplotlib is not installed";
  }
  const fs::path dir = test_dir("plot");
  const fs::path scene =
      scene_copy(dir, "ch4-yuh-young-tc1.toml", {{"end", "0.02"}, {"output_interval", "1.0e-3"}});
  const auto r = run_flexb(
      {"run", scene.string(), "--out", (dir / "out").string(), "--plot", "--invariants"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file : {"history.csv", "field.csv", "summary.json", "history.png",
                           "energy.png", "balances.png", "snapshots.png"}) {
    EXPECT_TRUE(contains(r.out, "wrote " + (dir / "out" / file).string() + "\n")) << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "animation.gif")) << "only with --animate";
  for (const char* png : {"history.png", "energy.png", "balances.png", "snapshots.png"}) {
    EXPECT_TRUE(is_png(dir / "out" / png)) << png << ": " << r.err;
    EXPECT_TRUE(contains(slurp(dir / "out" / png),
                         "Yuh & Young (1991) test case 1 (constant-velocity retraction)"))
        << png << ": no title";
  }
  const fs::path one = dir / "one.png";
  const auto f =
      run_flexb({"run", scene.string(), "--out", (dir / "out2").string(), "--plot=" + one.string()});
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_TRUE(is_png(one)) << f.err;
  EXPECT_FALSE(fs::exists(dir / "out2" / "history.png"));
  const auto rel = run_flexb({"run", scene.string(), "--out", "out3", "--plot=one.png",
                              "--animate=movie.gif", "--set", "time.end=0.005"},
                             dir);
  ASSERT_EQ(rel.status, 0) << rel.err;
  EXPECT_TRUE(is_png(dir / "out3" / "one.png")) << rel.err;
  EXPECT_TRUE(contains(rel.out, "wrote out3/one.png\n")) << rel.out;
  EXPECT_EQ(slurp(dir / "out3" / "movie.gif").substr(0, 6), "GIF89a") << rel.err;
  EXPECT_TRUE(contains(rel.out, "wrote out3/movie.gif\n")) << rel.out;
  EXPECT_FALSE(fs::exists(dir / "out3" / "snapshots.png")) << "--plot=FILE: one figure";
}

// @req R-CLI-10
// --version names the commit the binary was built from: the text of `git describe --always
// --dirty` at build time, which for an unchanged tree is the text now.
TEST(FlexbRun, VersionNamesTheCommitBuilt) {
  const fs::path dir = test_dir("version");
  const std::string cmd = "git -C " + std::string(FLEXB_SOURCE_DIR) +
                          " describe --always --dirty > " + (dir / "describe").string() +
                          " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) {
    GTEST_SKIP() << "not a git checkout (the version then says 'unknown commit')";
  }
  std::string described = slurp(dir / "describe");
  while (!described.empty() && (described.back() == '\n' || described.back() == '\r')) {
    described.pop_back();
  }
  const auto v = run_flexb({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_TRUE(contains(v.out, "(commit " + described + ")")) << v.out << " vs " << described;
}

namespace {
/// ÿ + ω² y = 0, ω = 2 rad/s (one DOF).
class Oscillator final : public flexb::dyn::SecondOrderSystem {
public:
  [[nodiscard]] flexb::la::Index n_dofs() const override { return 1; }
  [[nodiscard]] flexb::dyn::FormResult matrices(const double /*t*/,
                                                flexb::dyn::SystemMatrices& out) const override {
    out.M = flexb::la::identity(1);
    out.C = flexb::la::zeros(1, 1);
    out.K = 4.0 * flexb::la::identity(1);
    out.F = flexb::la::zeros(1);
    return {};
  }
};
}  // namespace

// @req R-CLI-9
// The integrator's stop request (the module-level side of the interruption): asked before every
// step attempt; true before the 11th attempt stops with interrupted after exactly 10 constant
// steps, at t = 10 Δt (exact in binary: Δt = 2^-10 s), the history delivered up to there.
TEST(FlexbRun, StopRequestEndsTheIntegration) {
  namespace integ = flexb::integ;
  const Oscillator system;
  integ::Options o;
  o.control = integ::StepControl::constant;
  o.dt = 1.0 / 1024.0;
  o.t_end = 1.0;
  int asked = 0;
  o.stop_requested = [&asked] { return ++asked > 10; };
  int rows = 0;
  const integ::Summary s = integ::integrate(system, flexb::la::Vector::Ones(1),
                                            flexb::la::zeros(1), o,
                                            [&rows](const integ::Sample&) { ++rows; });
  EXPECT_EQ(s.status, integ::Status::interrupted);
  EXPECT_EQ(integ::to_string(s.status), "stopped: interrupted");
  EXPECT_EQ(s.steps, 10);
  EXPECT_EQ(s.t_reached, 10.0 / 1024.0);
  EXPECT_EQ(rows, 11) << "t_0 and every step (output_interval 0)";
  EXPECT_TRUE(contains(s.message, "after 10 steps")) << s.message;
}

namespace {
/// Runs a long flexb run with standard error on a pseudo-terminal for up to `seconds`, then
/// sends SIGINT; returns what it wrote to the terminal.
std::string run_on_terminal(const fs::path& dir, const std::vector<std::string>& extra,
                            const double seconds) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    return "(no pty)";
  }
  const std::string slave = ::ptsname(master);  // NOLINT(concurrency-mt-unsafe): one thread
  const fs::path scene =
      scene_copy(dir, "ch4-yuh-young-tc1.toml",
                 {{"step", "\"constant\""}, {"dt", "1.0e-7"}, {"output_interval", "1.0e-5"},
                  {"max_steps", "20000000"}, {"max_rows", "0"}});
  std::vector<std::string> argv{FLEXB_EXE, "run", scene.string(), "--out", (dir / "out").string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const pid_t pid = flexb::testing::start_process(std::move(argv), "/dev/null", slave);
  std::string text;
  if (pid >= 0) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<int>(seconds * 1000));
    while (std::chrono::steady_clock::now() < deadline && !contains(text, "steps = ")) {
      pollfd p{master, POLLIN, 0};
      if (::poll(&p, 1, 50) > 0 && (p.revents & POLLIN) != 0) {
        std::array<char, 512> buffer{};
        const ssize_t n = ::read(master, buffer.data(), buffer.size());
        if (n <= 0) {
          break;
        }
        text.append(buffer.data(), static_cast<std::size_t>(n));
      }
    }
    ::kill(pid, SIGINT);
    flexb::testing::exit_status(pid);
  }
  ::close(master);
  return text;
}
}  // namespace

// @req R-OUT-4 R-CLI-7
// On a terminal a run longer than 1 s draws the progress line (simulated time, L, step, steps);
// --quiet draws nothing (the other tests cover "not a terminal": their stderr is empty).
TEST(FlexbRun, ProgressLineOnATerminal) {
  const std::string shown = run_on_terminal(test_dir("progress"), {}, 60.0);
  if (shown == "(no pty)") {
    GTEST_SKIP() << "no pseudo-terminal available";
  }
  for (const char* part : {"t = ", " s of 1.4 s (", " %)  L = ", " m  dt = ", "steps = ", "  ETA "}) {
    EXPECT_TRUE(contains(shown, part)) << part << " missing from: " << shown;
  }
  // 1.5 s: past the 1 s after which a line would be drawn, with the 0.2 s redraw period.
  const std::string quiet = run_on_terminal(test_dir("progress-quiet"), {"--quiet"}, 1.5);
  EXPECT_FALSE(contains(quiet, "steps = ")) << quiet;
}
