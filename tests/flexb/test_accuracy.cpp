// Tests of `flexb accuracy` (src/flexb/cmd_accuracy.cpp): the real binary on a short copy of
// the shipped scene scenes/ch4-yuh-young-tc1.toml (0.1 s instead of 1.4 s, 2 and 4 elements:
// seconds in the coverage and ASan builds).
#include "flexb_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using flexb::testing::contains;
using flexb::testing::cut_from;
using flexb::testing::replace_all;
using flexb::testing::run_flexb;
using flexb::testing::slurp;
using flexb::testing::split;

namespace {

const flexb::testing::TestDirs work_dir{"accuracy-test"};

/// The shipped scene with its end time shortened to 0.02 s and without its damping (an
/// eigen-solve per step): the instrumented builds run it in seconds.
fs::path short_scene(const fs::path& dir) {
  const std::string text = flexb::testing::shipped_scene("ch4-yuh-young-tc1.toml");
  const std::string shortened = replace_all(replace_all(text, "\nend = 1.4", "\nend = 0.02"),
                                            "[damping]\nmodel = \"yuh-young\"", "");
  EXPECT_NE(shortened, text) << "the scene's end time moved: update this test";
  fs::path p = dir / "tc1-short.toml";
  std::ofstream(p) << shortened;
  return p;
}

bool have_matplotlib() {
  // The interpreter the plotter uses (FLEXB_PYTHON or the configured one); /usr/bin/python3 is
  // the configure-time fallback (src/output/CMakeLists.txt).
  return std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
}

}  // namespace

// @req R-ACC-2 R-ACC-1
// The study on 2 elements: work-precision.csv with the contract's columns first, ≥ 5
// tolerances per method and element count for each of the seven methods, a summary JSON, and
// the plot when matplotlib is present; exit 0.
TEST(FlexbAccuracy, WritesTheCsvTheSummaryAndThePlot) {
  const fs::path dir = work_dir("study");
  const fs::path scene = short_scene(dir);
  const fs::path out = dir / "out";
  const auto r = run_flexb({"accuracy", scene.string(), "--out", out.string(), "--elements", "2",
                            "--tolerances", "5", "--reference-steps", "256", "--min-cpu", "0", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("work-precision study"), std::string::npos) << r.out;
  std::ifstream csv(out / "work-precision.csv");
  std::string header;
  std::getline(csv, header);
  const std::vector<std::string> columns = split(header);
  const std::vector<std::string> contract{"method", "elements", "tolerance",
                                          "steps",  "cpu_seconds", "error"};
  ASSERT_GE(columns.size(), contract.size());
  EXPECT_TRUE(std::equal(contract.begin(), contract.end(), columns.begin())) << header;
  for (const char* extra : {"time_error", "mesh_error", "reference"}) {
    EXPECT_NE(std::find(columns.begin(), columns.end(), extra), columns.end()) << extra;
  }
  std::map<std::string, int> per_curve;
  std::string line;
  while (std::getline(csv, line)) {
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), columns.size()) << line;
    ++per_curve[cells[0] + "/" + cells[1]];
    EXPECT_GT(std::stod(cells[5]), 0.0) << line;  // a positive total error
  }
  EXPECT_EQ(per_curve.size(), 7U);
  for (const auto& [curve, n] : per_curve) {
    EXPECT_GE(n, 5) << curve;
  }
  const std::string summary = slurp(out / "work-precision.json");
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"time_references\""), std::string::npos);
  EXPECT_NE(summary.find("\"error_over_jerk_steps\""), std::string::npos);
  if (have_matplotlib()) {
    EXPECT_TRUE(fs::exists(out / "work-precision.png")) << r.err;
    EXPECT_GT(fs::file_size(out / "work-precision.png"), 1000U);
  }
  // Nothing left under a temporary name.
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

// @req R-ACC-2 R-CLI-17
// --methods restricts the study; --no-plot draws nothing; --plot=FILE puts the plot there, a
// relative FILE inside --out; the files written are named on standard output.
TEST(FlexbAccuracy, MethodsAndPlotOptions) {
  const fs::path dir = work_dir("options");
  const fs::path scene = short_scene(dir);
  const auto r = run_flexb({"accuracy", scene.string(), "--out", (dir / "a").string(),
                            "--elements", "2", "--methods", "newmark-constant,galpha-error",
                            "--reference-steps", "256", "--min-cpu", "0", "--no-plot", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = slurp(dir / "a" / "work-precision.csv");
  EXPECT_NE(csv.find("\ngalpha-error,2,"), std::string::npos);
  EXPECT_EQ(csv.find("newmark-jerk"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "a" / "work-precision.png"));
  if (have_matplotlib()) {
    const auto p = run_flexb({"accuracy", scene.string(), "--out", (dir / "b").string(),
                              "--elements", "2", "--methods", "newmark-error", "--min-cpu", "0",
                              "--reference-steps", "256",
                              "--plot=wp.png", "--quiet"});
    ASSERT_EQ(p.status, 0) << p.err;
    EXPECT_TRUE(fs::exists(dir / "b" / "wp.png")) << p.err;
    for (const char* file : {"work-precision.csv", "work-precision.json", "wp.png"}) {
      EXPECT_TRUE(contains(p.out, "wrote " + (dir / "b" / file).string() + "\n")) << p.out;
    }
  }
}

// @req R-ACC-2
// Bad arguments and scenes the study cannot measure are bad input: exit 2 with a message
// naming the option or the scene key; nothing is written.
TEST(FlexbAccuracy, BadArgumentsExitTwo) {
  const fs::path dir = work_dir("bad");
  const fs::path scene = short_scene(dir);
  const fs::path out = dir / "out";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"accuracy", scene.string()}, "--out"},
      {{"accuracy", scene.string(), "--out", out.string(), "--methods", "euler"}, "--methods"},
      {{"accuracy", scene.string(), "--out", out.string(), "--elements", "0"}, "--elements"},
      {{"accuracy", scene.string(), "--out", out.string(), "--elements", "4,2"}, "elements[1]"},
      {{"accuracy", scene.string(), "--out", out.string(), "--tolerances", "3"}, "--tolerances"},
      {{"accuracy", scene.string(), "--out", out.string(), "--rho-inf", "2"}, "--rho-inf"},
      {{"accuracy", (dir / "missing.toml").string(), "--out", out.string()}, "missing.toml"},
  };
  for (const auto& [args, fragment] : cases) {
    const auto r = run_flexb(args);
    EXPECT_EQ(r.status, 2) << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  }
  // Scenes without a measurable tip deflection.
  const std::string text = slurp(scene);
  const auto write = [&](const std::string& name, const std::string& edited) {
    const fs::path p = dir / name;
    std::ofstream(p) << edited;
    return p.string();
  };
  const std::string rest = replace_all(text, "tip_deflection = 0.024", "tip_deflection = 0.0");
  const auto at_rest = run_flexb({"accuracy", write("rest.toml", rest), "--out", out.string()});
  EXPECT_EQ(at_rest.status, 2);
  EXPECT_NE(at_rest.err.find("initial.tip_deflection"), std::string::npos) << at_rest.err;
  const std::string tip_pinned =
      replace_all(text, "[initial]", "[tip]\nsupport = \"pinned\"\n\n[initial]");
  const auto pinned =
      run_flexb({"accuracy", write("pinned.toml", tip_pinned), "--out", out.string()});
  EXPECT_EQ(pinned.status, 2);
  EXPECT_NE(pinned.err.find("tip.support"), std::string::npos) << pinned.err;
  const auto no_time =
      run_flexb({"accuracy", write("notime.toml", cut_from(text, "[time]")), "--out", out.string()});
  EXPECT_EQ(no_time.status, 2);
  EXPECT_NE(no_time.err.find("time"), std::string::npos) << no_time.err;
  const auto pipe = run_flexb({"accuracy", (fs::path(FLEXB_SOURCE_DIR) / "scenes" / "example-pipe.toml").string(),
                               "--out", out.string()});
  EXPECT_EQ(pipe.status, 2);
  EXPECT_NE(pipe.err.find("pipe"), std::string::npos) << pipe.err;
  EXPECT_FALSE(fs::exists(out / "work-precision.csv"));
}

// @req R-ACC-2
// A scene that starts on the first similarity mode (scenes/ch4-similarity-n4.toml, cut to
// 0.1 s): each mesh starts from its own S_1 (largest nodal component 1), no tip_deflection key.
TEST(FlexbAccuracy, SimilarityInitialShape) {
  const fs::path dir = work_dir("similarity");
  const std::string text = flexb::testing::shipped_scene("ch4-similarity-n4.toml");
  const std::string shortened = flexb::testing::set_key(text, "end", "0.1685563");
  ASSERT_NE(shortened, text);
  const fs::path scene = dir / "similarity-short.toml";
  std::ofstream(scene) << shortened;
  const auto r = run_flexb({"accuracy", scene.string(), "--out", (dir / "out").string(),
                            "--elements", "2,4", "--methods", "newmark-constant", "--tolerances",
                            "5", "--reference-steps", "256", "--min-cpu", "0", "--no-plot",
                            "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = slurp(dir / "out" / "work-precision.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 5) << csv;
}

// @req R-ACC-5 R-ACC-2
// --peers: in a build with SUNDIALS (FLEXB_PEERS_BUILT) the study on 2 elements (Radau IIA's
// error rule and the two peers, 5 tolerances) has cvode-bdf and ida rows in the CSV, a
// "peers" object in the JSON and the ratio lines on standard output; in a build without it
// the command exits 2 saying flexb was built without SUNDIALS and which package to install.
TEST(FlexbAccuracy, PeersBesideFlexb) {
  const fs::path dir = work_dir("peers");
  const fs::path scene = short_scene(dir);
  const fs::path out = dir / "out";
  const auto r = run_flexb({"accuracy", scene.string(), "--out", out.string(), "--elements", "2",
                            "--methods", "radau-error", "--tolerances", "5", "--reference-steps",
                            "256", "--min-cpu", "0", "--no-plot", "--quiet", "--peers"});
#if FLEXB_PEERS_BUILT
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "peers (SUNDIALS 6.")) << r.out;
  const std::string csv = slurp(out / "work-precision.csv");
  EXPECT_TRUE(contains(csv, "\ncvode-bdf,2,")) << csv;
  EXPECT_TRUE(contains(csv, "\nida,2,")) << csv;
  const std::string json = slurp(out / "work-precision.json");
  EXPECT_TRUE(contains(json, "\"peers\"")) << json;
  EXPECT_TRUE(contains(json, "\"cvode-bdf\"")) << json;
#else
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "built without SUNDIALS")) << r.err;
  EXPECT_TRUE(contains(r.err, "libsundials-dev")) << r.err;
  EXPECT_FALSE(fs::exists(out / "work-precision.csv"));
#endif
}
