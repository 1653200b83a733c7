// Tests of what a new user reads first: every --help, `flexb scene-check --template` and the
// checks scene-check prints and warns about (requirements/functional/command.md, R-DOC).
//
// Test plan: the real binary as a subprocess. The subcommands are taken from `flexb --help`
// (not from a list typed here), so a new subcommand is covered when it lands. The template is
// written to a file and checked by scene-check itself; its keys are compared with the reader's
// own lists of known keys (detail::schemas()). The plausibility warnings are provoked one at a
// time by a scene that is legal but carries a likely mistake (E in GPa, a step longer than a
// twentieth of the first period, …), each must name its key on standard error with exit status 0,
// and the template and the shipped example must draw none.
#include "flexb_runner.hpp"
#include "problem_definition/reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using flexb::testing::contains;
using flexb::testing::run_flexb;

namespace {

/// The subcommands `flexb --help` lists (the lines after "Subcommands:", first word of each).
std::vector<std::string> subcommands() {
  const auto h = run_flexb({"--help"});
  std::vector<std::string> names;
  std::istringstream lines(h.out.substr(h.out.find("Subcommands:")));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line) && line.starts_with("  ")) {
    std::istringstream words(line);
    std::string name;
    words >> name;
    names.push_back(name);
  }
  return names;
}

}  // namespace

// @req R-DOC-1
// Every subcommand's --help (and flexb --help itself) names docs/scenes.md and docs/outputs.md.
TEST(UserDocuments, EveryHelpPointsToTheSceneReference) {
  const std::vector<std::string> names = subcommands();
  ASSERT_GE(names.size(), 7U) << "flexb --help lists too few subcommands";
  EXPECT_TRUE(contains(run_flexb({"--help"}).out, "docs/scenes.md"));
  for (const std::string& name : names) {
    const auto h = run_flexb({name, "--help"});
    EXPECT_EQ(h.status, 0) << name;
    EXPECT_TRUE(contains(h.out, "docs/scenes.md")) << name << " --help:\n" << h.out;
    EXPECT_TRUE(contains(h.out, "docs/outputs.md")) << name << " --help:\n" << h.out;
  }
}

namespace {

namespace sd = flexb::scene::detail;

/// A scene text's parts by table: "" before the first header, then one per header line
/// "[table]", "[[table]]" or "# [table]" (a commented-out table), up to the next header.
std::map<std::string, std::string> blocks_of(const std::string& text) {
  std::map<std::string, std::string> out;
  std::string current;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const std::string bare = line.starts_with("# [") ? line.substr(2) : line;
    if (bare.starts_with("[") && bare.find(']') != std::string::npos) {
      const std::size_t open = bare.starts_with("[[") ? 2 : 1;  // [[load]]: an array of tables
      current = bare.substr(open, bare.find(']') - open);
      (void)out[current];
      continue;
    }
    out[current] += line + "\n";
  }
  return out;
}

/// Whether block sets key (in a comment or not): "key =" after a blank, '#', '{' or a line start.
bool sets_key(const std::string& block, const std::string& key) {
  for (std::size_t at = block.find(key + " ="); at != std::string::npos;
       at = block.find(key + " =", at + 1)) {
    if (at == 0 || std::string(" \n#{").find(block[at - 1]) != std::string::npos) {
      return true;
    }
  }
  return false;
}

fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(FLEXB_BINARY_DIR) / "scene-check-test" / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

const std::string kSceneDirectory = std::string(FLEXB_SOURCE_DIR) + "/scenes/";

}  // namespace

// @req R-DOC-2
// `scene-check --template` prints a scene that passes scene-check without a warning and names
// every table and key the reader accepts (the reader's own lists, detail::schemas()), each in
// its table (a section key in [beam]).
TEST(SceneCheck, TheTemplateIsACompleteSceneThatPasses) {
  const auto t = run_flexb({"scene-check", "--template"});
  ASSERT_EQ(t.status, 0) << t.err;
  const fs::path file = write_scene("template.toml", t.out);
  const auto checked = run_flexb({"scene-check", file.string()});
  EXPECT_EQ(checked.status, 0) << checked.err;
  EXPECT_EQ(checked.err, "") << "the template draws warnings";
  const auto blocks = blocks_of(t.out);
  for (const sd::Schema& schema : sd::schemas()) {
    const std::string table(schema.table);
    const std::string home = table == "beam.section" ? "beam" : table;
    ASSERT_TRUE(blocks.contains(home)) << "the template has no [" << home << "]";
    for (const std::string_view key : schema.keys) {
      const bool is_table = table.empty() && key != "title";
      EXPECT_TRUE(is_table ? blocks.contains(std::string(key))
                           : sets_key(blocks.at(home), std::string(key)))
          << "the template (src/flexb/cmd_scene_check.cpp, kTemplate) lacks "
          << sd::join(table, key);
    }
  }
  const auto none = run_flexb({"scene-check"});
  EXPECT_EQ(none.status, 2);
  EXPECT_TRUE(contains(none.err, "--template")) << none.err;
}

// @req R-DOC-2
// scene-check prints, after the resolved scene (still a scene: comments only), ξ of every mode
// with what the Rayleigh fit means, L at time.end, the largest |U| over the run, the steps and
// the history's rows. The smooth ramp with hold of example-damped-extrusion ends at L0 + c =
// 1 m; its largest |U| is checked against the closed form L L̇ √(ρA/EI) of Eq. (4.4) maximised
// on a grid 10× finer than scene-check's (the maximum is smooth: the sampling error is
// quadratic in the spacing, below 1e-6 relative).
TEST(SceneCheck, PrintsModesLengthVelocityAndSize) {
  const std::string scene = kSceneDirectory + "example-damped-extrusion.toml";
  const auto r = run_flexb({"scene-check", scene});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "#   mode   omega [rad/s]        f [Hz]     damping ratio\n"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "higher modes get more damping")) << r.out;
  EXPECT_TRUE(contains(r.out, "#   at time.end = 3 s: L = 1 m")) << r.out;
  EXPECT_TRUE(contains(r.out, "#   history.csv: about 3002 rows")) << r.out;
  const auto j = run_flexb({"scene-check", "--json", scene});
  ASSERT_EQ(j.status, 0) << j.err;
  const double L0 = 0.5;
  const double c = 0.5;
  const double tau = 2.0;
  const double root = std::sqrt((2700.0 * 0.0127 * 0.0015875) /
                                (70e9 * 0.0127 * std::pow(0.0015875, 3) / 12.0));
  double U = 0.0;
  for (int k = 0; k <= 20000; ++k) {
    const double t = 3.0 * k / 20000.0;
    const double tt = std::min(t, tau);
    const double L = L0 + c / tau * (tt - tau / (2.0 * M_PI) * std::sin(2.0 * M_PI * tt / tau));
    const double Ld = t < tau ? c / tau * (1.0 - std::cos(2.0 * M_PI * t / tau)) : 0.0;
    U = std::max(U, L * Ld * root);
  }
  EXPECT_NEAR(flexb::testing::json_number(j.out, "U_max_abs"), U, 1e-6 * U) << j.out;
  EXPECT_NEAR(flexb::testing::json_number(j.out, "L_end"), 1.0, 1e-12) << j.out;
  EXPECT_TRUE(contains(j.out, "\"damping_ratios\"")) << j.out;
  const auto m = run_flexb({"modes", scene});
  EXPECT_TRUE(contains(m.out, "higher modes get more damping")) << m.out;
}

// @req R-DOC-2
// Legal values that are likely mistakes draw a warning on standard error naming the key, and
// the exit status stays 0: E in GPa, a density in g/cm³, grams for kilograms, a section in mm
// entered as m, a constant step above T1/20, an end time past 10⁴ periods, a retraction that
// takes L below L(t_start)/20, a first frequency below 0.1 Hz. The shipped example draws none.
TEST(SceneCheck, WarnsAboutLikelyMistakesNamingTheKey) {
  const std::string retraction = kSceneDirectory + "example-retraction.toml";
  const auto clean = run_flexb({"scene-check", retraction});
  EXPECT_EQ(clean.status, 0);
  EXPECT_EQ(clean.err, "");
  const std::string custom =
      "[beam]\nE = 70e9\ndensity = 2700\nsection = { shape = \"rectangle\", width = 0.0127, "
      "thickness = 0.0015875 }\nelements = 4\n[axial]\nprofile = \"polynomial\"\nL0 = 0.525\n"
      "v = -0.1145\n[time]\nend = 1.4\n";
  const auto warned = [](const std::vector<std::string>& args, const std::string& part) {
    std::vector<std::string> all{"scene-check"};
    all.insert(all.end(), args.begin(), args.end());
    const auto r = run_flexb(all);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "flexb scene-check: warning: " + part)) << r.err;
  };
  const std::string base = write_scene("custom.toml", custom).string();
  EXPECT_EQ(run_flexb({"scene-check", base}).err, "");
  warned({base, "--set", "beam.E=70"}, "beam.E = 70 Pa");
  warned({base, "--set", "beam.density=2.7"}, "beam.density = 2.7 kg/m^3");
  warned({base, "--set", "beam.section.thickness=0.1"}, "beam.section: its depth 0.1 m");
  warned({retraction, "--set", "tip.mass=1"}, "tip.mass = 1 kg");
  warned({retraction, "--set", "time.step=constant", "--set", "time.dt=0.01"}, "time.dt = 0.01 s");
  warned({retraction, "--set", "axial.v=0", "--set", "time.end=3000"}, "time.end = 3000 s spans");
  warned({retraction, "--set", "time.end=4.5"}, "time.end = 4.5 s: the retraction takes L");
  warned({kSceneDirectory + "ch5-table5.2-light-L5.toml"}, "beam.EI = 0.098288: the first natural");
}

// @req R-CLI-20
// scene-check estimates a run before it runs: a constant step's count exactly (⌈span/Δt⌉, the
// same number as "steps"); the jerk rule on suppression test case 2 (2220 steps, more than the
// 2000-step probe) by extrapolation, within 25 % of the steps the run takes (measured 2 %; on
// the shipped scenes 0.98–1.28 times the run's steps); a CPU time > 0. A run whose estimate exceeds
// time.max_steps or time.max_wall_seconds draws a warning naming the key, exit status 0.
TEST(SceneCheck, EstimatesTheRunAndWarnsPastItsBudget) {
  const std::string tc2 = kSceneDirectory + "ch4-suppression-tc2.toml";
  const auto j = run_flexb({"scene-check", "--json", tc2});
  ASSERT_EQ(j.status, 0) << j.err;
  EXPECT_EQ(j.err, "");
  EXPECT_TRUE(contains(j.out, "\"steps_estimate_exact\": false")) << j.out;
  const double estimate = flexb::testing::json_number(j.out, "steps_estimate");
  EXPECT_GT(flexb::testing::json_number(j.out, "cpu_seconds_estimate"), 0.0);
  const fs::path out = flexb::testing::fresh_dir("scene-check-test", "estimate");
  const auto run = run_flexb({"run", tc2, "--out", out.string(), "-q"});
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string summary = flexb::testing::slurp(out / "summary.json");
  const double steps = flexb::testing::json_number(summary, "steps");
  EXPECT_GT(steps, 2000.0);
  EXPECT_NEAR(estimate, steps, 0.25 * steps);
  const auto c = run_flexb({"scene-check", "--json", tc2, "--set", "time.step=constant", "--set",
                            "time.dt=1e-4"});
  EXPECT_TRUE(contains(c.out, "\"steps_estimate_exact\": true")) << c.out;
  EXPECT_EQ(flexb::testing::json_number(c.out, "steps_estimate"),
            flexb::testing::json_number(c.out, "steps"));
  const auto warned = run_flexb({"scene-check", tc2, "--set", "time.max_steps=1000", "--set",
                                 "time.max_wall_seconds=1e-6"});
  EXPECT_EQ(warned.status, 0);
  EXPECT_TRUE(contains(warned.out, "#   estimate: ")) << warned.out;
  EXPECT_TRUE(contains(warned.err,
                       "flexb scene-check: warning: time.max_steps = 1000: the run needs about"))
      << warned.err;
  EXPECT_TRUE(contains(warned.err, "flexb scene-check: warning: time.max_wall_seconds = "))
      << warned.err;
  // A constant step below the rounding unit of t (1e-300 s at t = 0.01 s): no probe can run;
  // the exact count (1e298) still draws the warning that the run would be refused.
  const auto stalled = run_flexb({"scene-check", tc2, "--set", "time.start=0.01", "--set",
                                  "time.end=0.02", "--set", "time.step=constant", "--set",
                                  "time.dt=1e-300"});
  EXPECT_EQ(stalled.status, 0) << stalled.err;
  EXPECT_TRUE(contains(stalled.err, "warning: time.max_steps = 10000000: the run needs about"))
      << stalled.err;
}

namespace {

/// The keys of a JSON text ("key": …), each once.
std::set<std::string> json_keys(const std::string& json) {
  std::set<std::string> keys;
  for (std::size_t at = json.find('"'); at != std::string::npos;) {
    const std::size_t end = json.find('"', at + 1);
    if (end == std::string::npos) {
      break;
    }
    if (json.compare(end + 1, 1, ":") == 0) {
      keys.insert(json.substr(at + 1, end - at - 1));
    }
    at = json.find('"', end + 1);
  }
  return keys;
}

/// The names of a document's backquoted words (`key`).
std::set<std::string> quoted_words(const std::string& doc) {
  std::set<std::string> words;
  for (std::size_t at = doc.find('`'); at != std::string::npos;) {
    const std::size_t end = doc.find('`', at + 1);
    if (end == std::string::npos) {
      break;
    }
    words.insert(doc.substr(at + 1, end - at - 1));
    at = doc.find('`', end + 1);
  }
  return words;
}

}  // namespace

// @req R-DOC-3
// Every JSON key and CSV column that run (history.csv with --invariants, field.csv,
// summary.json, also of a stopped run), modes (also --length, --sweep-length and its --csv,
// --shapes), scene-check and
// stability write is named in backquotes in
// docs/outputs.md. The outputs come from the commands themselves on short scenes, so a key
// added to a command without its documentation fails here.
TEST(OutputsReference, EveryKeyAndColumnIsDocumented) {
  const std::set<std::string> doc =
      quoted_words(flexb::testing::slurp(fs::path(FLEXB_SOURCE_DIR) / "docs/outputs.md"));
  ASSERT_FALSE(doc.empty());
  const auto documented = [&](const std::set<std::string>& keys, const std::string& what) {
    for (const std::string& k : keys) {
      EXPECT_TRUE(doc.contains(k)) << what << " writes `" << k
                                   << "`, which docs/outputs.md does not document";
    }
  };
  const fs::path dir = flexb::testing::fresh_dir("OutputsReference", "run");
  const std::string retraction = kSceneDirectory + "example-retraction.toml";
  const auto r = run_flexb({"run", retraction, "--out", dir.string(), "--invariants", "--field",
                            "-q", "--set", "time.end=0.005", "--set",
                            "time.output_interval=0.001"});
  ASSERT_EQ(r.status, 0) << r.err;
  documented(json_keys(flexb::testing::slurp(dir / "summary.json")), "flexb run (summary.json)");
  const auto header = flexb::testing::read_csv(dir / "history.csv").header;
  documented({header.begin(), header.end()}, "flexb run (history.csv)");
  const auto field = flexb::testing::read_csv(dir / "field.csv").header;
  EXPECT_FALSE(field.empty());
  documented({field.begin(), field.end()}, "flexb run --field (field.csv)");
  const auto stopped = run_flexb({"run", retraction, "--out", dir.string(), "-q", "--set",
                                  "time.max_steps=3"});
  EXPECT_EQ(stopped.status, 1) << stopped.err;
  documented(json_keys(flexb::testing::slurp(dir / "summary.json")), "a stopped flexb run");
  const std::string damped = kSceneDirectory + "example-damped-extrusion.toml";
  documented(json_keys(run_flexb({"modes", damped, "--json"}).out), "flexb modes --json");
  documented(json_keys(run_flexb({"modes", damped, "--json", "--length", "0.7"}).out),
             "flexb modes --length --json");
  const fs::path sweep_csv = dir / "modes-sweep.csv";
  documented(json_keys(run_flexb({"modes", damped, "--json", "--sweep-length", "3", "--csv",
                                  sweep_csv.string()}).out),
             "flexb modes --sweep-length --json");
  // The sweep's columns carry the mode number k (omega_1_rad_s …): documented as omega_k_rad_s.
  std::set<std::string> columns;
  for (const std::string& c : flexb::testing::read_csv(sweep_csv).header) {
    const std::size_t digit = std::min(c.find_first_of("0123456789"), c.size());
    const std::size_t after = std::min(c.find_first_not_of("0123456789", digit), c.size());
    columns.insert(digit == c.size() ? c : c.substr(0, digit) + "k" + c.substr(after));
  }
  EXPECT_TRUE(columns.contains("xi_k")) << "the damped scene's sweep has damping ratios";
  documented(columns, "flexb modes --csv");
  const fs::path shapes_csv = dir / "modes-shapes.csv";
  ASSERT_EQ(run_flexb({"modes", damped, "--modes", "2", "--shapes", shapes_csv.string()}).status,
            0);
  const auto shapes = flexb::testing::read_csv(shapes_csv).header;
  EXPECT_FALSE(shapes.empty());
  documented({shapes.begin(), shapes.end()}, "flexb modes --shapes");
  documented(json_keys(run_flexb({"scene-check", kSceneDirectory + "example-damped-extrusion.toml",
                                  "--json", "--set", "time.step=constant", "--set",
                                  "time.dt=1e-3"}).out),
             "flexb scene-check --json");
  documented(json_keys(run_flexb({"scene-check", retraction, "--json"}).out),
             "flexb scene-check --json");
  documented(json_keys(run_flexb({"stability", kSceneDirectory + "ch5-table5.1-n2.toml", "--json"}).out),
             "flexb stability --json");
}
