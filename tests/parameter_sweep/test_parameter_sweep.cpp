// Driver test of the parameter sweep module (interfaces/parameter_sweep.md, test plan there):
// the grid, the point scenes, the streamed table with a failing point, resume, threads and MPI
// against the serial sweep. The analysis is the toy of toy_sweep.hpp (a function of the swept
// values), so every expected row follows from the grid; the real analyses are tested through
// flexb sweep in tests/flexb/test_sweep.cpp.
#include "contracts/contracts.hpp"
#include "parameter_sweep/engine.hpp"
#include "flexb_test_support.hpp"
#include "sweep_test_support.hpp"
#include "toy_sweep.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flexb::testing {
namespace {

namespace fs = std::filesystem;

const SweepOutDirs fresh_dir{"sweep-tests"};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

sweep::Totals toy_run(const fs::path& dir, const int jobs, std::atomic<int>* calls = nullptr,
                      const bool resume = false) {
  sweep::Options o;
  o.dir = dir;
  o.jobs = jobs;
  o.resume = resume;
  o.what = "toy";
  return sweep::run(toy_grid(), toy_base(), toy_columns(), toy_evaluate(calls), o);
}

// @req R-SWEEP-1
// Linear axis: the values are a + i(b − a)/(n − 1), exact in binary for 0…1 in quarters.
TEST(SweepGrid, LinearAxisValuesAndEnds) {
  const sweep::Axis a = sweep::parse_axis("tip.mass_ratio=0:1:5");
  ASSERT_EQ(a.keys, std::vector<std::string>{"tip.mass_ratio"});
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(a.value(i), 0.25 * i);
  }
  // 0.1 + 0.25·0.8 is 0.30000000000000004 in binary; the grid's values are rounded to 15
  // significant digits, so they read as meant.
  const sweep::Axis b = sweep::parse_axis("pipe.beta=0.1:0.9:5");
  EXPECT_EQ(b.value(1), 0.3);
  EXPECT_EQ(b.value(3), 0.7);
  const sweep::Axis one = sweep::parse_axis("beam.EI=2:2:1");
  EXPECT_EQ(one.value(0), 2.0);
}

// @req R-SWEEP-1
// Logarithmic axis: 1 … 1e4 in 5 values is 10^k; exp/log round-off (a few ulps of 1e4, so
// kRoundOff relative) except at the ends, which are exact by construction.
TEST(SweepGrid, LogarithmicAxis) {
  std::vector<sweep::Axis> axes{sweep::parse_axis("axial.omega=1:1e4:5")};
  sweep::set_logarithmic(axes, "axial.omega");
  const sweep::Axis& a = axes.front();
  EXPECT_EQ(a.spacing, sweep::Spacing::logarithmic);
  EXPECT_EQ(a.value(0), 1.0);
  EXPECT_EQ(a.value(4), 1e4);
  for (int k = 1; k < 4; ++k) {
    EXPECT_TRUE(near(a.value(k), std::pow(10.0, k), kRoundOff));
  }
  std::vector<sweep::Axis> through_zero{sweep::parse_axis("tip.mass_ratio=0:1:3")};
  EXPECT_THROW(sweep::set_logarithmic(through_zero, "tip.mass_ratio"), InvalidArgument);
  EXPECT_THROW(sweep::set_logarithmic(through_zero, "beam.EI"), InvalidArgument);
}

// @req R-SWEEP-1
// Malformed axes are refused naming --over.
TEST(SweepGrid, MalformedAxesRefused) {
  for (const char* bad : {"tip.mass=1:0", "x=1:2:3", "tip.mass=a:2:3", "tip.mass=1:2:0",
                          "tip.mass=1:2:3:4", "tip.mass=1:2:1", "tip.mass[x]=1:2:3",
                          "tip.mass=1:2:2.5", "tip.mass"}) {
    try {
      (void)sweep::parse_axis(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("--over"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((sweep::Grid({sweep::parse_axis("beam.EI=1:2:2"),
                             sweep::parse_axis("beam.EI=1:3:2")})),
               InvalidArgument);
  EXPECT_THROW(sweep::Grid(std::vector<sweep::Axis>{}), InvalidArgument);
  EXPECT_THROW((sweep::Grid({sweep::parse_axis("beam.EI=1:2:20000"),
                             sweep::parse_axis("axial.L0=1:2:20000")})),
               InvalidArgument);
}

// @req R-SWEEP-1 R-SWEEP-2
// Points are numbered with the last axis fastest; tied keys and array elements become one
// override each; the point's scene carries the values.
TEST(SweepGrid, PointsOverridesAndScenes) {
  const sweep::Grid g = toy_grid();
  ASSERT_EQ(g.n_points(), 20);
  EXPECT_EQ(g.values(0), (std::vector<double>{0.01, 0.5}));
  EXPECT_EQ(g.values(1), (std::vector<double>{0.01, 1.0}));
  EXPECT_EQ(g.values(19), (std::vector<double>{10.0, 2.0}));
  const scene::Scene s = sweep::scene_at(toy_base(), g, 19);
  EXPECT_EQ(s.beam->EI, 10.0);
  EXPECT_EQ(s.axial->L0, 2.0);

  const sweep::Grid tied({sweep::parse_axis("damping.modal_ratios[0]+damping.modal_ratios[1]=0:0.1:3"),
                          sweep::parse_axis("tip.mass=0:1:2")});
  EXPECT_EQ(tied.axes()[0].name(), "damping.modal_ratios[0]+damping.modal_ratios[1]");
  std::vector<std::string> texts;
  for (const scene::Override& o : sweep::overrides_at(tied, 5)) {
    texts.push_back(o.key + "=" + o.value);
  }
  EXPECT_EQ(texts, (std::vector<std::string>{"tip.mass=1", "damping.modal_ratios=[0.1, 0.1]"}));
  const scene::Scene d = sweep::scene_at(toy_base(), tied, 5);
  EXPECT_EQ(d.damping.xi1, 0.1);
  EXPECT_EQ(d.damping.xi2, 0.1);
  EXPECT_EQ(d.tip.mass, 1.0);
  // An array swept without its element 0 cannot be written as one value.
  const sweep::Grid gap({sweep::parse_axis("damping.modal_ratios[1]=0:0.1:2")});
  EXPECT_THROW((void)sweep::overrides_at(gap, 0), InvalidArgument);
}

// @req R-SWEEP-2
// A grid with a bad point (beam.elements = 0) is refused before anything runs: the reader's
// message about the key, naming the point; the analysis never called; no file written.
TEST(SweepRun, BadPointRefusedBeforeAnythingRuns) {
  const fs::path dir = fresh_dir("bad-point");
  std::atomic<int> calls{0};
  sweep::Options o;
  o.dir = dir;
  const sweep::Grid g({sweep::parse_axis("beam.elements=2:0:3")});
  try {
    (void)sweep::run(g, toy_base(), toy_columns(), toy_evaluate(&calls), o);
    ADD_FAILURE() << "the bad point was accepted";
  } catch (const scene::SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("beam.elements"), std::string::npos) << m;
    EXPECT_NE(m.find("at sweep point 2 (--set beam.elements=0)"), std::string::npos) << m;
  }
  EXPECT_EQ(calls.load(), 0);
  EXPECT_FALSE(fs::exists(dir / "sweep.csv"));
  // A table that is not a table, and a base scene that is not TOML.
  const sweep::Grid not_table({sweep::parse_axis("title.x=1:2:2")});
  EXPECT_THROW(sweep::validate_all(toy_base(), not_table), scene::SceneError);
  EXPECT_THROW((void)scene::SceneDocument::from_text("[beam", "broken.toml"), scene::SceneError);
  // A key of a table the base lacks is added (and checked by the reader).
  const sweep::Grid added({sweep::parse_axis("tip.mass=0:0.1:2")});
  EXPECT_EQ(sweep::scene_at(toy_base(), added, 1).tip.mass, 0.1);
}

// @req R-SWEEP-3
// The table: swept values first, point, status, the columns; the failing point (EI = 10,
// L0 = 2) is a row with its status and nan cells; sweep.json's totals and failures.
TEST(SweepRun, TableJsonAndFailingPoint) {
  const fs::path dir = fresh_dir("table");
  const sweep::Totals t = toy_run(dir, 1);
  EXPECT_TRUE(t.writer);
  EXPECT_EQ(t.points, 20);
  EXPECT_EQ(t.computed, 20);
  EXPECT_EQ(t.failed, 1);
  const std::vector<std::string> lines = sorted_lines(dir / "sweep.csv");
  ASSERT_EQ(lines.size(), 21U);
  const std::string text = read_text(dir / "sweep.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "beam.EI,axial.L0,point,status,omega_scale,label");
  EXPECT_NE(text.find("10,2,19,error: toy failure at L0 = 2; EI = 10,,\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("0.01,0.5,0,ok,"), std::string::npos);
  EXPECT_NE(text.find(",\"U1,2\"\n"), std::string::npos);
  const std::string json = read_text(dir / "sweep.json");
  for (const char* key : {"\"points\": 20", "\"computed\": 20", "\"failed\": 1", "\"point\": 19",
                          "\"spacing\": \"logarithmic\"", "\"what\": \"toy\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
  }
  // An analysis giving the wrong number of cells is a failing point too.
  sweep::Options o;
  o.dir = fresh_dir("cells");
  const sweep::Totals w = sweep::run(
      sweep::Grid({sweep::parse_axis("beam.EI=1:2:2")}), toy_base(), toy_columns(),
      [](const scene::Scene&) { return sweep::PointResult{"ok", {"1"}}; }, o);
  EXPECT_EQ(w.failed, 2);
  EXPECT_THROW((void)sweep::run(toy_grid(), toy_base(), {}, toy_evaluate(), o), InvalidArgument);
  o.jobs = 0;
  EXPECT_THROW((void)sweep::run(toy_grid(), toy_base(), toy_columns(), toy_evaluate(), o),
               InvalidArgument);
}

// @req R-SWEEP-4
// Two threads give the serial rows, bit for bit after sorting.
TEST(SweepRun, ThreadsEqualSerial) {
  const fs::path serial = fresh_dir("serial");
  const fs::path threads = fresh_dir("threads");
  (void)toy_run(serial, 1);
  const sweep::Totals t = toy_run(threads, 2);
  EXPECT_EQ(t.jobs, 2);
  EXPECT_EQ(sorted_lines(threads / "sweep.csv"), sorted_lines(serial / "sweep.csv"));
}

// @req R-SWEEP-4
// An exception of one thread (here the progress callback of the third row, on 2 threads) ends
// the sweep with that exception once both threads have stopped, and no further point is handed
// out: at most one more row (the other thread's point in progress) than the 3 written before it.
// (The failed write is recorded under the writing lock: before, the other thread could take the
// lock again and again while the failed one waited to be scheduled, 13 rows more in one CI run.)
TEST(SweepRun, ThreadExceptionStopsTheSweep) {
  const fs::path dir = fresh_dir("thread-throws");
  sweep::Options o;
  o.dir = dir;
  o.jobs = 2;
  o.on_row = [](const std::int64_t done, std::int64_t /*n*/) {
    if (done == 3) {
      throw std::runtime_error("progress failed at row 3");
    }
  };
  try {
    (void)sweep::run(toy_grid(), toy_base(), toy_columns(), toy_evaluate(), o);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "progress failed at row 3");
  }
  const std::vector<std::string> lines = sorted_lines(dir / "sweep.csv");
  EXPECT_GE(lines.size(), 1U + 3U);  // the header and the rows written before the exception
  EXPECT_LE(lines.size(), 1U + 4U);  // of 20 points
}

// @req R-SWEEP-5
// Resume: the CSV cut inside its 8th data row (as a kill during a write leaves it) and its last
// rows removed; the resumed sweep computes only the missing points and gives the same table.
TEST(SweepRun, ResumeRecomputesNothingKept) {
  const fs::path full = fresh_dir("full");
  (void)toy_run(full, 1);
  const fs::path dir = fresh_dir("resume");
  fs::create_directories(dir);
  const std::string text = read_text(full / "sweep.csv");
  std::size_t cut = 0;
  for (int line = 0; line < 8; ++line) {  // the header and 7 rows
    cut = text.find('\n', cut) + 1;
  }
  cut += 5;  // inside the 8th row
  {
    std::ofstream out(dir / "sweep.csv", std::ios::binary);
    out << text.substr(0, cut);
  }
  std::atomic<int> calls{0};
  const sweep::Totals t = toy_run(dir, 2, &calls, true);
  EXPECT_EQ(calls.load(), 20 - 7);
  EXPECT_EQ(t.resumed, 7);
  EXPECT_EQ(t.computed, 13);
  EXPECT_EQ(sorted_lines(dir / "sweep.csv"), sorted_lines(full / "sweep.csv"));
  // Resuming a finished sweep computes nothing; its failure is still counted.
  calls = 0;
  const sweep::Totals again = toy_run(dir, 1, &calls, true);
  EXPECT_EQ(calls.load(), 0);
  EXPECT_EQ(again.failed, 1);
  // --resume without a CSV starts afresh.
  EXPECT_EQ(toy_run(fresh_dir("resume-new"), 1, nullptr, true).computed, 20);
}

// @req R-SWEEP-5
// A CSV of another sweep is refused: another header; a row that is not a point of this grid.
TEST(SweepRun, ResumeRefusesAnotherSweep) {
  const fs::path dir = fresh_dir("other");
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "sweep.csv");
    out << "beam.EI,point,status,omega_scale,label\n";
  }
  EXPECT_THROW(toy_run(dir, 1, nullptr, true), InvalidArgument);
  {
    std::ofstream out(dir / "sweep.csv");
    out << "beam.EI,axial.L0,point,status,omega_scale,label\n0.02,0.5,0,ok,1,x\n";
  }
  EXPECT_THROW(toy_run(dir, 1, nullptr, true), InvalidArgument);
}

// @req R-SWEEP-4
// MPI: mpirun -n 3 (oversubscribed: the CI machine has 2 cores) of the driver gives the serial
// table bit for bit after sorting. Open MPI keeps some of MPI_Init's allocations by design: under
// LeakSanitizer the driver runs with the suppressions of lsan-mpi.supp (MPI's libraries only).
TEST(SweepRun, MpiRanksEqualSerial) {
  const fs::path serial = fresh_dir("mpi-serial");
  (void)toy_run(serial, 1);
  const fs::path dir = fresh_dir("mpi");
  const std::string log = (dir.parent_path() / "mpi.log").string();
  const int status = mpirun(FLEXB_MPIRUN, FLEXB_LSAN_MPI, 3, {FLEXB_SWEEP_MPI_DRIVER, dir.string()}, log);
  ASSERT_EQ(status, 0) << read_text(log);
  EXPECT_EQ(sorted_lines(dir / "sweep.csv"), sorted_lines(serial / "sweep.csv"));
  EXPECT_NE(read_text(dir / "sweep.json").find("\"ranks\": 3"), std::string::npos);
}

// @req R-SWEEP-6
// The map: curves for one key, a heat map for two (PNG files written); three keys, a missing
// column and a missing CSV are reported, not thrown.
TEST(SweepMap, CurvesAndHeatMap) {
  const fs::path two = fresh_dir("map2");
  (void)toy_run(two, 2);
  const sweep::MapResult m2 =
      sweep::plot_map(toy_grid(), two / "sweep.csv", {"omega_scale"}, two / "map.png");
  EXPECT_TRUE(m2.ok) << m2.message;
  EXPECT_TRUE(fs::exists(two / "map.png"));
  const fs::path one = fresh_dir("map1");
  sweep::Options o;
  o.dir = one;
  const sweep::Grid g({sweep::parse_axis("beam.EI=0.01:10:4")});
  (void)sweep::run(g, toy_base(), toy_columns(), toy_evaluate(), o);
  const sweep::MapResult m1 = sweep::plot_map(g, one / "sweep.csv", {"omega_scale"}, one / "c.png");
  EXPECT_TRUE(m1.ok) << m1.message;
  EXPECT_TRUE(fs::exists(one / "c.png"));
  EXPECT_FALSE(sweep::plot_map(g, one / "sweep.csv", {"nothing"}, one / "x.png").ok);
  EXPECT_FALSE(sweep::plot_map(g, one / "none.csv", {"omega_scale"}, one / "x.png").ok);
  const sweep::Grid three({sweep::parse_axis("beam.EI=1:2:2"), sweep::parse_axis("axial.L0=1:2:2"),
                           sweep::parse_axis("axial.v=0:1:2")});
  EXPECT_FALSE(sweep::plot_map(three, one / "sweep.csv", {"omega_scale"}, one / "x.png").ok);
}

// @req R-SWEEP-4
// Without a launcher's environment the sweep does not start MPI.
TEST(SweepRun, NoLauncherNoMpi) {
  if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr && std::getenv("PMI_SIZE") == nullptr &&
      std::getenv("PMIX_RANK") == nullptr) {
    EXPECT_FALSE(sweep::under_mpi_launcher());
  }
  EXPECT_EQ(toy_run(fresh_dir("no-mpi"), 1).ranks, 1);
}

// @req R-SWEEP-4
// The MPI engine is a plugin: looked for beside an installed program's bin/ (lib/flexb/), then in
// the build tree, where the build put it. A plugin that cannot be loaded is an EngineUnavailable
// naming each path tried with dlerror()'s reason: a missing file, and a library (the C library
// this test already has loaded) without the engine's factory.
TEST(SweepRun, MpiEngineLoadedFromTheInstallOrTheBuildTree) {
  const std::vector<fs::path> paths = sweep::mpi_engine_paths();
  ASSERT_EQ(paths.size(), 2U);
  const fs::path program = fs::read_symlink("/proc/self/exe");
  EXPECT_EQ(paths[0], (program.parent_path().parent_path() / "lib" / "flexb" /
                       paths[1].filename()).lexically_normal());
  EXPECT_TRUE(fs::exists(paths[1])) << paths[1];
  Dl_info libc{};
  ASSERT_NE(dladdr(reinterpret_cast<void*>(&std::abort), &libc), 0);  // NOLINT: a function's address
  const fs::path missing = fresh_dir("no-engine") / "libflexb_sweep_mpi.so";
  try {
    (void)sweep::detail::load_mpi_engine({missing, libc.dli_fname});
    ADD_FAILURE() << "no exception";
  } catch (const sweep::EngineUnavailable& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(missing.string() + ": cannot open shared object file"), std::string::npos)
        << what;
    EXPECT_NE(what.find(std::string(libc.dli_fname) + ": undefined symbol: flexb_sweep_mpi_engine"),
              std::string::npos) << what;
    EXPECT_NE(what.find("cmake --install"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace flexb::testing
