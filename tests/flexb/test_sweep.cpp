// flexb sweep through the real binary: the three analyses on shipped scenes (few points, few
// elements or short runs: seconds), --jobs 1 = --jobs 2 = mpirun -n 3 bit for bit, a bad point
// refused before anything runs, the agreement of a stability row with flexb stability.
#include "flexb_runner.hpp"
#include "sweep_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace flexb::testing {
namespace {

namespace fs = std::filesystem;

const SweepOutDirs fresh{"sweep-cli"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// @req R-SWEEP-3 R-SWEEP-4
// Critical U against the tip mass (Table 5.4's scene, 4 elements by a one-value axis): the
// threaded and the MPI sweeps equal the serial one bit for bit after sorting; the first critical
// value of the scene's own point (10 %, 10 elements) equals flexb stability's (the same
// analysis; both print round-trip decimals, so equal doubles).
TEST(FlexbSweep, StabilityThreadsMpiSerial) {
  const std::string scene = (kScenes / "ch5-table5.4-tip10.toml").string();
  const std::vector<std::string> base{"sweep", scene, "--over", "tip.mass_ratio=0:0.1:2",
                                      "--over", "beam.elements=4:4:1", "--what", "stability",
                                      "--quiet"};
  const fs::path serial = fresh("stab-1");
  const FlexbRun r1 = run_flexb(with(base, {"--out", serial.string(), "--jobs", "1"}));
  ASSERT_EQ(r1.status, 0) << r1.err;
  EXPECT_NE(r1.out.find("wrote " + (serial / "sweep.csv").string()), std::string::npos);
  const fs::path threads = fresh("stab-2");
  const FlexbRun r2 = run_flexb(with(base, {"--out", threads.string(), "--jobs", "2"}));
  ASSERT_EQ(r2.status, 0) << r2.err;
  EXPECT_EQ(sorted_lines(threads / "sweep.csv"), sorted_lines(serial / "sweep.csv"));
  const fs::path mpi = fresh("stab-mpi");
  std::vector<std::string> program{FLEXB_EXE};
  program = with(program, with(base, {"--out", mpi.string()}));
  const std::string log = (fs::path(FLEXB_BINARY_DIR) / "sweep-cli" / "mpi.log").string();
  ASSERT_EQ(mpirun(FLEXB_MPIRUN, FLEXB_LSAN_MPI, 3, program, log), 0) << slurp(log);
  EXPECT_EQ(sorted_lines(mpi / "sweep.csv"), sorted_lines(serial / "sweep.csv"));

  const FlexbRun s = run_flexb({"stability", scene, "--json"});
  ASSERT_EQ(s.status, 0) << s.err;
  const std::size_t u = s.out.find("\"U\": ") + 5;
  const double U_stability = std::strtod(s.out.c_str() + u, nullptr);
  const fs::path own = fresh("stab-own");
  const FlexbRun r3 = run_flexb({"sweep", scene, "--over", "tip.mass_ratio=0.1:0.1:1", "--what",
                                 "stability", "--out", own.string(), "--quiet"});
  ASSERT_EQ(r3.status, 0) << r3.err;
  const std::string csv = slurp(own / "sweep.csv");
  const std::size_t row = csv.find("\n0.1,0,ok,");
  ASSERT_NE(row, std::string::npos) << csv;
  // Columns: tip.mass_ratio, point, status, first_unstable_U, _type, _label, events, U_1.
  std::istringstream cells(csv.substr(row + 1, csv.find('\n', row + 1) - row - 1));
  std::vector<std::string> c;
  for (std::string x; std::getline(cells, x, ',');) {
    c.push_back(x);
  }
  ASSERT_GE(c.size(), 8U);
  EXPECT_EQ(std::strtod(c[7].c_str(), nullptr), U_stability) << csv;
}

// @req R-SWEEP-3 R-SWEEP-6 R-CLI-17
// --what run on the suppression scene of Sec. 4.4, shortened (time.end by a one-value axis):
// the ratio to the unperturbed run is exactly 1 at ε = 0; a heat map over ε and a logarithmic ω,
// its axes labelled with their units; curves for one key with a one-value axis beside it.
TEST(FlexbSweep, RunLateRatioAndMap) {
  const fs::path dir = fresh("run");
  const FlexbRun r = run_flexb({"sweep", (kScenes / "ch4-suppression-tc1.toml").string(), "--over",
                                "axial.epsilon=0:0.0133:2", "--over", "axial.omega=20:80:2",
                                "--log", "axial.omega", "--over", "time.end=0.05:0.05:1",
                                "--what", "run", "--out", dir.string(), "--jobs", "2",
                                "--plot=map.png"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = slurp(dir / "sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "axial.epsilon,axial.omega,time.end,point,status,t_reached,max_abs_tip,"
            "late_amplitude,late_ratio,growth,steps");
  for (const char* row : {"\n0,20,0.05,0,ok,0.05,", "\n0,80,0.05,1,ok,0.05,"}) {
    const std::size_t at = csv.find(row);
    ASSERT_NE(at, std::string::npos) << row << " in " << csv;
    const std::string line = csv.substr(at + 1, csv.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(",1,"), std::string::npos) << "late_ratio 1 at epsilon 0: " << line;
  }
  // The map is over the two keys of more than one value (time.end has one): --plot=FILE is
  // relative to --out; it carries the scene's title and is named on standard output.
  EXPECT_TRUE(fs::exists(dir / "map.png")) << r.err;
  EXPECT_NE(slurp(dir / "map.png").find("Vibration suppression, test case 1 (Sec. 4.4)"),
            std::string::npos);
  EXPECT_NE(r.out.find("wrote " + (dir / "map.png").string() + "\n"), std::string::npos) << r.out;
  // Every axis carries its unit (the swept keys' from the scene reference, the quantities' from
  // the analysis), read back from the PNG's text chunk of axis labels.
  const std::string axes = png_text(dir / "map.png", "flexb-axes");
  for (const char* label : {"axial.epsilon (–)", "axial.omega (rad/s)", "late_amplitude (m)",
                            "late_ratio (–)"}) {
    EXPECT_TRUE(contains(axes, label)) << label << " in " << axes;
  }
  const fs::path two = fresh("run-map");
  const FlexbRun m = run_flexb({"sweep", (kScenes / "example-retraction.toml").string(), "--over",
                                "time.end=0.02:0.02:1", "--over", "initial.tip_deflection=0.01:0.02:2",
                                "--what", "run", "--out", two.string(), "--plot", "--quiet"});
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_TRUE(fs::exists(two / "sweep.png")) << m.err;
}

// @req R-SWEEP-2 R-SWEEP-3
// --what modes over a logarithmic EI; a bad point (0 elements) is refused with exit status 2
// before anything is written; a scene without [stability] fails every point (exit status 1,
// the rows say why).
TEST(FlexbSweep, ModesBadPointAndFailures) {
  const fs::path dir = fresh("modes");
  const FlexbRun r = run_flexb({"sweep", (kScenes / "example-retraction.toml").string(), "--over",
                                "beam.EI=0.01:1:3", "--log", "beam.EI", "--what", "modes",
                                "--frequencies", "2", "--out", dir.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = slurp(dir / "sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "beam.EI,point,status,omega_1,omega_2");
  EXPECT_NE(csv.find("\n0.1,1,ok,"), std::string::npos) << csv;

  const fs::path bad = fresh("bad");
  const FlexbRun b = run_flexb({"sweep", (kScenes / "example-retraction.toml").string(), "--over",
                                "beam.elements=0:2:3", "--what", "modes", "--out", bad.string()});
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("beam.elements"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(bad / "sweep.csv"));

  const fs::path failing = fresh("failing");
  const FlexbRun f = run_flexb({"sweep", (kScenes / "example-retraction.toml").string(), "--over",
                                "beam.EI=0.1:0.2:2", "--what", "stability", "--out",
                                failing.string()});
  EXPECT_EQ(f.status, 1) << f.err;
  EXPECT_NE(slurp(failing / "sweep.csv").find("error: "), std::string::npos);
  EXPECT_NE(slurp(failing / "sweep.json").find("\"failed\": 2"), std::string::npos);
  const FlexbRun pipe = run_flexb({"sweep", (kScenes / "ch5-table5.14-n10.toml").string(), "--over",
                                   "pipe.beta=0.5:0.6:2", "--what", "modes", "--out",
                                   fresh("pipe-modes").string()});
  EXPECT_EQ(pipe.status, 1) << pipe.err;
  const FlexbRun no_time = run_flexb({"sweep", (kScenes / "ch5-table5.14-n10.toml").string(),
                                      "--over", "pipe.beta=0.5:0.6:2", "--what", "run", "--out",
                                      fresh("pipe-run").string()});
  EXPECT_EQ(no_time.status, 1) << no_time.err;
}

}  // namespace
}  // namespace flexb::testing
