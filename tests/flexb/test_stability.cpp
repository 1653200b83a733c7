// Tests of `flexb stability` (requirements/functional/command.md R-STAB-16, stability.md R-STAB-*).
//
// Test plan: the real binary runs the shipped Chapter 5 scenes with few elements (2-element
// beam, 4-element pipe: a second each even in the instrumented builds); the JSON's critical
// values are compared with the published table entries (within one unit of the last printed
// digit, as the verification catalogue does for the same tables), the loci CSV and its plot are
// checked for shape, retraction is checked against extrusion (Sec. 5.3.1), and bad input is
// refused with exit status 2.
#include "flexb_runner.hpp"
#include "flexb_test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using flexb::testing::contains;
using flexb::testing::kScenes;
using flexb::testing::png_text;
using flexb::testing::run_flexb;

namespace {

struct Event {
  std::string label;
  double U = 0.0;
  std::string type;
  double re = 0.0;  // real part of the eigenvalue at the event
  std::string after;  // phase portrait of the mode just above U
};

/// The "critical" list of the command's JSON, read by position (the JSON the output module
/// writes: "label", "U", "type", "eigenvalue" in this order for each event).
std::vector<Event> critical_events(const std::string& json) {
  std::vector<Event> events;
  const std::size_t begin = json.find("\"critical\"");
  const std::size_t end = json.find("\"static_critical\"");
  if (begin == std::string::npos || end == std::string::npos) {
    return events;
  }
  std::size_t at = begin;
  while (true) {
    at = json.find("\"label\": \"", at);
    if (at == std::string::npos || at > end) {
      break;
    }
    Event e;
    at += 10;
    e.label = json.substr(at, json.find('"', at) - at);
    // The thesis's label: a repeated event's name carries primes (U1,2′), the tables match
    // by label and occurrence.
    for (std::size_t p = e.label.find("\u2032"); p != std::string::npos; p = e.label.find("\u2032")) {
      e.label.erase(p, 3);
    }
    const std::size_t u = json.find("\"U\": ", at) + 5;
    e.U = std::strtod(json.c_str() + u, nullptr);
    const std::size_t t = json.find("\"type\": \"", at) + 9;
    e.type = json.substr(t, json.find('"', t) - t);
    const std::size_t ev = json.find('[', json.find("\"eigenvalue\"", at)) + 1;
    e.re = std::strtod(json.c_str() + ev, nullptr);  // strtod skips the pretty-printer's blanks
    const std::size_t af = json.find("\"after\": \"", at) + 10;
    e.after = json.substr(af, json.find('"', af) - af);
    events.push_back(e);
  }
  return events;
}

/// The first event of that label and type. For "coalescence" the tables' U_i,j is the one
/// after which the pair is complex (flutter onset in extrusion); "split" asks for the one after
/// which it is real (a complex pair turning into two real eigenvalues, U ≈ 3.51 of Sec. 5.2.1).
const Event* find(const std::vector<Event>& events, const std::string& label,
                  const std::string& type) {
  const bool split = type == "split";
  for (const Event& e : events) {
    const bool complex_after = e.after.find("focus") != std::string::npos || e.after == "centre";
    const bool kind = type == "coalescence" || split
                          ? e.type == "coalescence" && complex_after != split
                          : e.type == type;
    if (e.label == label && kind) {
      return &e;
    }
  }
  return nullptr;
}

/// A copy of a shipped scene with one line replaced (the first line starting with `key`).
fs::path edited_scene(const std::string& shipped, const std::string& key,
                      const std::string& replacement, const std::string& name) {
  std::ifstream in(kScenes / shipped);
  std::stringstream s;
  std::string line;
  bool replaced = false;
  while (std::getline(in, line)) {
    if (!replaced && line.rfind(key, 0) == 0) {
      s << replacement << "\n";
      replaced = true;
    } else {
      s << line << "\n";
    }
  }
  const fs::path dir = fs::path(FLEXB_BINARY_DIR) / "stability-scenes";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << s.str();
  return p;
}

// One unit of the last printed digit of Table 5.1/5.11 (two decimals), as the catalogue.
constexpr double kTableDigit = 0.01;

}  // namespace

// @req R-STAB-16 R-STAB-8
// Table 5.1, ten elements (the fit criterion of R-STAB-16): the command's JSON lists every
// published critical value in ascending U with its type, each within one unit of its last
// printed digit.
TEST(FlexbStability, Table5_1TenElementsAsJson) {
  const auto r = run_flexb({"stability", (kScenes / "ch5-table5.1-n10.toml").string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "\"status\": \"completed\"")) << r.out;
  EXPECT_TRUE(contains(r.out, "\"modes_tracked\": 3")) << r.out;
  const std::vector<Event> events = critical_events(r.out);
  ASSERT_FALSE(events.empty()) << r.out;
  for (std::size_t i = 1; i < events.size(); ++i) {
    EXPECT_LE(events[i - 1].U, events[i].U) << "critical values in ascending U";
  }
  const struct {
    const char* label;
    const char* type;
    double published;
  } rows[] = {{"U1", "divergence", 4.01},   {"U2", "divergence", 10.28},
              {"U1,2", "coalescence", 10.47}, {"U3", "divergence", 16.58},
              {"U4", "divergence", 23.00},  {"U3,4", "coalescence", 23.23},
              {"U5", "divergence", 29.45},  {"U6", "divergence", 35.74},
              {"U5,6", "coalescence", 35.97}};
  for (const auto& row : rows) {
    const Event* e = find(events, row.label, row.type);
    ASSERT_NE(e, nullptr) << row.label << " " << row.type << " missing:\n" << r.out;
    EXPECT_NEAR(e->U, row.published, kTableDigit) << row.label;
  }
  // At a divergence the eigenvalue is zero (U root-found to 1e-12 relative).
  EXPECT_NEAR(find(events, "U1", "divergence")->re, 0.0, 1e-6);
}

// @req R-STAB-16 R-STAB-13
// Retraction (Sec. 5.3.1): the same critical |U| as extrusion, the eigenvalues mirrored
// (λ → −λ maps the frozen retraction system onto the extrusion one when L̈ = 0), so a
// coalescence's double real eigenvalue changes sign. Root-found on both sides: 1e-8 relative.
TEST(FlexbStability, RetractionMirrorsExtrusion) {
  const fs::path retraction = edited_scene("ch5-table5.1-n2.toml", "direction",
                                           "direction = \"retraction\"", "n2-retraction.toml");
  const auto e = run_flexb({"stability", (kScenes / "ch5-table5.1-n2.toml").string(), "--json"});
  const auto r = run_flexb({"stability", retraction.string(), "--json"});
  ASSERT_EQ(e.status, 0) << e.err;
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "\"direction\": \"retraction\"")) << r.out;
  const std::vector<Event> ext = critical_events(e.out);
  const std::vector<Event> ret = critical_events(r.out);
  for (const char* label : {"U1", "U2", "U3"}) {
    const Event* a = find(ext, label, "divergence");
    const Event* b = find(ret, label, "divergence");
    ASSERT_NE(a, nullptr) << label;
    ASSERT_NE(b, nullptr) << label;
    EXPECT_NEAR(a->U, b->U, 1e-8 * a->U) << label;
  }
  // Extrusion: U1,2 ≈ 3.51 splits the first pair into two real eigenvalues (stable node) and
  // U1,2 = 10.56 merges two positive real ones (flutter). Retraction mirrors the spectrum, so the
  // events come at the same U with the double real eigenvalue of opposite sign; compare them in
  // order of U.
  std::vector<const Event*> a;
  std::vector<const Event*> b;
  for (const Event& ev : ext) {
    if (ev.label == "U1,2") {
      a.push_back(&ev);
    }
  }
  for (const Event& ev : ret) {
    if (ev.label == "U1,2") {
      b.push_back(&ev);
    }
  }
  ASSERT_GE(a.size(), 2U) << e.out;  // two elements: also 15.82 and 31.78 (no table entry)
  ASSERT_EQ(a.size(), b.size()) << r.out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i]->U, b[i]->U, 1e-8 * a[i]->U);
    EXPECT_NEAR(a[i]->re, -b[i]->re, 1e-6 * std::abs(a[i]->re));
  }
  EXPECT_LT(a[0]->re, 0.0) << "extrusion: the double real eigenvalue at U ≈ 3.51 is negative";
  EXPECT_GT(a[1]->re, 0.0) << "extrusion: the double real eigenvalue at U1,2 = 10.56 is positive (Table 5.1)";
}

// @req R-STAB-16 R-PIPE-1
// Pipe scene, Table 5.11 (pinned–pinned, β = 0.1, four elements: U1 = 3.14, U2 = 6.31,
// U1,2 = 6.42), labelled by mode; the loci CSV has U then re_j, im_j per eigenvalue and the
// plot beside it is a PNG.
TEST(FlexbStability, PipeLociAndPlot) {
  const fs::path scene = edited_scene("ch5-table5.11-n10.toml", "elements", "elements = 4",
                                      "pipe-n4.toml");
  const fs::path dir = fs::path(FLEXB_BINARY_DIR) / "stability-out";
  fs::remove_all(dir);
  const fs::path loci = dir / "loci.csv";
  const auto r = run_flexb({"stability", scene.string(), "--json", "--quiet", "--loci",
                            loci.string(), "--plot"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "\"family\": \"pipe\"")) << r.out;
  const std::vector<Event> events = critical_events(r.out);
  const Event* u1 = find(events, "U1", "divergence");
  const Event* u2 = find(events, "U2", "divergence");
  const Event* u12 = find(events, "U1,2", "coalescence");
  ASSERT_NE(u1, nullptr) << r.out;
  ASSERT_NE(u2, nullptr) << r.out;
  ASSERT_NE(u12, nullptr) << r.out;
  EXPECT_NEAR(u1->U, 3.14, kTableDigit);
  EXPECT_NEAR(u2->U, 6.31, kTableDigit);
  EXPECT_NEAR(u12->U, 6.42, kTableDigit);

  std::ifstream in(loci);
  std::string header;
  ASSERT_TRUE(std::getline(in, header)) << "no loci file";
  // Four pipe elements pinned at both ends: 8 free DOFs, 16 eigenvalues.
  EXPECT_EQ(header.rfind("U,re_1,im_1,re_2,im_2,", 0), 0U) << header;
  EXPECT_TRUE(contains(header, ",re_16,im_16")) << header;
  EXPECT_FALSE(contains(header, "re_17")) << header;
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    ++rows;
  }
  EXPECT_GT(rows, 10) << "a sweep of U from 0 to 7 with steps of at most 0.25";
  std::ifstream png(dir / "loci.png", std::ios::binary);
  std::string magic(8, '\0');
  png.read(magic.data(), 8);
  EXPECT_EQ(magic, std::string("\x89PNG\r\n\x1a\n", 8)) << r.err;
  for (const auto& f : fs::directory_iterator(dir)) {
    EXPECT_NE(f.path().filename().string().front(), '.') << "temporary left: " << f.path();
  }
}

// @req R-STAB-16
// Without --json: a table with one line per critical value and the static (Euler) values.
TEST(FlexbStability, TextTable) {
  const auto r = run_flexb({"stability", (kScenes / "ch5-table5.1-n2.toml").string(), "--modes",
                            "1"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "real-axis coalescences among eigenvalues 1-2 (--modes 1;"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "Hopf crossings and imaginary-axis collisions searched among all"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "U1 ")) << r.out;
  EXPECT_TRUE(contains(r.out, "static (Euler) values, K_eq singular: 4.0")) << r.out;
}

// @req R-STAB-20 R-CLI-17
// The loci plot marks each critical value with its label as the JSON names it, at its U; its
// axes carry their units (U non-dimensional, (5.12); the eigenvalues in 1/s) and its title is
// the scene's (all read back from the PNG's text chunks, which tools/plot.py fills from what it
// drew). With --json the files written are named on standard error, the JSON alone on standard
// output; without --json on standard output. Plain --plot without --loci draws loci.png in
// the working directory.
TEST(FlexbStability, LociPlotMarksTheCriticalValuesWithUnitsAndTitle) {
  const fs::path dir = fs::path(FLEXB_BINARY_DIR) / "stability-marks";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = kScenes / "ch5-table5.1-n2.toml";
  const fs::path loci = dir / "loci.csv";
  const auto r = run_flexb({"stability", scene.string(), "--json", "--loci", loci.string(),
                            "--plot"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
  EXPECT_TRUE(contains(r.err, "wrote " + (dir / "loci.png").string() + "\n")) << r.err;
  EXPECT_TRUE(contains(r.err, "wrote " + loci.string() + "\n")) << r.err;
  const fs::path png = dir / "loci.png";
  const std::string marks = png_text(png, "flexb-marks");
  int marked = 0;
  for (std::size_t at = r.out.find("\"label\": \""); at != std::string::npos;
       at = r.out.find("\"label\": \"", at + 1)) {
    const std::size_t b = at + 10;
    const std::string label = r.out.substr(b, r.out.find('"', b) - b);  // with its primes
    const std::size_t u = r.out.find("\"U\": ", b) + 5;
    const std::size_t t = r.out.find("\"type\": \"", b) + 9;
    std::ostringstream U;
    U.precision(6);  // as tools/plot.py records it (%.6g)
    U << std::strtod(r.out.c_str() + u, nullptr);
    const std::string type = r.out.substr(t, r.out.find('"', t) - t);
    EXPECT_TRUE(contains(marks, label + " U=" + U.str() + " " + type)) << label << ": " << marks;
    ++marked;
  }
  EXPECT_GE(marked, 2) << r.out;
  const std::string axes = png_text(png, "flexb-axes");
  EXPECT_TRUE(contains(axes, "U = v·L·√(ρA/EI) (–, Eq. 5.12)")) << axes;
  EXPECT_TRUE(contains(axes, "Re(eigenvalue) [1/s]")) << axes;
  EXPECT_TRUE(contains(axes, "Im(eigenvalue) [1/s]")) << axes;
  EXPECT_EQ(png_text(png, "Title"),
            "Sec. 5.2.1, Table 5.1: constant-velocity extrusion, 2 elements");
  for (const auto& f : fs::directory_iterator(dir)) {
    EXPECT_NE(f.path().filename().string().front(), '.') << "temporary left: " << f.path();
    EXPECT_FALSE(contains(f.path().filename().string(), "plot-")) << "scratch left: " << f.path();
  }
  const auto text = run_flexb({"stability", scene.string(), "--plot", "--quiet"}, dir);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "\nwrote loci.png\n")) << text.out;
  EXPECT_TRUE(fs::exists(dir / "loci.png"));
}

// @req R-STAB-16 R-CLI-2
// Bad input: a scene without [stability], a zero step: exit status 2 and a message saying what
// was expected.
TEST(FlexbStability, BadInputExitsTwo) {
  {
    const auto r = run_flexb({"stability", (kScenes / "ch4-yuh-young-tc1.toml").string()});
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(contains(r.err, "[stability]")) << r.err;
  }
  {
    const auto r = run_flexb({"stability", (kScenes / "ch5-table5.1-n2.toml").string(), "--step",
                              "0"});
    EXPECT_EQ(r.status, 2);
  }
}

// @req R-STAB-19 R-STAB-16
// Stability in physical terms: a scene made for `run` (smooth-ramp profile, damping) is swept
// frozen at frozen_L; each critical value carries its axial speed |L̇| = U √(EI/ρA)/L in m/s
// (the JSON's own factor, to round-off of one product); repeated events are numbered (U1,2,
// U1,2′), so every name is unique.
TEST(FlexbStability, PhysicalSpeedUniqueNamesAnyProfile) {
  const auto r =
      run_flexb({"stability", (kScenes / "example-damped-extrusion.toml").string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::size_t f = r.out.find("\"speed_m_s_per_U\": ");
  ASSERT_NE(f, std::string::npos) << r.out;
  const double per_U = std::strtod(r.out.c_str() + f + 19, nullptr);
  EXPECT_GT(per_U, 0.0);
  const std::size_t u = r.out.find("\"U\": ", r.out.find("\"critical\""));
  const std::size_t v = r.out.find("\"speed_m_s\": ", u);
  ASSERT_NE(v, std::string::npos) << r.out;
  const double U = std::strtod(r.out.c_str() + u + 5, nullptr);
  const double speed = std::strtod(r.out.c_str() + v + 13, nullptr);
  EXPECT_NEAR(speed, U * per_U, 1e-12 * speed);
  std::vector<std::string> names;
  for (std::size_t at = r.out.find("\"label\": \""); at != std::string::npos;
       at = r.out.find("\"label\": \"", at + 1)) {
    const std::size_t b = at + 10;
    names.push_back(r.out.substr(b, r.out.find('"', b) - b));
  }
  ASSERT_GE(names.size(), 4U) << r.out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      EXPECT_NE(names[i], names[k]) << r.out;
    }
  }
  EXPECT_TRUE(contains(r.out, "\"label\": \"U1,2\u2032\"")) << r.out;
}

// @req R-STAB-21 R-STAB-16
// --richardson on the 2-element beam of Table 5.1 swept to U = 4.5 (sweeps of 2, 4, 8 elements,
// a second under the sanitizers): the JSON's "richardson" names the meshes, the order 2 and the
// error bar's formula; U1's entry holds U on the three meshes, and its extrapolated value is
// U_8 + (U_8 − U_4)/3 and its error |R(4,8) − R(2,4)| (to the 17 digits the JSON writes, 1e-12
// relative); the CSV carries the same numbers, and the text table has the section.
TEST(FlexbStability, RichardsonExtrapolatesWithAnErrorBar) {
  const fs::path dir = flexb::testing::fresh_dir("FlexbStability", "richardson");
  const fs::path scene = dir / "n2.toml";
  {
    std::ofstream(scene) << flexb::testing::set_key(
        flexb::testing::shipped_scene("ch5-table5.1-n2.toml"), "U_max", "4.5");
  }
  const fs::path csv = dir / "richardson.csv";
  const auto r = run_flexb({"stability", scene.string(), "--json", "--richardson-csv",
                            csv.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::size_t x = r.out.find(R"("richardson")");
  ASSERT_NE(x, std::string::npos) << r.out;
  const std::string rich = r.out.substr(x);
  EXPECT_TRUE(contains(rich, R"("order": 2)")) << rich;
  EXPECT_TRUE(contains(rich, R"("error_bar": "|R(4,8) - R(2,4)|")")) << rich;
  const std::size_t u1 = rich.find(R"("label": "U1")");
  ASSERT_NE(u1, std::string::npos) << rich;
  const std::string entry = rich.substr(u1);
  EXPECT_EQ(flexb::testing::json_string(entry, "found_on"), "all");
  const std::size_t at = flexb::testing::json_value_at(entry, "U");
  std::array<double, 3> U{};
  char* end = nullptr;
  const char* p = entry.c_str() + at + 1;  // after '['
  for (double& u : U) {
    u = std::strtod(p, &end);
    p = end + 1;  // past the comma
  }
  const double R48 = U[2] + (U[2] - U[1]) / 3.0;
  const double R24 = U[1] + (U[1] - U[0]) / 3.0;
  EXPECT_NEAR(flexb::testing::json_number(entry, "extrapolated"), R48, 1e-12 * R48);
  EXPECT_NEAR(flexb::testing::json_number(entry, "error"), std::abs(R48 - R24), 1e-9);
  EXPECT_NEAR(U[0], 4.0799, 1e-4);  // the 2-element U1 of Table 5.1 (4.08), to its 4 digits
  const flexb::testing::Csv c = flexb::testing::read_csv(csv);
  ASSERT_FALSE(c.rows.empty());
  bool found = false;
  for (const auto& row : c.rows) {
    if (std::abs(row[c.col("U_4n")] - U[2]) <= 1e-12 * U[2]) {
      found = true;
      EXPECT_NEAR(row[c.col("extrapolated")], R48, 1e-12 * R48);
    }
  }
  EXPECT_TRUE(found) << "U1 not in " << csv;
  const auto t = run_flexb({"stability", scene.string(), "--richardson"});
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_TRUE(contains(t.out, "Richardson extrapolation over 2, 4, 8 elements (order 2")) << t.out;
  EXPECT_TRUE(contains(t.out, "\nU1        divergence ")) << t.out;
}
