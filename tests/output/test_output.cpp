// Driver test of the output module (interfaces/output.md).
//
// Test plan: the atomic file is checked at each stage (before commit the target does not exist
// or keeps its old content; after commit it has the new one; an abandoned file leaves nothing);
// CSV and JSON against hand-written expected text, including every character that needs
// quoting or escaping, and doubles chosen so that a 15-digit format would not read back
// (0.1 + 0.2, 1/3, denormals, ±max); the progress line with an injected clock on both sides of
// its 1 s quiet period and 0.2 s redraw interval; each plot kind on a small CSV, checking
// that a PNG (its signature) appears.
#include "output/output.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
namespace out = flexb::out;

namespace {

const fs::path kDir = fs::path(FLEXB_BINARY_DIR) / "output-test";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t files_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) {
    ++n;
  }
  return n;
}

}  // namespace

// @req R-OUT-1
// Nothing appears under the target's name before commit; abandoning leaves no file at all;
// commit replaces an existing file.
TEST(AtomicFile, TargetAppearsOnlyOnCommit) {
  const fs::path dir = kDir / "atomic";
  fs::remove_all(dir);
  const fs::path target = dir / "sub" / "summary.json";
  {
    out::AtomicFile f(target);
    f.stream() << "{\"status\": \"running\"}";
    EXPECT_FALSE(fs::exists(target));
    EXPECT_TRUE(fs::exists(f.temporary()));
    EXPECT_EQ(f.temporary().parent_path(), target.parent_path());
    EXPECT_EQ(f.target(), target);
  }  // abandoned: an interrupted run
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(files_in(dir / "sub"), 0U) << "the temporary must be removed";
  {
    out::AtomicFile f(target);
    f.stream() << "first";
    f.commit();
  }
  EXPECT_EQ(slurp(target), "first");
  out::write_file_atomically(target, "second");
  EXPECT_EQ(slurp(target), "second");
  EXPECT_EQ(files_in(dir / "sub"), 1U);
}

// @req R-OUT-1
// A file that cannot be created is an OutputError naming it.
TEST(AtomicFile, UnwritableTargetIsAnError) {
  const fs::path dir = kDir / "unwritable";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path blocker = dir / "a-file";
  out::write_file_atomically(blocker, "x");
  EXPECT_TRUE(flexb::testing::throws_with<out::OutputError>(
      [&] { out::AtomicFile f(blocker / "deeper" / "inside.csv"); }, "a-file"));
  EXPECT_TRUE(flexb::testing::throws_with<out::OutputError>(
      [&] { out::AtomicFile f(blocker / "inside.csv"); }, "cannot create"));
  // A non-empty directory in the way of the rename.
  fs::create_directories(dir / "taken" / "x");
  EXPECT_TRUE(flexb::testing::throws_with<out::OutputError>(
      [&] { out::write_file_atomically(dir / "taken", "y"); }, "cannot rename"));
}

// @req R-OUT-7
// A reused directory: the named files and the temporary of a process that has exited go; the
// temporary of a running process (this test's parent), a directory of a named name and a file
// of the user's stay. The stale pid is a child that has exited and been reaped.
TEST(ClearOutputs, RemovesWhatAnEarlierRunLeftAndNothingElse) {
  const fs::path dir = kDir / "reused";
  fs::remove_all(dir);
  fs::create_directories(dir / "energy.png");  // a directory: not a file a command wrote
  for (const char* name : {"history.csv", "summary.json", "balances.png", "mine.txt"}) {
    out::write_file_atomically(dir / name, "old");
  }
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  const fs::path stale = dir / (".history.csv.tmp-" + std::to_string(child));
  const fs::path live = dir / (".history.csv.tmp-" + std::to_string(::getppid()));
  const fs::path odd = dir / ".history.csv.tmp-12x";
  for (const fs::path& p : {stale, live, odd}) {
    out::write_file_atomically(p, "partial");
  }
  const std::vector<fs::path> removed = out::clear_outputs(
      dir, {"history.csv", "summary.json", "history.png", "energy.png", "balances.png"});
  EXPECT_EQ(removed.size(), 4U);
  for (const char* gone : {"history.csv", "summary.json", "balances.png"}) {
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  }
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(odd));
  EXPECT_TRUE(fs::is_directory(dir / "energy.png"));
  EXPECT_EQ(slurp(dir / "mine.txt"), "old");
  EXPECT_TRUE(out::clear_outputs(dir / "absent", {"history.csv"}).empty());
}

// @req R-OUT-2
// Header and rows in RFC 4180 form, a non-finite number as an empty cell; each row reaches the stream when row() returns (nothing is
// held back, so memory does not grow with the number of rows).
TEST(CsvWriter, StreamsRowsWithQuoting) {
  std::ostringstream s;
  out::CsvWriter w(s, {"method", "t", "note"});
  EXPECT_EQ(s.str(), "method,t,note\n");
  w.row({"newmark", 0.1, "plain"});
  EXPECT_EQ(s.str(), "method,t,note\nnewmark,0.1,plain\n");
  w.row({"a,b", 1, "say \"hi\"\nbye"});
  EXPECT_EQ(s.str(), "method,t,note\nnewmark,0.1,plain\n\"a,b\",1,\"say \"\"hi\"\"\nbye\"\n");
  const std::string note = "m";
  w.row({note, std::int64_t{3}, std::nan("")});
  w.row({"x", INFINITY, -INFINITY});
  EXPECT_EQ(w.rows(), 4U);
  EXPECT_EQ(w.columns(), 3U);
  // No "nan" or "inf" in a file a user parses: a number not defined for the row is empty.
  EXPECT_NE(s.str().find("m,3,\nx,,\n"), std::string::npos) << s.str();
  EXPECT_EQ(s.str().find("nan"), std::string::npos) << s.str();
  EXPECT_EQ(s.str().find("inf"), std::string::npos) << s.str();
  EXPECT_THROW(w.row({1.0}), flexb::InvalidArgument);
  EXPECT_THROW(out::CsvWriter(s, {}), flexb::InvalidArgument);
}

namespace {
/// Marsaglia's xorshift64 (2003): random bit patterns, every exponent and sign of a double.
struct XorShift {
  std::uint64_t state;
  std::uint64_t operator()() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  }
};

/// The reference: std::to_chars's plain shortest form (libstdc++'s Ryu), which flexb wrote
/// before its own layout of Dragonbox's digits (src/output/shortest.cpp).
std::string to_chars_text(const double x) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return {buffer.data(), result.ptr};
}
}  // namespace

// @req R-OUT-2 NFR-OUT-1
// The rows formed in place (CsvCell::write_to, Dragonbox's digits in std::to_chars's layout)
// are byte for byte the text std::to_chars gives each finite value, joined by ",", and an empty
// cell for a non-finite one. 20 000 doubles: random bit patterns (every exponent, subnormals,
// both signs) and values of the history's kind (k·1e-4 s, L(t), integers, powers of ten), six
// to a row. Exact: both are the unique shortest round-trip digits in the same layout.
TEST(CsvWriter, BufferedRowsAreByteForByteTheFormattedValues) {
  XorShift next_bits{0x2545F4914F6CDD1DULL};
  std::ostringstream s;
  out::CsvWriter w(s, {"a", "b", "c", "d", "e", "f"});
  std::string expected = "a,b,c,d,e,f\n";
  for (int row = 0; row < 20000 / 6; ++row) {
    std::array<double, 6> v{};
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::uint64_t bits = next_bits();
      const double k = static_cast<double>(row * 6 + static_cast<int>(i));
      switch (i) {
        case 0: v[i] = k * 1e-4; break;
        case 1: v[i] = 0.525 - 0.1145 * k * 1e-4; break;
        case 2: v[i] = std::bit_cast<double>(bits); break;
        case 3: v[i] = std::pow(10.0, static_cast<double>(row % 40 - 20)); break;
        case 4: v[i] = static_cast<double>(static_cast<std::int64_t>(bits >> 20) - (1LL << 43)); break;
        default: v[i] = std::bit_cast<double>(bits >> (row % 3)); break;
      }
      expected += (i > 0 ? "," : "") + (std::isfinite(v[i]) ? to_chars_text(v[i]) : "");
    }
    w.row({v[0], v[1], v[2], v[3], v[4], v[5]});
    expected += "\n";
  }
  EXPECT_EQ(s.str(), expected);
}

// @req R-OUT-3 NFR-OUT-1
// format_double is std::to_chars's text for every kind of double: 100 000 random bit patterns,
// 100 000 values 10^u (u uniform in [−30, 30], both signs), the boundaries of each layout (the
// fixed form's 0.000ddd against the scientific one, integers that the fixed form pads with
// zeros, three-digit exponents) and the extremes. Exact: the same shortest digits, the same
// choice of form (the shorter, fixed on a tie).
TEST(FormatDouble, IsStdToCharsTextForEveryKindOfDouble) {
  XorShift next_bits{0x9E3779B97F4A7C15ULL};
  std::vector<double> xs{0.0, -0.0, 4.9406564584124654e-324, 2.2250738585072014e-308,
                         1.7976931348623157e308, 1e22, 1e23, 123456789012345678.0, 0.1, 0.3,
                         1e-5, 1e-4, 1.5e-4, 100000.0, 10000.0, 12345.0, 1234567.0,
                         9007199254740993.0, 1e100, 1e-100, 0.001, 0.0012345678901234567};
  for (int i = 0; i < 100000; ++i) {
    xs.push_back(std::bit_cast<double>(next_bits()));
    const double u = static_cast<double>(next_bits() >> 11) * 0x1p-53 * 60.0 - 30.0;
    xs.push_back((i % 2 == 0 ? 1.0 : -1.0) * std::pow(10.0, u));
  }
  int differ = 0;
  for (const double x : xs) {
    if (std::isfinite(x) && out::format_double(x) != to_chars_text(x) && ++differ <= 10) {
      ADD_FAILURE() << to_chars_text(x) << " written as " << out::format_double(x);
    }
  }
  EXPECT_EQ(differ, 0);
}

// @req R-OUT-3 NFR-OUT-1
// Every place of the decimal point and every count of digits: for n = 1 … 17 digits (random,
// the last not 0) and the point after k = −5 … 22 of them (0.000ddd, d.ddd with the point
// inside each 8-digit block of the digit writer, the integers, the padded integers that
// std::to_chars lays out itself, and the scientific forms on both sides), both signs, the text
// is std::to_chars's. Exact, as above. The digit writer itself (SSE2 lanes or pairs) was
// checked for every 8-digit block; this drives each layout over it.
TEST(FormatDouble, EveryPlaceOfThePointAndCountOfDigits) {
  XorShift next_bits{0xD1B54A32D192ED03ULL};
  int differ = 0;
  int checked = 0;
  for (int n = 1; n <= 17; ++n) {
    for (int k = -5; k <= 22; ++k) {
      for (int trial = 0; trial < 20; ++trial) {
        std::string digits;
        for (int i = 0; i < n; ++i) {  // the first and the last 1 … 9, the others 0 … 9
          const bool end = i == 0 || i == n - 1;
          const auto d = static_cast<int>(next_bits() % (end ? 9U : 10U)) + (end ? 1 : 0);
          digits += static_cast<char>('0' + d);
        }
        const std::string text = "0." + digits + "e" + std::to_string(k);  // 0.d1…dn × 10^k
        for (const double sign : {1.0, -1.0}) {
          const double x = sign * std::strtod(text.c_str(), nullptr);
          ++checked;
          if (out::format_double(x) != to_chars_text(x) && ++differ <= 10) {
            ADD_FAILURE() << text << ": " << to_chars_text(x) << " written as "
                          << out::format_double(x);
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 17 * 28 * 20 * 2);
  EXPECT_EQ(differ, 0);
}

// @req R-OUT-3
// Doubles are written in the shortest form that reads back exactly.
TEST(Json, DoublesRoundTrip) {
  const std::vector<double> values{0.1 + 0.2, 1.0 / 3.0, 4.9406564584124654e-324,
                                   -1.7976931348623157e308, 6.02214076e23, -0.0, 1e-300,
                                   123456789.0};
  for (const double x : values) {
    const std::string text = out::format_double(x);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
  }
  EXPECT_EQ(out::format_double(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(out::format_double(2.0), "2");
  EXPECT_EQ(out::format_double(std::nan("")), "nan");
  EXPECT_EQ(out::format_double(INFINITY), "inf");
  EXPECT_EQ(out::format_double(-INFINITY), "-inf");
}

// @req R-OUT-3
// A count keeps every digit: 10⁶ as a double has the shortest form "1e+06" (what summary.json's
// steps once read), as an integer "1000000"; 2⁶² (beyond 2⁵³, where a double would round it) is
// exact. Exact strings: no tolerance.
TEST(Json, CountsKeepEveryDigit) {
  out::Json doc;
  doc.set("i", 1000000).set("n", std::int64_t{1} << 62).set("z", std::size_t{1000000}).set(
      "x", 1e6);
  EXPECT_EQ(doc.dump(0),
            "{\"i\":1000000,\"n\":4611686018427387904,\"z\":1000000,\"x\":1e+06}");
  std::ostringstream s;
  out::CsvWriter w(s, {"steps", "rows"});
  w.row({std::int64_t{1000000}, 1000000});
  EXPECT_EQ(s.str(), "steps,rows\n1000000,1000000\n");
}

// @req R-OUT-3
// Strings are escaped (RFC 8259), objects keep insertion order, non-finite numbers are null.
TEST(Json, EscapesAndStructure) {
  EXPECT_EQ(out::json_quote("a\"b\\c\n\t\r\b\f\x01 \xc3\xa9"),
            "\"a\\\"b\\\\c\\n\\t\\r\\b\\f\\u0001 \xc3\xa9\"");
  out::Json doc;
  doc.set("status", "completed")
      .set("steps", std::size_t{12})
      .set("ok", true)
      .set("none", nullptr)
      .set("nan", std::nan(""))
      .set("n", std::int64_t{-3})
      .set("empty_list", out::Json::Array{})
      .set("empty_object", out::Json::Object{});
  const std::vector<double> xs{1.5, 2.0};
  doc.set("frequencies_rad_s", out::Json::numbers(xs));
  const std::vector<std::string> names{"axial-motion", "tip-mass"};
  doc.set("effects", out::Json::strings(names));
  EXPECT_EQ(doc.dump(0),
            "{\"status\":\"completed\",\"steps\":12,\"ok\":true,\"none\":null,\"nan\":null,"
            "\"n\":-3,\"empty_list\":[],\"empty_object\":{},\"frequencies_rad_s\":[1.5,2],"
            "\"effects\":[\"axial-motion\",\"tip-mass\"]}");
  out::Json list;
  list.push(1).push(false);
  EXPECT_EQ(list.dump(2), "[\n  1,\n  false\n]");
  out::Json nested;
  nested.set("a", std::move(list));
  EXPECT_EQ(nested.dump(1), "{\n \"a\": [\n  1,\n  false\n ]\n}");
  out::Json number = 1.0;
  EXPECT_THROW(number.set("k", 1), flexb::InvalidArgument);
  EXPECT_THROW(number.push(1), flexb::InvalidArgument);
}

// @req R-OUT-4
// Quiet for the first second, then at most one redraw per 0.2 s; a newline at the end; nothing
// at all when disabled (--quiet or not a terminal).
TEST(Progress, QuietThenThrottledThenFinished) {
  double now = 0.0;
  std::ostringstream err;
  {
    out::Progress p(true, err, [&] { return now; });
    now = 0.5;
    p.update(0.1, 1.0, 1e-3, 10);
    EXPECT_EQ(err.str(), "") << "a run shorter than a second prints nothing";
    now = 1.2;
    p.update(0.2, 1.1, 2e-3, 20);
    EXPECT_NE(err.str().find("t = 0.2 s  L = 1.1 m  dt = 0.002 s  steps = 20"), std::string::npos)
        << err.str();
    const std::size_t length = err.str().size();
    now = 1.3;
    p.update(0.3, 1.2, 2e-3, 30);
    EXPECT_EQ(err.str().size(), length) << "redrawn at most every 0.2 s";
    now = 1.5;
    p.update(0.4, 1.3, 2e-3, 40);
    EXPECT_GT(err.str().size(), length);
    EXPECT_TRUE(p.printed());
    p.finish();
    p.finish();
  }
  const std::string text = err.str();
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  std::ostringstream quiet;
  {
    out::Progress p(false, quiet);
    p.update(1.0, 1.0, 1.0, 1);
  }
  EXPECT_EQ(quiet.str(), "");
  (void)out::Progress::stderr_is_terminal();  // either answer is valid; it must not fail
}

// @req R-OUT-4
// With the span given, the line shows the percentage of the simulated span and an ETA: the
// elapsed wall time scaled by the fraction still to go (2 s for a quarter: 6 s more).
TEST(Progress, PercentageAndEta) {
  double now = 0.0;
  std::ostringstream err;
  out::Progress p(out::ProgressMode::terminal, err, [&] { return now; });
  p.set_span(1.0, 3.0);
  now = 2.0;
  p.update(1.5, 0.5, 1e-3, 100);
  EXPECT_NE(err.str().find("t = 1.5 s of 3 s (25.0 %)  L = 0.5 m  dt = 0.001 s  steps = 100"
                           "  ETA 6 s"),
            std::string::npos)
      << err.str();
  now = 4000.0;  // 4000 s × 0.05/0.95 = 210.5 s to go
  p.update(2.9, 0.5, 1e-3, 200);
  EXPECT_NE(err.str().find("(95.0 %)"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("ETA 3.5 min"), std::string::npos) << err.str();
  EXPECT_THROW(p.set_span(1.0, 1.0), flexb::InvalidArgument);
}

// @req R-OUT-4
// When standard error is not a terminal (a log file): one plain line, ended by a newline and
// without carriage return, every 10 s, none before; finish() adds nothing. Off draws nothing.
TEST(Progress, PlainLineEveryTenSecondsWhenNotATerminal) {
  double now = 0.0;
  std::ostringstream err;
  {
    out::Progress p(out::ProgressMode::plain, err, [&] { return now; });
    now = 5.0;
    p.update(0.1, 1.0, 1e-3, 10);
    EXPECT_EQ(err.str(), "") << "nothing in the first 10 s";
    now = 10.5;
    p.update(0.2, 1.0, 1e-3, 20);
    EXPECT_EQ(err.str(), "t = 0.2 s  L = 1 m  dt = 0.001 s  steps = 20\n");
    now = 15.0;
    p.update(0.3, 1.0, 1e-3, 30);
    now = 20.6;
    p.update("run 4 of 9");
    p.finish();
  }
  EXPECT_EQ(err.str(), "t = 0.2 s  L = 1 m  dt = 0.001 s  steps = 20\nrun 4 of 9\n");
  EXPECT_EQ(out::Progress::mode_for(true), out::ProgressMode::off);
  EXPECT_NE(out::Progress::mode_for(false), out::ProgressMode::off);
}

// @req R-OUT-4
// The free-text form (a study of many runs) obeys the same rules: nothing in the first second,
// the text after it, at most one redraw per 0.2 s.
TEST(Progress, FreeTextSameThrottling) {
  double now = 0.0;
  std::ostringstream err;
  {
    out::Progress p(true, err, [&] { return now; });
    now = 0.9;
    p.update("run 1 of 10");
    EXPECT_EQ(err.str(), "");
    now = 1.1;
    p.update("run 2 of 10");
    EXPECT_NE(err.str().find("\rrun 2 of 10"), std::string::npos) << err.str();
    now = 1.2;
    p.update("run 3 of 10");
    EXPECT_EQ(err.str().find("run 3"), std::string::npos) << "redrawn at most every 0.2 s";
  }
  EXPECT_EQ(err.str().back(), '\n');
}

// @req R-OUT-5
// Every plot kind draws a PNG from a small CSV; bad data is a returned failure, not a throw.
TEST(Plot, EveryKindDrawsAPng) {
  const fs::path dir = kDir / "plots";
  fs::create_directories(dir);
  const auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  write(dir / "history.csv", "t,L,tip_y,energy,dt\n0,1,0.01,1e-3,1e-4\n0.5,1.1,-0.005,9e-4,1e-4\n"
                             "1,1.2,0.002,8e-4,1e-4\n");
  write(dir / "loci.csv", "U,re_1,im_1,re_2,im_2\n0,0,8,0,50\n1,0,7,0,49\n2,0.1,0,-0.1,0\n");
  write(dir / "wp.csv",
        "method,elements,tolerance,steps,cpu_seconds,error\n"
        "newmark-adaptive,4,1e-4,100,0.01,1e-3\nnewmark-adaptive,4,1e-5,300,0.03,1e-4\n"
        "newmark-constant,4,0,1000,0.1,1e-4\nnewmark-constant,4,0,3000,0.3,1e-5\n");
  write(dir / "checks.csv",
        "id,verdict,published,computed,tolerance,error_over_tolerance\n"
        "T5.1/U1,pass,4.0102,4.0103,0.001,0.1\nT5.4/U5,known disagreement,29.57,29.45,0.01,12\n");
  const std::vector<std::pair<out::PlotKind, std::string>> kinds{
      {out::PlotKind::history, "history.csv"},
      {out::PlotKind::energy, "history.csv"},
      {out::PlotKind::loci, "loci.csv"},
      {out::PlotKind::work_precision, "wp.csv"},
      {out::PlotKind::checks, "checks.csv"}};
  std::vector<out::PlotJob> jobs;
  for (const auto& [kind, csv] : kinds) {
    jobs.push_back({kind, dir / csv, dir / (std::string(out::to_string(kind)) + ".png")});
    fs::remove(jobs.back().png);
  }
  const out::PlotResult r = out::plot(jobs);  // one Python start-up for all five
  EXPECT_TRUE(r.ok) << r.message;
  for (const auto& job : jobs) {
    ASSERT_TRUE(fs::exists(job.png)) << job.png;
    EXPECT_EQ(slurp(job.png).substr(1, 3), "PNG");
  }
  EXPECT_THROW((void)out::plot(std::span<const out::PlotJob>{}), flexb::InvalidArgument);
  write(dir / "bad.csv", "x,y\n1,2\n");
  const out::PlotResult bad = out::plot(out::PlotKind::history, dir / "bad.csv", dir / "bad.png");
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("column 't' missing"), std::string::npos) << bad.message;
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

namespace {

/// The number of images in a GIF (its image descriptors, 0x2C, walked block by block: the
/// header, the logical screen and its colour table, then extensions and images to the trailer);
/// -1 when the bytes are not a well-formed GIF.
int gif_frames(const std::string& gif) {
  if (gif.size() < 13 || (gif.compare(0, 6, "GIF89a") != 0 && gif.compare(0, 6, "GIF87a") != 0)) {
    return -1;
  }
  const auto byte = [&](const std::size_t i) { return static_cast<unsigned char>(gif[i]); };
  const auto table = [&](const unsigned char flags) {
    return (flags & 0x80U) != 0 ? std::size_t{3} << ((flags & 0x07U) + 1U) : std::size_t{0};
  };
  const auto skip_blocks = [&](std::size_t at) {  // data sub-blocks up to the terminator
    while (at < gif.size() && byte(at) != 0) {
      at += byte(at) + std::size_t{1};
    }
    return at + 1;
  };
  std::size_t at = 13 + table(byte(10));
  int frames = 0;
  while (at < gif.size()) {
    const unsigned char kind = byte(at);
    if (kind == 0x3B) {
      return frames;
    }
    if (kind == 0x21 && at + 2 < gif.size()) {
      at = skip_blocks(at + 2);
    } else if (kind == 0x2C && at + 10 < gif.size()) {
      ++frames;
      at = skip_blocks(at + 10 + table(byte(at + 9)) + 1);  // + the LZW minimum code size
    } else {
      return -1;
    }
  }
  return -1;
}

/// A field.csv of `frames` instants of a 4-element beam (the columns flexb run --field writes).
void write_field(const fs::path& p, const int frames) {
  std::ofstream f(p);
  f << "t,node,X,y,slope\n";
  for (int k = 0; k < frames; ++k) {
    const double t = 0.01 * k;
    const double amplitude = 0.01 * std::cos(30.0 * t);
    for (int i = 0; i <= 4; ++i) {
      const double X = 0.25 * i;
      f << t << "," << i << "," << X << "," << amplitude * X * X << "," << 2 * amplitude * X
        << "\n";
    }
  }
}

}  // namespace

// @req R-OUT-9
// snapshots and animation from a small field CSV (4 instants: the snapshots and the GIF have
// every one): the PNG signature and title chunk, the GIF signature and 4 images (walked block by block: a GIF that stops after one frame or is truncated fails);
// an animation target not ending in .gif is a failure naming .gif and writes nothing.
TEST(Plot, SnapshotsAndAnimationOfTheField) {
  const fs::path dir = kDir / "field-plots";
  fs::create_directories(dir);
  write_field(dir / "field.csv", 4);
  for (const char* name : {"snapshots.png", "animation.gif"}) {
    fs::remove(dir / name);
  }
  const std::vector<out::PlotJob> jobs{
      {out::PlotKind::snapshots, dir / "field.csv", dir / "snapshots.png"},
      {out::PlotKind::animation, dir / "field.csv", dir / "animation.gif"}};
  out::PlotLabels labels;
  labels.title = "A field of four instants";
  const out::PlotResult r = out::plot(jobs, labels);
  ASSERT_TRUE(r.ok) << r.message;
  const std::string png = slurp(dir / "snapshots.png");
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(png.find("A field of four instants"), std::string::npos);
  EXPECT_NE(png.find("deflection y [m]"), std::string::npos) << "the axis label with its unit";
  EXPECT_EQ(gif_frames(slurp(dir / "animation.gif")), 4);
  EXPECT_EQ(gif_frames(png), -1) << "the walker refuses what is not a GIF";
  const out::PlotResult bad =
      out::plot(out::PlotKind::animation, dir / "field.csv", dir / "animation.png");
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find(".gif"), std::string::npos) << bad.message;
  EXPECT_FALSE(fs::exists(dir / "animation.png"));
}

// @req R-OUT-9
// A Python whose matplotlib (or Pillow, which matplotlib's images need) cannot be imported — a
// stand-in package that raises ImportError, first on PYTHONPATH — gives a failure whose message
// names the Debian package to install, and no file.
TEST(Plot, MissingMatplotlibIsAClearMessage) {
  const fs::path dir = kDir / "no-matplotlib";
  fs::create_directories(dir);
  write_field(dir / "field.csv", 2);
  for (const auto& [package, name] : {std::pair{"matplotlib", "python3-matplotlib"},
                                      std::pair{"PIL", "python3-pil"}}) {
    const fs::path fake = dir / package;
    fs::create_directories(fake / package);
    std::ofstream(fake / package / "__init__.py") << "raise ImportError('a stand-in')\n";
    // The child inherits the environment: the stand-in shadows the installed package.
    ASSERT_EQ(::setenv("PYTHONPATH", fake.c_str(), 1), 0);  // NOLINT(concurrency-mt-unsafe): one thread
    const out::PlotResult r =
        out::plot(out::PlotKind::snapshots, dir / "field.csv", dir / "snapshots.png");
    ASSERT_EQ(::unsetenv("PYTHONPATH"), 0);  // NOLINT(concurrency-mt-unsafe): one thread
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find(name), std::string::npos) << package << ": " << r.message;
    EXPECT_FALSE(fs::exists(dir / "snapshots.png"));
  }
}
