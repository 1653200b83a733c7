// Tests of flexb modes --length, --sweep-length, --csv, --modes and its warnings
// (requirements/functional/command.md, R-CLI-14 to R-CLI-16).
//
// Test plan: the real binary on the shipped 10-element similarity scene (a clamped-free beam
// without tip mass or damping, L = η√t) against the exact Euler–Bernoulli cantilever frequency
// ω1 = (β1L)²√(EI/ρA)/L², β1L = 1.87510407; bad values of each option exit 2 naming it.
#include "flexb_runner.hpp"
#include "flexb_test_support.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using flexb::testing::contains;
using flexb::testing::run_flexb;

namespace {

const std::string kModesScenes = std::string(FLEXB_SOURCE_DIR) + "/scenes/";
const std::string kSimilarity = kModesScenes + "ch4-similarity-n10.toml";
constexpr double kBeta1L = 1.8751040687119611;         // first root of cos βL cosh βL = −1
const double kRootEIPerRhoA = std::sqrt(0.098288 / 0.018389);  // the scene's √(EI/ρA), m²/s
constexpr double kEta = 3.812448;                      // the scene's axial.eta, m/√s
constexpr double kTimeStart = 0.0688007;               // the scene's time.start, s
constexpr double kTimeEnd = 103.5746;                  // the scene's time.end, s

double exact_omega1(const double L) { return kBeta1L * kBeta1L * kRootEIPerRhoA / (L * L); }

/// The first number of the JSON array after "key": (NaN when absent).
double first_in_array(const std::string& json, const std::string& key) {
  const std::size_t at = flexb::testing::json_value_at(json, key);
  if (at >= json.size() || json[at] != '[') {
    return NAN;
  }
  return std::strtod(json.c_str() + at + 1, nullptr);
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
    ++n;
  }
  return n;
}

}  // namespace

// @req R-CLI-14
// --length L at L = 0.5 m and 2 m: ω1 against the exact cantilever value. Tolerance 1e-6
// relative: the 10-element h⁴ discretisation error of mode 1, 8.6e-7 (from above; R-CLI-6 uses
// the same bound; 8 elements would be 2.1e-6). The ratio ω1(0.5)/ω1(2) = (2/0.5)² to 1e-9: the discrete model scales exactly as
// 1/L² (l = L/n), so only the eigen-solve's round-off (~1e-13) separates them. The text names L.
TEST(ModesCommand, LengthGivesTheCantileverFrequencies) {
  const auto a = run_flexb({"modes", kSimilarity, "--length", "0.5", "--json", "--modes", "5"});
  const auto b = run_flexb({"modes", kSimilarity, "--length", "2", "--json", "--modes", "5"});
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.err, "");
  EXPECT_DOUBLE_EQ(flexb::testing::json_number(a.out, "L"), 0.5) << a.out;
  EXPECT_EQ(flexb::testing::json_string(a.out, "L_from"), "--length") << a.out;
  const double w_a = first_in_array(a.out, "frequencies_rad_s");
  const double w_b = first_in_array(b.out, "frequencies_rad_s");
  EXPECT_TRUE(flexb::testing::near(w_a, exact_omega1(0.5), 1e-6)) << w_a;
  EXPECT_TRUE(flexb::testing::near(w_b, exact_omega1(2.0), 1e-6)) << w_b;
  EXPECT_TRUE(flexb::testing::near(w_a / w_b, 16.0, 1e-9)) << w_a / w_b;
  EXPECT_EQ(count_of(a.out, ","), count_of(b.out, ","));  // --modes 5: the same keys, 5 numbers
  const auto text = run_flexb({"modes", kSimilarity, "--length", "0.5", "--modes", "5"});
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "at L = 0.5 m (--length, 10 elements")) << text.out;
  const auto start = run_flexb({"modes", kSimilarity, "--json"});
  EXPECT_EQ(flexb::testing::json_string(start.out, "L_from"), "L(t_start)") << start.out;
}

// @req R-CLI-14
// Bad --length values: not a number, ≤ 0, not finite, trailing text, and a length past the
// simply-supported envelope's limit beam.length − envelope.length = 1.7 − 0.3 = 1.4 m; each
// exits 2 naming --length, the value and what is expected. 1 m there is accepted.
TEST(ModesCommand, BadLengthIsBadInput) {
  for (const char* bad : {"0", "-1", "abc", "inf", "nan", "0.5m", ""}) {
    const auto r = run_flexb({"modes", kSimilarity, "--length", bad});
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "--length = " + std::string(bad) + "; expected the protruding "
                                "length L > 0 m"))
        << r.err;
  }
  const std::string nested = kModesScenes + "ch4-nested-soft.toml";
  const auto past = run_flexb({"modes", nested, "--length", "1.4"});
  EXPECT_EQ(past.status, 2) << past.err;
  EXPECT_TRUE(contains(past.err, "--length = 1.4; expected a protruding length 0 < L < "
                                 "beam.length - envelope.length = 1.4 m"))
      << past.err;
  const auto inside = run_flexb({"modes", nested, "--length", "1"});
  EXPECT_EQ(inside.status, 0) << inside.err;
}

// @req R-CLI-15
// --sweep-length 5 --csv: 5 rows, t from time.start to time.end equally spaced (1e-12 relative:
// the CSV's round-trip numbers), L = η√t of the parabolic profile (1e-12 relative, round-off),
// ω1 against the exact value at each L (1e-6: the 10-element h⁴ error) and ω1 L² constant
// (1e-9: the exact 1/L² scaling of the discrete model, as above); f_1 = ω1/2π. The JSON has one
// row per instant; the text table has its header with units.
TEST(ModesCommand, SweepLengthFollowsTheProfile) {
  const fs::path dir = flexb::testing::fresh_dir("ModesCommand", "sweep");
  const fs::path csv = dir / "sweep.csv";
  const auto r = run_flexb({"modes", kSimilarity, "--sweep-length", "5", "--modes", "3", "--csv",
                            csv.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(contains(r.out, "t [s]")) << r.out;
  EXPECT_TRUE(contains(r.out, "omega_3 [rad/s]")) << r.out;
  const auto c = flexb::testing::read_csv(csv);
  const std::vector<std::string> header{"t_s", "L_m", "omega_1_rad_s", "f_1_hz", "omega_2_rad_s",
                                        "f_2_hz", "omega_3_rad_s", "f_3_hz"};
  EXPECT_EQ(c.header, header);
  ASSERT_EQ(c.rows.size(), 5U);
  const double w1L2 = c.rows[0][2] * c.rows[0][1] * c.rows[0][1];
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const double t = kTimeStart + (kTimeEnd - kTimeStart) * static_cast<double>(i) / 4.0;
    const double L = c.rows[i][1];
    EXPECT_TRUE(flexb::testing::near(c.rows[i][0], t, 1e-12)) << i << ": " << c.rows[i][0];
    EXPECT_TRUE(flexb::testing::near(L, kEta * std::sqrt(t), 1e-12)) << i << ": " << L;
    EXPECT_TRUE(flexb::testing::near(c.rows[i][2], exact_omega1(L), 1e-6)) << i;
    EXPECT_TRUE(flexb::testing::near(c.rows[i][2] * L * L, w1L2, 1e-9)) << i;
    EXPECT_TRUE(flexb::testing::near(c.rows[i][3], c.rows[i][2] / (2.0 * M_PI), 1e-12)) << i;
  }
  const auto j = run_flexb({"modes", kSimilarity, "--sweep-length", "7", "--json"});
  ASSERT_EQ(j.status, 0) << j.err;
  EXPECT_EQ(count_of(j.out, "\"t\":"), 7U) << j.out;
  EXPECT_EQ(count_of(j.out, "\"frequencies_rad_s\":"), 7U) << j.out;
}

// @req R-CLI-15
// The sweep's bad inputs exit 2 naming the option: N < 2, --csv without --sweep-length,
// --sweep-length with --length, a scene without [time], --csv naming the scene itself.
TEST(ModesCommand, BadSweepIsBadInput) {
  const auto expect_bad = [](const std::vector<std::string>& args, const std::string& part) {
    std::vector<std::string> all{"modes"};
    all.insert(all.end(), args.begin(), args.end());
    const auto r = run_flexb(all);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, part)) << r.err;
  };
  expect_bad({kSimilarity, "--sweep-length", "1"}, "--sweep-length");
  expect_bad({kSimilarity, "--csv", "x.csv"}, "--csv");
  expect_bad({kSimilarity, "--sweep-length", "3", "--length", "1"}, "--length");
  const fs::path dir = flexb::testing::fresh_dir("ModesCommand", "bad-sweep");
  const fs::path no_time = dir / "no-time.toml";
  std::ofstream(no_time) << "[beam]\nrho_A = 0.018389\nEI = 0.098288\nelements = 10\n"
                            "[axial]\nprofile = \"polynomial\"\nL0 = 1.0\n";
  expect_bad({no_time.string(), "--sweep-length", "3"},
             "--sweep-length = 3; expected a scene with a [time] table");
  expect_bad({kSimilarity, "--sweep-length", "3", "--csv", kSimilarity}, "--csv");
}

// @req R-CLI-16
// 10 elements resolve modes 1-5 (i ≤ n/2): --modes 5 draws no warning, --modes 6 the resolution
// warning naming mode 6, the default (every mode, 20) names modes 6-20; modal ratios
// [0.3, 0.9] make mode 3 and above overdamped (ξ grows ∝ ω past mode 2, ω3/ω1 ≈ 17.5): the
// overdamped warning, also in a sweep. Each exits 0.
TEST(ModesCommand, WarnsAboutOverdampedAndUnresolvedModes) {
  const auto five = run_flexb({"modes", kSimilarity, "--modes", "5"});
  EXPECT_EQ(five.status, 0);
  EXPECT_EQ(five.err, "");
  const auto six = run_flexb({"modes", kSimilarity, "--modes", "6"});
  EXPECT_EQ(six.status, 0);
  EXPECT_TRUE(contains(six.err, "flexb modes: warning: mode 6 is above what the mesh of 10 "
                                "elements resolves"))
      << six.err;
  const auto all = run_flexb({"modes", kSimilarity});
  EXPECT_EQ(all.status, 0);
  EXPECT_TRUE(contains(all.err, "modes 6-20 are above what the mesh")) << all.err;
  const fs::path dir = flexb::testing::fresh_dir("ModesCommand", "damped");
  const fs::path damped = dir / "damped.toml";
  std::ofstream(damped) << flexb::testing::slurp(kSimilarity)
                        << "\n[damping]\nmodal_ratios = [0.3, 0.9]\n";
  const auto d = run_flexb({"modes", damped.string(), "--modes", "5"});
  EXPECT_EQ(d.status, 0) << d.err;
  EXPECT_TRUE(contains(d.err, "flexb modes: warning: modes 3-5 are overdamped")) << d.err;
  EXPECT_FALSE(contains(d.err, "resolves")) << d.err;
  const auto s = run_flexb({"modes", damped.string(), "--modes", "2", "--sweep-length", "3"});
  EXPECT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(s.err, "");  // ξ1 = 0.3, ξ2 = 0.9 at every L (refitted to modes 1, 2 at each L)
}

namespace {

/// The first inner array of the JSON array of arrays after the first "key": ([[a, b], …] →
/// a, b); empty when absent.
std::vector<double> first_row_of(const std::string& json, const std::string& key) {
  std::vector<double> out;
  std::size_t at = flexb::testing::json_value_at(json, key);
  if (at >= json.size() || json[at] != '[') {
    return out;
  }
  at = json.find('[', at + 1);
  const std::size_t end = json.find(']', at);
  if (at == std::string::npos || end == std::string::npos) {
    return out;
  }
  const std::string row = json.substr(at + 1, end - at - 1);
  for (std::size_t p = 0; p < row.size();) {
    char* next = nullptr;
    const double x = std::strtod(row.c_str() + p, &next);
    if (next == row.c_str() + p) {
      ++p;
      continue;
    }
    out.push_back(x);
    p = static_cast<std::size_t>(next - row.c_str());
  }
  return out;
}

}  // namespace

// @req R-CLI-19
// --length 1 --modes 3 --shapes on the 10-element cantilever: 3 × 11 rows (mode, beam, node)
// with the header documented; mode 1's tip row y = 1 exactly (the max-|y| scaling falls at a
// cantilever's tip) at X_m = 1 (10 element lengths of 0.1 m summed: 1e-15 m), the root rows y 0
// and slope 0 exactly (clamped DOFs); the omega column equals the JSON's frequency (the same
// solve, round-trip numbers) and mode 1's y in the JSON equal the CSV's (round-trip numbers).
// "wrote FILE" names the CSV (on standard error with --json).
TEST(ModesCommand, ShapesAreWrittenAsJsonAndCsv) {
  const fs::path dir = flexb::testing::fresh_dir("ModesCommand", "shapes");
  const fs::path csv = dir / "shapes.csv";
  const auto r = run_flexb({"modes", kSimilarity, "--length", "1", "--modes", "3", "--json",
                            "--shapes", csv.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "wrote " + csv.string())) << r.err;
  EXPECT_EQ(flexb::testing::json_string(r.out, "normalisation"), "max_abs_y") << r.out;
  EXPECT_EQ(flexb::testing::json_string(r.out, "name"), "beam") << r.out;
  const auto c = flexb::testing::read_csv(csv);
  const std::vector<std::string> header{"mode", "omega_rad_s", "beam", "node", "X_m", "y",
                                        "slope_per_m"};
  ASSERT_EQ(c.header, header);
  ASSERT_EQ(c.rows.size(), 33U);
  const std::vector<double>& tip = c.rows[10];
  EXPECT_EQ(tip[0], 1.0);
  EXPECT_EQ(tip[3], 10.0);
  EXPECT_TRUE(flexb::testing::near(tip[4], 1.0, 1e-15));
  EXPECT_EQ(tip[5], 1.0);
  EXPECT_EQ(tip[1], first_in_array(r.out, "frequencies_rad_s"));
  for (std::size_t k = 0; k < 3; ++k) {
    const std::vector<double>& root = c.rows[11 * k];
    EXPECT_EQ(root[0], static_cast<double>(k + 1));
    EXPECT_EQ(root[5], 0.0);
    EXPECT_EQ(root[6], 0.0);
  }
  const std::vector<double> y1 = first_row_of(r.out, "y");
  ASSERT_EQ(y1.size(), 11U) << r.out;
  for (std::size_t i = 0; i < 11; ++i) {
    EXPECT_EQ(y1[i], c.rows[i][5]) << i;
  }
  const auto text = run_flexb({"modes", kSimilarity, "--modes", "2", "--shapes", csv.string()});
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "wrote " + csv.string())) << text.out;
}

// @req R-CLI-19
// A simply-supported nested scene (4 left, 4 nested, 4 extruding elements: 13 beam nodes; the
// envelope's 5 nodes are nested ones): the JSON names both beams, the CSV has 18 rows per mode,
// and each envelope row's y equals the beam row's at the same node exactly (shared DOFs).
// --shapes with --sweep-length and --shapes naming the scene are bad input (exit 2).
TEST(ModesCommand, NestedShapesGiveBothBeams) {
  const fs::path dir = flexb::testing::fresh_dir("ModesCommand", "nested-shapes");
  const fs::path csv = dir / "shapes.csv";
  const std::string nested = kModesScenes + "ch4-nested-soft.toml";
  const auto r = run_flexb({"modes", nested, "--modes", "2", "--json", "--shapes", csv.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "\"name\": \"beam\"")) << r.out;
  EXPECT_TRUE(contains(r.out, "\"name\": \"envelope\"")) << r.out;
  const auto c = flexb::testing::read_csv(csv);
  ASSERT_EQ(c.rows.size(), 36U);
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t e = 13; e < 18; ++e) {
      const std::vector<double>& env = c.rows[18 * k + e];
      const auto node = static_cast<std::size_t>(env[3]);
      ASSERT_LT(node, 13U);
      EXPECT_EQ(env[5], c.rows[18 * k + node][5]) << "mode " << k + 1 << " node " << node;
      EXPECT_EQ(env[4], c.rows[18 * k + node][4]) << "mode " << k + 1 << " node " << node;
    }
  }
  const auto both = run_flexb({"modes", kSimilarity, "--sweep-length", "3", "--shapes",
                               csv.string()});
  EXPECT_EQ(both.status, 2) << both.err;
  EXPECT_TRUE(contains(both.err, "--shapes")) << both.err;
  const auto self = run_flexb({"modes", kSimilarity, "--shapes", kSimilarity});
  EXPECT_EQ(self.status, 2) << self.err;
  EXPECT_TRUE(contains(self.err, "--shapes")) << self.err;
}
