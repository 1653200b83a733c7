// The scene reference docs/scenes.md documents every key the reader accepts.
//
// Test plan: the accepted keys come from the reader itself — its lists of known keys per table
// (detail::schemas(), the lists the unknown-key check refuses everything else by), not from a
// list typed here, so a key added to the reader without a row in docs/scenes.md fails this test
// with a message naming the key and the section to add it to. The check is a function of the
// document's text; it is shown to fail on the real document with one row removed, with one
// section removed, and with a row for a key the reader does not know.
#include "problem_definition/reader.hpp"
#include "problem_definition/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace sd = flexb::scene::detail;

const std::filesystem::path kReference =
    std::filesystem::path(FLEXB_SOURCE_DIR) / "docs/scenes.md";

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The table a "## " heading is about: "" for "## Top level", "beam.section" for
/// "## [beam.section]" and "load" for "## [[load]]"; nullopt for any other heading.
std::optional<std::string> table_of_heading(const std::string& heading) {
  if (heading == "Top level") {
    return std::string();
  }
  const std::size_t open = heading.find_first_not_of('[');
  if (open == 0 || open == std::string::npos) {
    return std::nullopt;
  }
  const std::size_t close = heading.find(']', open);
  if (close == std::string::npos) {
    return std::nullopt;
  }
  return heading.substr(open, close - open);
}

/// The keys a document's sections document: table → keys in backquotes in the first cell of
/// each table row ("| `key` | …").
std::map<std::string, std::set<std::string>> documented_keys(const std::string& doc) {
  std::map<std::string, std::set<std::string>> out;
  std::optional<std::string> table;
  std::istringstream lines(doc);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("## ")) {
      table = table_of_heading(line.substr(3));
      if (table) {
        (void)out[*table];
      }
      continue;
    }
    if (!table || !line.starts_with("| `")) {
      continue;
    }
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (std::size_t at = first.find('`'); at != std::string::npos;) {
      const std::size_t end = first.find('`', at + 1);
      if (end == std::string::npos) {
        break;
      }
      out[*table].insert(first.substr(at + 1, end - at - 1));
      at = first.find('`', end + 1);
    }
  }
  return out;
}

/// The unit each row of a document states: "table.key" → the second cell, trimmed.
std::map<std::string, std::string> documented_units(const std::string& doc) {
  std::map<std::string, std::string> out;
  std::optional<std::string> table;
  std::istringstream lines(doc);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("## ")) {
      table = table_of_heading(line.substr(3));
      continue;
    }
    if (!table || !line.starts_with("| `")) {
      continue;
    }
    const std::size_t bar1 = line.find('|', 1);
    const std::size_t bar2 = line.find('|', bar1 + 1);
    const std::string key = line.substr(3, line.find('`', 3) - 3);
    std::string unit = line.substr(bar1 + 1, bar2 - bar1 - 1);
    unit = unit.substr(unit.find_first_not_of(' '));
    unit = unit.substr(0, unit.find_last_not_of(' ') + 1);
    out[sd::join(*table, key)] = unit;
  }
  return out;
}

std::string heading_of(const std::string& table) {
  return table.empty() ? "## Top level" : "## [" + table + "]";
}

/// Every disagreement between the reader's keys and a document's rows, one message each.
std::vector<std::string> disagreements(const std::string& doc) {
  const auto documented = documented_keys(doc);
  std::vector<std::string> out;
  for (const sd::Schema& schema : sd::schemas()) {
    const std::string table(schema.table);
    const auto section = documented.find(table);
    for (const std::string_view key : schema.keys) {
      if (section != documented.end() && section->second.contains(std::string(key))) {
        continue;
      }
      const std::string row = "| `" + std::string(key) +
                              "` | unit | default | allowed values | thesis equation | meaning; "
                              "example |";
      std::string message = "docs/scenes.md does not document the key `" +
                            sd::join(table, key) +
                            "`, which the reader accepts (src/problem_definition/reader.cpp, "
                            "schemas()): ";
      if (section == documented.end()) {
        message += "add a section \"" + heading_of(table) + "\" (\"## [[" + table +
                   "]]\" for an array of tables) with a table whose rows start with the key, "
                   "e.g. ";
        message += row;
      } else {
        message += "add the row " + row + " to the table under \"" + heading_of(table) + "\"";
      }
      out.push_back(message);
    }
  }
  for (const auto& [table, keys] : documented) {
    const sd::Schema* schema = sd::schema_of(table);
    for (const std::string& key : keys) {
      const bool known = schema != nullptr && std::find(schema->keys.begin(), schema->keys.end(),
                                                        key) != schema->keys.end();
      if (!known) {
        out.push_back("docs/scenes.md documents `" + sd::join(table, key) + "` under \"" +
                      heading_of(table) +
                      "\", a key the reader does not accept (src/problem_definition/reader.cpp, "
                      "schemas()): remove the row or add the key to the reader");
      }
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& messages) {
  std::string s;
  for (const auto& m : messages) {
    s += m + "\n";
  }
  return s;
}

std::string without_line_containing(const std::string& doc, const std::string& part) {
  std::istringstream lines(doc);
  std::string out;
  for (std::string line; std::getline(lines, line);) {
    if (line.find(part) == std::string::npos) {
      out += line + "\n";
    }
  }
  return out;
}

}  // namespace

// @req R-DOC-1
// Every key of every table the reader accepts has its row in docs/scenes.md, and every row is
// a key the reader accepts.
TEST(SceneReference, EveryAcceptedKeyIsDocumented) {
  const std::string doc = read_text(kReference);
  ASSERT_FALSE(doc.empty()) << kReference << " is missing or empty";
  const std::vector<std::string> problems = disagreements(doc);
  EXPECT_TRUE(problems.empty()) << joined(problems);
}

// @req R-DOC-1
// The check fails, naming the key and where to add it, when a row or a whole section is missing,
// and when a row documents a key the reader does not know.
TEST(SceneReference, TheCheckNamesTheMissingKeyAndWhereToAddIt) {
  const std::string doc = read_text(kReference);
  const std::vector<std::string> row =
      disagreements(without_line_containing(doc, "| `max_steps` |"));
  ASSERT_EQ(row.size(), 1U) << joined(row);
  EXPECT_NE(row[0].find("does not document the key `time.max_steps`"), std::string::npos) << row[0];
  EXPECT_NE(row[0].find("add the row | `max_steps` |"), std::string::npos) << row[0];
  EXPECT_NE(row[0].find("under \"## [time]\""), std::string::npos) << row[0];

  const std::vector<std::string> section =
      disagreements(without_line_containing(doc, "## [field]"));
  ASSERT_FALSE(section.empty());
  EXPECT_NE(joined(section).find("`field.y`, which the reader accepts"), std::string::npos)
      << joined(section);
  EXPECT_NE(joined(section).find("add a section \"## [field]\""), std::string::npos)
      << joined(section);

  const std::vector<std::string> extra =
      disagreements(doc + "\n## [tip]\n| `spring` | N/m | 0 | | | |\n");
  ASSERT_EQ(extra.size(), 1U) << joined(extra);
  EXPECT_NE(extra[0].find("documents `tip.spring`"), std::string::npos) << extra[0];
}

// @req R-DOC-1 R-SWEEP-6
// The unit the program labels a key's axis with (scene::unit_of, used by the sweep's maps) is
// the unit docs/scenes.md states for that key, for every documented key (a rotation axis's keys
// for all three axes). The comparison is exact (both are text); a key documented without a unit
// is "—" in both.
TEST(SceneReference, EveryKeysUnitIsTheDocumentedOne) {
  const std::map<std::string, std::string> units = documented_units(read_text(kReference));
  ASSERT_GT(units.size(), 100U) << "the rows of docs/scenes.md were not found";
  for (const auto& [key, unit] : units) {
    EXPECT_EQ(std::string(flexb::scene::unit_of(key)), unit) << key;
  }
  EXPECT_EQ(flexb::scene::unit_of("rotation.z.omega"), "rad/s");
  EXPECT_EQ(flexb::scene::unit_of("envelope.EI"), "N m²");
  EXPECT_EQ(flexb::scene::unit_of("no.such_key"), "—");
}
