// Test support for the flexb command, the one header of tests/flexb:
//  * run_flexb: runs the real binary (FLEXB_EXE) as a subprocess and captures its exit status,
//    standard output and standard error (through files: start_process of
//    tests/support/spawn_process.hpp); gcov records the subprocess's coverage (same build tree);
//  * fresh_dir, TestDirs, kScenes, shipped_scene, set_key, replace_all, cut_from: a test's own
//    directory and edited copies of the shipped scenes;
//  * read_csv, split, json_number, json_string, contains: reading what the command wrote.
// Plain string search throughout (no std::regex: GCC 12's <regex> raises a false
// -Wmaybe-uninitialized inside libstdc++'s regex automaton in the -O1 builds).
#pragma once

#include "spawn_process.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace flexb::testing {

struct FlexbRun {
  int status = -1;  ///< exit status; -1 when the process did not exit normally (a crash)
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `flexb args...` with the working directory cwd (the test's own when empty).
inline FlexbRun run_flexb(const std::vector<std::string>& args,
                          const std::filesystem::path& cwd = {}) {
  static int counter = 0;
  const std::filesystem::path dir = std::filesystem::path(FLEXB_BINARY_DIR) / "flexb-runs";
  std::filesystem::create_directories(dir);
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const std::filesystem::path out = dir / ("out-" + tag);
  const std::filesystem::path err = dir / ("err-" + tag);
  std::vector<std::string> argv{FLEXB_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = start_process(argv, out, err, cwd);
  FlexbRun r;
  if (pid < 0) {
    r.err = "cannot start " + argv[0];
    return r;
  }
  r.status = exit_status(pid);
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// Whether text contains part.
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// A fresh (emptied) directory FLEXB_BINARY_DIR/suite/name for one test.
inline std::filesystem::path fresh_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(FLEXB_BINARY_DIR) / suite / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The fresh directories of one test program: test_dir(name) is fresh_dir(suite, name), e.g.
/// `const TestDirs test_dir{"test_run"};` at the top of a test file.
class TestDirs {
 public:
  explicit TestDirs(std::string suite) : suite_(std::move(suite)) {}
  [[nodiscard]] std::filesystem::path operator()(const std::string& name) const {
    return fresh_dir(suite_, name);
  }

 private:
  std::string suite_;
};

/// The shipped scenes, FLEXB_SOURCE_DIR/scenes.
/// The text of the PNG text chunk "keyword" as matplotlib writes it (tEXt when the text is
/// Latin-1, else iTXt uncompressed), or "(absent)".
inline std::string png_text(const std::filesystem::path& png, const std::string& keyword) {
  std::ifstream in(png, std::ios::binary);
  std::stringstream all;
  all << in.rdbuf();
  const std::string data = all.str();
  for (const auto& [type, header] : {std::pair<std::string, std::size_t>{"tEXt", 1},
                                     std::pair<std::string, std::size_t>{"iTXt", 5}}) {
    // length (4 bytes, big-endian), type, keyword, NUL (iTXt: flag, method, two NULs), text.
    const std::size_t at = data.find(type + keyword + std::string(1, '\0'));
    if (at == std::string::npos || at < 4) {
      continue;
    }
    std::size_t length = 0;
    for (std::size_t i = at - 4; i < at; ++i) {
      length = (length << 8U) | static_cast<unsigned char>(data[i]);
    }
    const std::size_t text = at + 4 + keyword.size() + header;
    const std::size_t end = at + 4 + length;
    if (end >= text && end <= data.size()) {
      return data.substr(text, end - text);
    }
  }
  return "(absent)";
}

inline const std::filesystem::path kScenes = std::filesystem::path(FLEXB_SOURCE_DIR) / "scenes";

/// The text of a shipped scene, scenes/<name>.
inline std::string shipped_scene(const std::string& name) {
  return slurp(std::filesystem::path(FLEXB_SOURCE_DIR) / "scenes" / name);
}

/// text with its first line "key = …" (key at the start of a line, then blanks and '=') set to
/// "key = value"; when no line sets key, "key = value" is appended as a last line (the last
/// table of the scene gets it).
inline std::string set_key(std::string text, const std::string& key, const std::string& value) {
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t eol = std::min(text.find('\n', at), text.size());
    if (text.compare(at, key.size(), key) == 0) {
      std::size_t k = at + key.size();
      while (k < eol && text[k] == ' ') {
        ++k;
      }
      if (k < eol && text[k] == '=') {
        text.replace(at, eol - at, key + " = " + value);
        return text;
      }
    }
    at = eol + 1;
  }
  return text + "\n" + key + " = " + value + "\n";
}

/// text with every occurrence of from (literal, not empty) replaced by to.
inline std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

/// text up to (not including) the first occurrence of marker; all of it when marker is absent.
inline std::string cut_from(const std::string& text, const std::string& marker) {
  return text.substr(0, text.find(marker));
}

/// The comma-separated cells of one CSV line, an empty last cell included ("a,," → a, "", "").
inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (std::size_t comma = line.find(','); comma != std::string::npos;
       comma = line.find(',', start)) {
    cells.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  cells.push_back(line.substr(start));
  return cells;
}

/// A numeric CSV file: its header and its rows (each cell read by strtod).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// The index of a column; a missing column is a test failure (index 0 returned).
  [[nodiscard]] std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) {
        return i;
      }
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

inline Csv read_csv(const std::filesystem::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    if (first) {
      c.header = cells;
      first = false;
      continue;
    }
    std::vector<double> row;
    row.reserve(cells.size());
    for (const auto& x : cells) {
      // An empty cell is a value not defined for the row (docs/outputs.md): NaN.
      row.push_back(x.empty() ? std::nan("") : std::strtod(x.c_str(), nullptr));
    }
    c.rows.push_back(row);
  }
  return c;
}

/// Where the value of the first "key": in a JSON text starts (after the blanks); npos if absent.
inline std::size_t json_value_at(const std::string& json, const std::string& key) {
  const std::string quoted = "\"" + key + "\":";
  std::size_t at = json.find(quoted);
  if (at == std::string::npos) {
    return at;
  }
  at += quoted.size();
  while (at < json.size() && (json[at] == ' ' || json[at] == '\n')) {
    ++at;
  }
  return at;
}

/// The number after the first "key": (NaN when absent or not a number).
inline double json_number(const std::string& json, const std::string& key) {
  const std::size_t at = json_value_at(json, key);
  if (at >= json.size() || (json[at] != '-' && (json[at] < '0' || json[at] > '9'))) {
    return NAN;
  }
  return std::strtod(json.c_str() + at, nullptr);
}

/// The string after the first "key": ("(absent)" when absent or not a string).
inline std::string json_string(const std::string& json, const std::string& key) {
  const std::size_t at = json_value_at(json, key);
  if (at >= json.size() || json[at] != '"') {
    return "(absent)";
  }
  const std::size_t end = json.find('"', at + 1);
  return end == std::string::npos ? "(absent)" : json.substr(at + 1, end - at - 1);
}

/// The numbers of the array after the first "key": (empty when absent; null entries are NaN).
inline std::vector<double> json_numbers(const std::string& json, const std::string& key) {
  std::vector<double> out;
  std::size_t at = json_value_at(json, key);
  if (at >= json.size() || json[at] != '[') {
    return out;
  }
  const std::size_t end = json.find(']', at);
  while (at != std::string::npos && at < end) {
    ++at;
    while (at < end && (json[at] == ' ' || json[at] == '\n')) {
      ++at;
    }
    if (at >= end) {
      break;
    }
    out.push_back(json.compare(at, 4, "null") == 0 ? NAN : std::strtod(json.c_str() + at, nullptr));
    at = json.find(',', at);
  }
  return out;
}

/// The strings of the array after the first "key": (empty when absent).
inline std::vector<std::string> json_strings(const std::string& json, const std::string& key) {
  std::vector<std::string> out;
  const std::size_t at = json_value_at(json, key);
  if (at >= json.size() || json[at] != '[') {
    return out;
  }
  const std::size_t end = json.find(']', at);
  for (std::size_t q = json.find('"', at); q < end; q = json.find('"', q + 1)) {
    const std::size_t close = json.find('"', q + 1);
    out.push_back(json.substr(q + 1, close - q - 1));
    q = close;
  }
  return out;
}

}  // namespace flexb::testing
