// Tests of `flexb run` on the spatial beam of Ch. 6 (beam.model = "spatial"): the real binary on
// short constant-step runs of the shipped scenes scenes/ch6-spatial-nested*.toml (Sec. 6.7.3)
// and of scenes of the test's own that keep the motion in the x-y plane.
// Expected values: the planar model's history (a spatial scene with only in-plane motion is the
// planar model in its y plane and zero in z, R-SPATSYS-1, R-SPATSYS-2) and the statement of
// Sec. 6.7.3 (the tip deflects more in z, the softer plane, than in y).
#include "flexb_runner.hpp"
#include "flexb_test_support.hpp"

#include "data_base/data_base.hpp"
#include "dynamic_equations/spatial_system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"
#include "time_integration/time_integration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace flexb::testing {
namespace {

namespace fs = std::filesystem;

const TestDirs test_dir{"test_spatial_run"};

/// 50 constant steps of 1 ms, a row each.
const std::string kShortRun =
    "[time]\nend = 0.05\nstep = \"constant\"\ndt = 1.0e-3\noutput_interval = 0.0\n";

/// The nested beam of Sec. 6.7.3 without rotation (the shipped scene's data, its tip mass and
/// damping), the x-y plane only: the planar scene, and the spatial one is this with EI_z, EI_y
/// (and the envelope's) in place of EI and the tip's z at 0.
/// [beam] of 4 elements with Table 6.4's rho_A (the shipped scenes') and rigidity EI (text).
std::string beam_of(const std::string& EI) {
  return "[beam]\nrho_A = 0.018389\nEI = " + EI + "\nelements = 4\n";
}

const std::string kPlanarNested = "title = \"nested, planar\"\n" + beam_of("0.74492") + R"([envelope]
support = "cantilever"
length = 0.3
rho_A = 0.0216
EI = 2.32167
[axial]
profile = "smooth-ramp"
L0 = 0.35
c = 0.7
tau = 2.4
hold = true
cause = "root-force"
[tip]
mass = 643.6149e-6
[damping]
model = "yuh-young"
[initial]
tip_deflection = 0.01
)" + kShortRun;

/// A beam protruding from a wall turning about Z (Yuh & Young's test case 6 of Sec. 6.7.2): the
/// planar scene; the spatial one turns about z only.
const std::string kPlanarTurning = "title = \"turning, planar\"\n" + beam_of("0.098288") + R"([axial]
profile = "polynomial"
L0 = 0.4
v = 0.035
cause = "root-force"
[rotation]
z = { profile = "constant", omega = 2.6 }
[initial]
tip_deflection = 0.024
)" + kShortRun;

std::string spatial_of(std::string planar) {
  planar = replace_all(planar, "[beam]\n", "[beam]\nmodel = \"spatial\"\n");
  planar = replace_all(planar, "EI = 0.74492\n", "EI_z = 0.74492\nEI_y = 0.098288\n");
  planar = replace_all(planar, "EI = 2.32167\n", "EI_z = 2.32167\nEI_y = 0.711667\n");
  planar = replace_all(planar, "EI = 0.098288\n", "EI_z = 0.098288\nEI_y = 0.03\n");
  return replace_all(planar, "[initial]\n", "[initial]\ntip_deflection_z = 0.0\n");
}

/// history.csv of `flexb run` of the scene text (written as name.toml in dir).
Csv run_history(const fs::path& dir, const std::string& name, const std::string& text,
                const std::vector<std::string>& extra = {}) {
  const fs::path scene = dir / (name + ".toml");
  std::ofstream(scene) << text;
  std::vector<std::string> args{"run", scene.string(), "--out", (dir / name).string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const FlexbRun r = run_flexb(args);
  EXPECT_EQ(r.status, 0) << r.err;
  return read_csv(dir / name / "history.csv");
}

/// The largest |value| of column c.
double largest(const Csv& h, const std::string& c) {
  double m = 0.0;
  for (const std::vector<double>& row : h.rows) {
    m = std::max(m, std::abs(row[h.col(c)]));
  }
  return m;
}

/// The largest |tip_y|, |tip_z| of the shipped scene `name` read with the overrides (the scene
/// path of `flexb run` in-process: model_spec, spatial_spec, the tip-load shape), integrated
/// with 60 constant Newmark steps of 30 ms over [0, 1.8 s].
std::array<double, 2> largest_tips(const std::string& name,
                                   const std::vector<flexb::scene::Override>& overrides) {
  const flexb::scene::Scene s = flexb::scene::read_scene_file(kScenes / name, overrides);
  const flexb::db::Model m(flexb::scene::model_spec(s));
  const flexb::scene::SpatialSpec spec = flexb::scene::spatial_spec(s, m);
  const flexb::dyn::SpatialBeamSystem system(m, spec.EI_y, spec.rotation);
  EXPECT_EQ(system.n_dofs(), 32);
  using flexb::dyn::SpatialBeamSystem;
  const flexb::la::Index iy = system.free_dof(SpatialBeamSystem::node_dof(m.tip_node(), 0));
  const flexb::la::Index iz = system.free_dof(SpatialBeamSystem::node_dof(m.tip_node(), 1));
  flexb::integ::Options o;
  o.control = flexb::integ::StepControl::constant;
  o.t_end = 1.8;
  o.dt = 0.03;
  std::array<double, 2> largest{0.0, 0.0};
  const flexb::integ::Summary r = flexb::integ::integrate(
      system, system.tip_load_shape(s.derived.L, s.initial.tip_deflection, s.initial.tip_deflection_z),
      flexb::la::zeros(system.n_dofs()), o, [&](const flexb::integ::Sample& x) {
        largest[0] = std::max(largest[0], std::abs(x.state.y(iy)));
        largest[1] = std::max(largest[1], std::abs(x.state.y(iz)));
      });
  EXPECT_EQ(r.status, flexb::integ::Status::completed) << name;
  EXPECT_EQ(r.steps, 60) << name;
  return largest;
}

/// The planar scene text and its spatial twin (spatial_of) through `flexb run`: the histories
/// agree (the tests below say how); tag names the runs.
void expect_planar_history(const std::string& planar, const std::string& tag) {
  const fs::path dir = test_dir("in-plane-" + tag);  // one each: ctest runs the two at once
  const Csv p = run_history(dir, tag + "-planar", planar);
  const Csv s = run_history(dir, tag + "-spatial", spatial_of(planar));
  // The planar scene takes the planar path: no tip_z column, no "model" in its summary.
  EXPECT_EQ(std::find(p.header.begin(), p.header.end(), "tip_z"), p.header.end()) << tag;
  EXPECT_FALSE(contains(slurp(dir / (tag + "-planar") / "summary.json"), "\"model\""));
  ASSERT_EQ(s.rows.size(), p.rows.size()) << tag;
  ASSERT_EQ(s.rows.size(), 51U) << tag;
  const double scale = largest(p, "tip_y");
  ASSERT_GT(scale, 0.0);
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    for (const char* c : {"t", "L"}) {
      EXPECT_EQ(s.rows[k][s.col(c)], p.rows[k][p.col(c)]) << tag << " row " << k << " " << c;
    }
    EXPECT_TRUE(near(s.rows[k][s.col("tip_y")], p.rows[k][p.col("tip_y")], 0.0, 1e-10 * scale))
        << tag << " row " << k;
    EXPECT_EQ(s.rows[k][s.col("tip_z")], 0.0) << tag << " row " << k;
    EXPECT_TRUE(near(s.rows[k][s.col("energy")], p.rows[k][p.col("energy")], 0.0,
                     1e-10 * largest(p, "energy")))
        << tag << " row " << k;
  }
}

/// The planar scene with the x-z plane's rigidities (EI_y of spatial_of) as its EI.
std::string z_plane_of(std::string planar) {
  planar = replace_all(planar, "EI = 0.74492\n", "EI = 0.098288\n");
  return replace_all(planar, "EI = 2.32167\n", "EI = 0.711667\n");
}

/// `flexb modes SCENE --json` of the scene text (written as name.toml in dir): its output.
std::string modes_json(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path scene = dir / (name + ".toml");
  std::ofstream(scene) << text;
  const FlexbRun r = run_flexb({"modes", scene.string(), "--json"});
  EXPECT_EQ(r.status, 0) << r.err;
  return r.out;
}

/// The objects of the "critical" array of a stability JSON, each from its "label" on.
std::vector<std::string> split_events(const std::string& json) {
  std::vector<std::string> out;
  const std::size_t begin = json.find("\"critical\":");
  const std::size_t end = json.find("\"static_critical\":");
  for (std::size_t at = json.find("\"label\":", begin); at < end;) {
    const std::size_t next = json.find("\"label\":", at + 1);
    out.push_back(json.substr(at, std::min(next, end) - at));
    at = next;
  }
  return out;
}

/// The values of key in the spatial modes' JSON whose plane is `plane`, in order.
std::vector<double> of_plane(const std::string& json, const std::string& key,
                             const std::string& plane) {
  const std::vector<double> all = json_numbers(json, key);
  const std::vector<std::string> planes = json_strings(json, "planes");
  EXPECT_EQ(all.size(), planes.size()) << key;
  std::vector<double> out;
  for (std::size_t i = 0; i < std::min(all.size(), planes.size()); ++i) {
    if (planes[i] == plane) {
      out.push_back(all[i]);
    }
  }
  return out;
}

/// x with round-trip digits (a command-line value).
std::string round_trip_text(const double x) {
  std::array<char, 32> b{};
  (void)std::snprintf(b.data(), b.size(), "%.17g", x);
  return b.data();
}

/// work-precision.csv of `flexb accuracy` of the scene text (name.toml in dir) over 20 ms on one
/// mesh of 2 elements per region, the constant steps of Newmark and generalised-alpha at 5
/// tolerances, 64 reference steps per time scale, each run once; extra appended.
Csv accuracy_csv(const fs::path& dir, const std::string& name, const std::string& text,
                 const std::vector<std::string>& extra = {}) {
  const fs::path scene = dir / (name + ".toml");
  std::ofstream(scene) << replace_all(text, "end = 0.05\n", "end = 0.02\n");
  std::vector<std::string> args{"accuracy", scene.string(), "--out", (dir / name).string(),
                                "--elements", "2", "--methods", "newmark-constant,galpha-constant",
                                "--tolerances", "5", "--reference-steps", "64", "--min-cpu", "0",
                                "--no-plot"};
  args.insert(args.end(), extra.begin(), extra.end());
  const FlexbRun r = run_flexb(args);
  EXPECT_EQ(r.status, 0) << r.err;
  return read_csv(dir / name / "work-precision.csv");
}

}  // namespace

// @req R-SPAT-7
// `flexb accuracy` of a spatial scene without rotation (the nested beam, tip at y = 0.01 m,
// z = 0.005 m) measures tip_y and tip_z: each run's error of tip_y is the planar scene's (EI_z)
// and that of tip_z the planar scene's with EI_y started from 0.005 m, run on the same steps
// (--time-scale: the spatial study's T, the least over both planes); error is the larger of the
// two. Constant steps only: an error control's steps follow the norm over all DOFs, which
// couples the planes. Measured: the errors agree to 8e-17 m (1e-14 of the 0.01 m tip).
// Tolerance 1e-11 of the tip (1e-13 m): the same arithmetic on a system twice the size, its
// round-off (1e-14 of the tip here) free to differ in another build's order of operations.
TEST(SpatialRun, AccuracyMeasuresBothPlanesAsThePlanarStudies) {
  const fs::path dir = test_dir("accuracy");
  std::string spatial = spatial_of(kPlanarNested);
  spatial = replace_all(spatial, "tip_deflection_z = 0.0\n", "tip_deflection_z = 0.005\n");
  const Csv s = accuracy_csv(dir, "spatial", spatial);
  const std::string json = slurp(dir / "spatial" / "work-precision.json");
  EXPECT_EQ(json_strings(json, "measured"), (std::vector<std::string>{"tip_y", "tip_z"}));
  const double T = json_number(json, "time_scale_s");
  ASSERT_GT(T, 0.0);
  const std::vector<std::string> same_steps{"--time-scale", round_trip_text(T)};
  const Csv y = accuracy_csv(dir, "planar-y", kPlanarNested, same_steps);
  const Csv z = accuracy_csv(dir, "planar-z",
                             replace_all(z_plane_of(kPlanarNested), "tip_deflection = 0.01\n",
                                         "tip_deflection = 0.005\n"),
                             same_steps);
  ASSERT_EQ(s.rows.size(), 10U);
  ASSERT_EQ(y.rows.size(), s.rows.size());
  ASSERT_EQ(z.rows.size(), s.rows.size());
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    EXPECT_EQ(s.rows[k][s.col("tolerance")], y.rows[k][y.col("tolerance")]) << "row " << k;
    EXPECT_EQ(s.rows[k][s.col("tolerance")], z.rows[k][z.col("tolerance")]) << "row " << k;
    const double ey = y.rows[k][y.col("error")];
    const double ez = z.rows[k][z.col("error")];
    EXPECT_GT(ez, 0.0) << "row " << k;
    EXPECT_TRUE(near(s.rows[k][s.col("error_tip_y")], ey, 0.0, 1e-11 * 0.01)) << "row " << k;
    EXPECT_TRUE(near(s.rows[k][s.col("error_tip_z")], ez, 0.0, 1e-11 * 0.01)) << "row " << k;
    EXPECT_TRUE(near(s.rows[k][s.col("time_error_tip_z")], z.rows[k][z.col("time_error")], 0.0,
                     1e-11 * 0.01))
        << "row " << k;
    EXPECT_EQ(s.rows[k][s.col("error")],
              std::max(s.rows[k][s.col("error_tip_y")], s.rows[k][s.col("error_tip_z")]))
        << "row " << k;
  }
}

// @req R-SPAT-3 R-SPAT-6
// A spatial scene with only in-plane motion — here the nested beam of Sec. 6.7.3 with its tip
// mass and damping but no rotation; below a beam turning about Z alone — started with the tip
// at z = 0, gives through `flexb run` the planar scene's history: the same t, L and tip_y, and
// tip_z exactly 0 in every row (the y-z blocks and R_eq's z entries are exactly zero then), and
// the energy column the planar energy (4.5) (the x-z plane's part is 0); the
// planar scene's run stays planar (no tip_z column, no "model" key in its summary).
// 50 constant steps of 1 ms (a short span: identity of the equations, not the physics). Tolerance
// 1e-10 of the largest |tip_y|: the same arithmetic on a system twice the size (LU pivoting in
// another order), round-off amplified over 50 steps; history.csv holds round-trip digits.
TEST(SpatialRun, InPlaneNestedSceneGivesThePlanarHistory) {
  expect_planar_history(kPlanarNested, "nested");
}

// @req R-SPAT-3 R-SPAT-6
// As above for a beam turning about Z alone (Yuh & Young's test case 6, Sec. 6.7.2): the
// spatial scene's rotation.z goes through spatial_spec to the spatial system, and the result
// is the planar rotating beam's. Same steps and tolerance.
TEST(SpatialRun, InPlaneTurningSceneGivesThePlanarHistory) {
  expect_planar_history(kPlanarTurning, "turning");
}

// @req R-SPAT-3
// Sec. 6.7.3: "since both the envelope and flexible extendible beams are less stiff in bending
// about the y-axis, the corresponding tip-deflections in the z-direction are larger than the
// tip-deflections in the y-direction" — the shipped scenes (I_y < I_z in both sections, 32 DOFs)
// over [0, 1.8 s] (three quarters of the prescribed motion; before about 0.6 s both largest
// values are the initial 0.01 m) with 60 constant Newmark steps of 30 ms (cheap under the
// sanitizers): the tip-mass scene through `flexb run` (its summary's tip_max_abs and
// tip_z_max_abs), the other and the turned sections through the same scene path in-process.
// Measured (release build), largest |tip_y|, |tip_z| in m: 0.0243, 0.0623 without and 0.0217,
// 0.0548 with the tip mass (1 ms steps over [0, 2.4 s]: 0.0132, 0.0579 and 0.0125, 0.0781).
// With the sections turned (EI_y and EI_z exchanged in the beam and the envelope) the order
// must reverse, so the check can fail. No tolerance: an inequality with a margin above a factor
// 2.5, larger than the coarse step's error.
TEST(SpatialRun, ShippedSceneDeflectsMoreInItsSofterPlane) {
  const fs::path dir = test_dir("softer-plane");
  const std::vector<std::string> span{"--set", "time.end=1.8",    "--set", "time.step=constant",
                                      "--set", "time.dt=0.03",    "--set", "time.output_interval=0"};
  const std::string name = "ch6-spatial-nested-tip-mass";
  const Csv h = run_history(dir, name, shipped_scene(name + ".toml"), span);
  EXPECT_EQ(h.rows.size(), 61U);
  const std::string summary = slurp(dir / name / "summary.json");
  EXPECT_EQ(json_number(summary, "dofs"), 32.0);
  EXPECT_EQ(json_string(summary, "model"), "spatial");
  EXPECT_EQ(json_number(summary, "tip_z_max_abs"), largest(h, "tip_z"));
  EXPECT_GT(json_number(summary, "tip_z_max_abs"), json_number(summary, "tip_max_abs"));
  const std::array<double, 2> without = largest_tips("ch6-spatial-nested.toml", {});
  EXPECT_GT(without[1], without[0]);
  const std::array<double, 2> turned =
      largest_tips(name + ".toml", {{"beam.EI_y", "0.74492"}, {"beam.EI_z", "0.098288"},
                                    {"envelope.EI_y", "2.32167"}, {"envelope.EI_z", "0.711667"}});
  EXPECT_GT(turned[0], turned[1]);
}

// @req R-SPAT-3
// `flexb scene-check` takes a spatial scene: the resolved scene names the spatial keys and the
// history's 7 columns (tip_z); a short constant-step [time] keeps its probe cheap.
TEST(SpatialRun, SceneCheckTakesASpatialScene) {
  const FlexbRun checked = run_flexb({"scene-check", (kScenes / "ch6-spatial-nested.toml").string(),
                                      "--set", "time.step=constant", "--set", "time.dt=0.01",
                                      "--set", "time.end=0.05"});
  EXPECT_EQ(checked.status, 0) << checked.err;
  for (const char* part : {"model = \"spatial\"", "EI_y = 0.098288", "tip_deflection_z = 0.01",
                           "x = { profile = \"linear\"", "(7 columns)"}) {
    EXPECT_TRUE(contains(checked.out, part)) << part << " in\n" << checked.out;
  }
}

// @req R-SPAT-3 R-SPAT-4 R-SPAT-5
// What a spatial run cannot do is refused before anything runs, exit status 2 naming
// beam.model: the planar beam's --field and --plot with flexb run (--invariants and --animate
// take the same check; sweep calls scene::require_planar_scene, docs/scenes.md [beam]; flexb
// accuracy takes a spatial scene, R-SPAT-7). flexb modes and stability take the shipped spatial scene, whose frame
// turns about X, Y and Z at time.start ((6.67)-(6.69)): its planes couple, the modes are labelled
// coupled (32 DOFs: 32 modes, or pairs of real eigenvalues where the damping overdamps one) and the stability sweep is one sweep of the coupled system
// (U up to 0.5: a few samples of the 64 eigenvalues).
TEST(SpatialRun, PlanarOnlyAnalysesAreRefused) {
  const fs::path dir = test_dir("refused");
  const fs::path scene = dir / "s.toml";
  std::ofstream(scene) << shipped_scene("ch6-spatial-nested.toml") << "[stability]\nU_max = 0.5\n";
  for (const char* option : {"--field", "--plot"}) {
    const FlexbRun r = run_flexb({"run", scene.string(), "--out", (dir / "o").string(), option});
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_TRUE(contains(r.err, "beam.model")) << option << ": " << r.err;
    EXPECT_TRUE(contains(r.err, option)) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "o" / "history.csv"));
  const FlexbRun modes = run_flexb({"modes", scene.string(), "--json"});
  EXPECT_EQ(modes.status, 0) << modes.err;
  EXPECT_EQ(json_string(modes.out, "model"), "spatial");
  EXPECT_EQ(json_number(modes.out, "dofs"), 32.0);
  EXPECT_TRUE(contains(modes.out, "\"decoupled\": false")) << modes.out;
  const std::vector<std::string> planes = json_strings(modes.out, "planes");
  EXPECT_EQ(planes.size() + json_numbers(modes.out, "real_eigenvalues").size() / 2, 32U);
  EXPECT_TRUE(std::ranges::all_of(planes, [](const std::string& p) { return p == "coupled"; }));
  const FlexbRun stability = run_flexb({"stability", scene.string(), "--json"});
  EXPECT_EQ(stability.status, 0) << stability.err;
  EXPECT_TRUE(contains(stability.out, "\"planes_swept_apart\": false")) << stability.out;
}

// @req R-SPAT-4
// `flexb modes` of a spatial scene without rotation (the nested beam of Sec. 6.7.3 with its tip
// mass and Yuh & Young's damping in each plane, 4 + 4 elements) gives the modes of the two planar
// scenes: those labelled y are the planar scene's (EI_z), those labelled z the planar scene's
// with EI_y, with their damping ratios. The lowest 6 of each plane are compared (above them the
// Rayleigh damping may overdamp a mode, which the spatial command lists as two real
// eigenvalues). Tolerance 1e-9 relative: the first-order eigen-solve against the planar
// symmetric one (the driver test's bound, tests/stability_analysis); the JSON carries
// round-trip digits.
TEST(SpatialRun, ModesWithoutRotationAreThoseOfBothPlanes) {
  const fs::path dir = test_dir("modes");
  const std::string y = modes_json(dir, "y", kPlanarNested);
  const std::string z = modes_json(dir, "z", z_plane_of(kPlanarNested));
  const std::string s = modes_json(dir, "s", spatial_of(kPlanarNested));
  EXPECT_TRUE(contains(s, "\"decoupled\": true")) << s;
  for (const auto& [planar, plane] : {std::pair{y, "y"}, std::pair{z, "z"}}) {
    for (const char* key : {"frequencies_rad_s", "damping_ratios"}) {
      const std::vector<double> expected = json_numbers(planar, key);
      const std::vector<double> actual = of_plane(s, key, plane);
      ASSERT_GE(expected.size(), 6U) << key;
      ASSERT_GE(actual.size(), 6U) << plane << " " << key << " in\n" << s;
      for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_TRUE(near(actual[i], expected[i], 1e-9)) << plane << " " << key << " " << i + 1;
      }
    }
  }
}

// @req R-SPAT-6
// The energy of a spatial run with motion out of the plane only — the nested scene started from
// tip_z = 0.01 m, tip_y = 0, no rotation — is the planar energy (4.5) of the x-z plane: the
// planar scene with EI_y, row by row, and tip_z is its tip_y (the in-plane case is
// expect_planar_history's). 50 constant steps of 1 ms; tolerance as there (1e-10 of the largest
// value: the same arithmetic on a system twice the size).
TEST(SpatialRun, OutOfPlaneEnergyIsThePlanarEnergyOfThatPlane) {
  const fs::path dir = test_dir("energy-z");
  const Csv p = run_history(dir, "planar-z", z_plane_of(kPlanarNested));
  std::string spatial = spatial_of(kPlanarNested);
  spatial = replace_all(spatial, "tip_deflection_z = 0.0\ntip_deflection = 0.01\n",
                        "tip_deflection_z = 0.01\ntip_deflection = 0.0\n");
  const Csv s = run_history(dir, "spatial-z", spatial);
  ASSERT_EQ(s.rows.size(), p.rows.size());
  ASSERT_EQ(s.rows.size(), 51U);
  const double scale = largest(p, "energy");
  ASSERT_GT(scale, 0.0);
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    EXPECT_TRUE(near(s.rows[k][s.col("energy")], p.rows[k][p.col("energy")], 0.0, 1e-10 * scale))
        << "row " << k;
    EXPECT_TRUE(near(s.rows[k][s.col("tip_z")], p.rows[k][p.col("tip_y")], 0.0,
                     1e-10 * largest(p, "tip_y")))
        << "row " << k;
    EXPECT_EQ(s.rows[k][s.col("tip_y")], 0.0) << "row " << k;
  }
  const std::string summary = slurp(dir / "spatial-z" / "summary.json");
  EXPECT_TRUE(near(json_number(summary, "energy_start"), p.rows.front()[p.col("energy")], 0.0,
                   1e-10 * scale));
}

// @req R-SPAT-5
// `flexb stability` of a spatial beam without rotation (the turning beam's 4 elements extruding
// at L = 0.4 m, without the rotation, EI_z
// = 0.098288, EI_y = 0.03 N m^2) sweeps each plane apart: its critical values up to U = 3 are
// the planar scene's with EI_y (swept to 3 sqrt(EI_z/EI_y)) at U sqrt(EI_y/EI_z), labelled z,
// with the planar labels and types (the planar scene with EI_z has none below 3); --loci,
// --richardson and a parabolic profile are refused. Measured: the
// z plane's U1,2 and U1 at 1.9497 and 2.2224. Tolerance 1e-9 relative: both root-found to
// 1e-12 (flexb stability's tolerance) on matrices equal to round-off; the JSON's round-trip
// digits.
TEST(SpatialRun, StabilityWithoutRotationSweepsEachPlane) {
  const fs::path dir = test_dir("stability");
  // The turning beam's scene without its rotation (its [initial] and [time] unused here).
  const std::string planar =
      replace_all(kPlanarTurning, "[rotation]\nz = { profile = \"constant\", omega = 2.6 }\n", "") +
      "[stability]\nU_max = 3.0\n";
  const double ratio = std::sqrt(0.03 / 0.098288);
  const auto stability = [&](const std::string& name, const std::string& text) {
    const fs::path scene = dir / (name + ".toml");
    std::ofstream(scene) << text;
    const FlexbRun r = run_flexb({"stability", scene.string(), "--json"});
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out;
  };
  const std::string y = stability("y", planar);
  const std::string z = stability(
      "z", replace_all(replace_all(planar, "EI = 0.098288\n", "EI = 0.03\n"), "U_max = 3.0\n",
                       "U_max = " + std::to_string(3.0 / ratio) + "\n"));
  const std::string s = stability(
      "s", replace_all(replace_all(planar, "EI = 0.098288\n", "EI_z = 0.098288\nEI_y = 0.03\n"),
                       "[beam]\n", "[beam]\nmodel = \"spatial\"\n"));
  EXPECT_TRUE(contains(y, "\"critical\": []")) << y;
  EXPECT_TRUE(contains(s, "\"planes_swept_apart\": true")) << s;
  // What this sweep does not write or cannot sweep is refused (exit status 2, naming it): the
  // loci of planes swept apart, and a parabolic profile (option (a) only).
  const FlexbRun loci = run_flexb({"stability", (dir / "s.toml").string(), "--loci",
                                   (dir / "loci.csv").string()});
  EXPECT_EQ(loci.status, 2);
  EXPECT_TRUE(contains(loci.err, "--loci")) << loci.err;
  EXPECT_FALSE(fs::exists(dir / "loci.csv"));
  // --richardson extrapolates over meshes where the order is verified: planar scenes only.
  const FlexbRun rich = run_flexb({"stability", (dir / "s.toml").string(), "--richardson"});
  EXPECT_EQ(rich.status, 2);
  EXPECT_TRUE(contains(rich.err, "--richardson")) << rich.err;
  std::string parabolic_text = replace_all(slurp(dir / "s.toml"),
                                           "profile = \"polynomial\"\nL0 = 0.4\nv = 0.035\n",
                                           "profile = \"parabolic\"\neta = 0.5\n");
  parabolic_text = replace_all(parabolic_text, "[time]\nend = 0.05\n", "[time]\nstart = 0.5\nend = 0.6\n");
  std::ofstream(dir / "p.toml") << parabolic_text;
  const FlexbRun parabolic = run_flexb({"stability", (dir / "p.toml").string()});
  EXPECT_EQ(parabolic.status, 2);
  EXPECT_TRUE(contains(parabolic.err, "p.toml:9: axial.profile = \"parabolic\"")) << parabolic.err;
  const std::vector<std::string> parts = split_events(s);
  const std::vector<std::string> expected = split_events(z);
  ASSERT_EQ(parts.size(), 2U) << s;
  ASSERT_EQ(parts.size(), expected.size()) << z;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    EXPECT_EQ(json_string(parts[i], "plane"), "z");
    EXPECT_EQ(json_string(parts[i], "label"), json_string(expected[i], "label"));
    EXPECT_EQ(json_string(parts[i], "type"), json_string(expected[i], "type"));
    EXPECT_TRUE(near(json_number(parts[i], "U"), json_number(expected[i], "U") * ratio, 1e-9))
        << json_string(parts[i], "label");
  }
}

}  // namespace flexb::testing
