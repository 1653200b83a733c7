// Driver test of the document and gate checkers (tools/check-uses, tools/trace,
// tools/check-eigen-hidden) and of the CI gate definitions.
//
// Test plan: each checker is run on small repositories the test writes into the build tree — one
// that satisfies the rule and one per way the rule can be broken (a cycle, a USES list that
// differs from the guide, a module folder the guide does not list, an implemented row without
// code, a test naming no or an unknown requirement, an implemented requirement without a test,
// Eigen included outside linear algebra) — and each must fail with a message naming the
// offender. The real repository must pass check-uses. The CI gates (coverage ≥ 90 %, sanitizers,
// clang-tidy with zero findings, warnings as errors) and the Debian-packages-only rule are pinned
// by reading the files that define them, so that weakening a gate fails this test.
#include "flexb_test_support.hpp"
#include "verification_catalogue/check.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource{FLEXB_SOURCE_DIR};
const fs::path kFixtures = fs::path{FLEXB_BINARY_DIR} / "document-fixtures";

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

struct ToolRun {
  int status = -1;
  std::string output;
};

/// Runs a Python script of tools/ with its arguments; stdout and stderr are captured together.
ToolRun run_python(const fs::path& script, const fs::path& argument, const std::string& log_name) {
  const fs::path log = kFixtures / (log_name + ".log");
  fs::create_directories(kFixtures);
  const std::string command = std::string("\"") + FLEXB_PYTHON + "\" \"" + script.string() +
                              "\" \"" + argument.string() + "\" > \"" + log.string() + "\" 2>&1";
  const int raw = std::system(command.c_str());  // NOLINT(cert-env33-c): the tool under test
  ToolRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.output = read(log);
  return r;
}

/// A fresh fixture repository under the build tree.
fs::path fresh(const std::string& name) {
  const fs::path root = kFixtures / name;
  fs::remove_all(root);
  fs::create_directories(root);
  return root;
}

/// A module guide whose uses table has the given rows ("| `a` | A | — | implemented |").
void write_guide(const fs::path& root, const std::vector<std::string>& rows) {
  std::string text = "# Module guide\n\n| Folder | Module | Uses | Status | Planned uses |\n"
                     "|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    text += row + "\n";
  }
  write(root / "module-guide" / "MG.md", text + "\nAfter the table.\n");
}

/// A module folder: its CMakeLists.txt declaring USES `uses` (space-separated) and a source
/// that includes one header of each used module, as the code of a real module does.
void write_module(const fs::path& root, const std::string& folder, const std::string& uses) {
  write(root / "src" / folder / "CMakeLists.txt",
        "# module " + folder + "\nflexb_module(NAME " + folder + " SOURCES " + folder +
            ".cpp\n             USES " + uses + "  # the uses-relation\n             EXTERNAL X::x)\n");
  std::string source = "#include \"" + folder + "/" + folder + ".hpp\"\n";
  std::istringstream list(uses);
  for (std::string used; list >> used;) {
    source += "#include \"" + used + "/" + used + ".hpp\"\n";
  }
  write(root / "src" / folder / (folder + ".cpp"), source + "#include <vector>\n");
}

ToolRun check_uses(const fs::path& root) {
  return run_python(kSource / "tools" / "check-uses", root, "uses-" + root.filename().string());
}

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

}  // namespace

// @req NFR-TRACE-2
TEST(UsesRelation, RepositoryGuideAgreesWithBuild) {
  const ToolRun r = check_uses(kSource);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "level 0: contracts")) << r.output;
}

// @req NFR-TRACE-2
TEST(UsesRelation, ConsistentHierarchyPasses) {
  const fs::path root = fresh("uses-good");
  write_guide(root, {"| `a` | A | — | implemented | — |",
                     "| `b` | B | `a` | implemented | `c` |",
                     "| `c` | C (planned, no folder yet) | `a` | planned (Ch. 6) | — |",
                     "| `flexb` | main program | `a`, `b` | implemented | — |"});
  write(root / "src" / "a" / "CMakeLists.txt", "flexb_module(NAME a SOURCES a.cpp)\n");
  write_module(root, "b", "a");
  // The main program links its modules with target_link_libraries, not flexb_module: one
  // literally, the others through a set(<x>_uses …) list and a loop over flexb_${u}.
  write(root / "src" / "flexb" / "CMakeLists.txt",
        "set(flexb_main_uses b)  # its modules\nadd_executable(flexb main.cpp)\n"
        "target_link_libraries(flexb PRIVATE flexb_a flexb_warnings)\n"
        "foreach(u IN LISTS flexb_main_uses)\n  target_link_libraries(flexb PRIVATE flexb_${u})\n"
        "endforeach()\n");
  write(root / "src" / "flexb" / "main.cpp", "#include \"a/a.hpp\"\n#include \"b/b.hpp\"\n");
  const ToolRun r = check_uses(root);
  EXPECT_EQ(r.status, 0) << r.output;
  // b's planned use of c counts: c is level 1, b level 2, the main program level 3.
  EXPECT_TRUE(contains(r.output, "level 2: b\n")) << r.output;
  EXPECT_TRUE(contains(r.output, "level 3: flexb\n")) << r.output;
  EXPECT_TRUE(contains(r.output, "c (planned)")) << r.output;
}

// @req NFR-TRACE-2
TEST(UsesRelation, PlannedUseThatCameTrueIsOnlyAWarning) {
  const fs::path root = fresh("uses-early");
  write_guide(root, {"| `a` | A | — | implemented | — |", "| `d` | D | — | implemented | `a` |"});
  write(root / "src" / "a" / "CMakeLists.txt", "flexb_module(NAME a SOURCES a.cpp)\n");
  write_module(root, "d", "a");  // the guide lists a under d's planned uses
  const ToolRun r = check_uses(root);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "warning: module-guide/MG.md:6: d now uses a")) << r.output;
}

// @req NFR-TRACE-2
TEST(UsesRelation, CycleFails) {
  const fs::path root = fresh("uses-cycle");
  write_guide(root, {"| `a` | A | `b` | implemented | — |", "| `b` | B | `a` | implemented | — |"});
  write_module(root, "a", "b");
  write_module(root, "b", "a");
  const ToolRun r = check_uses(root);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "cycle: a → b → a")) << r.output;
}

// @req NFR-TRACE-2
TEST(UsesRelation, PlannedUsesThatCloseACycleFail) {
  const fs::path root = fresh("uses-planned-cycle");
  write_guide(root, {"| `a` | A | — | implemented | `b` |", "| `b` | B | `a` | implemented | — |"});
  write(root / "src" / "a" / "CMakeLists.txt", "flexb_module(NAME a SOURCES a.cpp)\n");
  write_module(root, "b", "a");
  const ToolRun r = check_uses(root);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "cycle")) << r.output;
}

// @req NFR-TRACE-2
TEST(UsesRelation, UsesListDifferentFromGuideFails) {
  const fs::path root = fresh("uses-mismatch");
  write_guide(root, {"| `a` | A | — | implemented | — |", "| `b` | B | — | implemented | — |",
                     "| `c` | C | `a`, `b` | implemented | — |"});
  write(root / "src" / "a" / "CMakeLists.txt", "flexb_module(NAME a SOURCES a.cpp)\n");
  write(root / "src" / "b" / "CMakeLists.txt", "flexb_module(NAME b SOURCES b.cpp)\n");
  write_module(root, "c", "a");  // the guide says c also uses b
  write_module(root, "d", "a");  // a folder the guide does not list
  const ToolRun r = check_uses(root);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "says c uses b but src/c/CMakeLists.txt does not")) << r.output;
  EXPECT_TRUE(contains(r.output, "has no row for d")) << r.output;
}

// @req NFR-TRACE-2
TEST(UsesRelation, ImplementedRowWithoutCodeAndWrongNameFail) {
  const fs::path root = fresh("uses-missing");
  write_guide(root, {"| `a` | A | — | implemented | — |", "| `e` | E | `a` | implemented | — |",
                     "| `f` | F | `a`, `zz` | planned | — |"});
  write(root / "src" / "a" / "CMakeLists.txt", "flexb_module(NAME alpha SOURCES a.cpp)\n");
  const ToolRun r = check_uses(root);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "e is not marked planned")) << r.output;
  EXPECT_TRUE(contains(r.output, "f uses zz, which has no row")) << r.output;
  EXPECT_TRUE(contains(r.output, "NAME is 'alpha'")) << r.output;
}

// @req NFR-TRACE-2
// The code is checked, not trusted: a source that includes a module its USES do not declare
// fails (naming the file and line of the include), and so does a declared use that no source
// includes; with the include declared the same tree passes.
TEST(UsesRelation, IncludesMustMatchTheDeclaredUses) {
  const fs::path root = fresh("uses-includes");
  write_guide(root, {"| `a` | A | — | implemented | — |", "| `b` | B | — | implemented | — |",
                     "| `c` | C | `a` | implemented | — |"});
  write_module(root, "a", "");
  write_module(root, "b", "");
  write_module(root, "c", "a");
  ToolRun r = check_uses(root);
  EXPECT_EQ(r.status, 0) << r.output;
  write(root / "src" / "c" / "detail.hpp", "#pragma once\n\n#include \"b/b.hpp\"\n");
  r = check_uses(root);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "src/c/detail.hpp:3 includes b but src/c/CMakeLists.txt does "
                                 "not declare it in USES"))
      << r.output;
  fs::remove(root / "src" / "c" / "detail.hpp");
  write(root / "src" / "c" / "c.cpp", "#include \"c/c.hpp\"\n");  // a declared, not included
  r = check_uses(root);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "declares USES a but no source of src/c/ includes")) << r.output;
}

// @req NFR-TRACE-1
TEST(Traceability, TraceToolFailsOnEachBrokenRule) {
  const fs::path root = fresh("trace");
  fs::create_directories(root / "tools");
  fs::copy_file(kSource / "tools" / "trace", root / "tools" / "trace");
  const std::string reqs =
      "# Area\n\n### R-X-1 — implemented and tested\n**Status:** implemented\n- Statement: s\n\n"
      "### R-X-2 — planned\n**Status:** planned\n- Statement: s\n";
  write(root / "requirements" / "functional" / "x.md", reqs);
  const std::string good = "// plan\n\n// @req R-X-1\nTEST(Suite, Good) {}\n";
  write(root / "tests" / "x" / "test_x.cpp", good);
  const fs::path trace = root / "tools" / "trace";
  const fs::path out = root / "matrix.md";
  ToolRun r = run_python(trace, "--out=" + out.string(), "trace-good");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(read(out), "| R-X-2 | planned |")) << read(out);

  write(root / "tests" / "x" / "test_x.cpp", good + "\nTEST(Suite, NamesNone) {}\n");
  r = run_python(trace, "--out=" + out.string(), "trace-none");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "Suite.NamesNone")) << r.output;

  write(root / "tests" / "x" / "test_x.cpp", good + "\n// @req R-X-9\nTEST(Suite, Unknown) {}\n");
  r = run_python(trace, "--out=" + out.string(), "trace-unknown");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown requirement R-X-9")) << r.output;

  write(root / "tests" / "x" / "test_x.cpp", "// @req R-X-2\nTEST(Suite, OnlyPlanned) {}\n");
  r = run_python(trace, "--out=" + out.string(), "trace-untested");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "R-X-1")) << r.output;
  EXPECT_TRUE(contains(r.output, "has no test")) << r.output;
  EXPECT_TRUE(contains(r.output, "Suite.OnlyPlanned (tests/x/test_x.cpp:2) names only planned"))
      << r.output;

  // A test that names a planned requirement beside an implemented one, and a benchmark that
  // measures towards a planned figure, are allowed.
  write(root / "tests" / "x" / "test_x.cpp", "// @req R-X-1 R-X-2\nTEST(Suite, Both) {}\n");
  write(root / "bench" / "bench_x.cpp", "// @req R-X-2\nBENCHMARK(BM_Gap);\n");
  r = run_python(trace, "--out=" + out.string(), "trace-partial");
  EXPECT_EQ(r.status, 0) << r.output;
}

// @req NFR-TRACE-3
TEST(EigenHidden, IncludeOutsideLinearAlgebraFails) {
  const fs::path root = fresh("eigen");
  write(root / "src" / "linear_algebra" / "la.hpp", "#include <Eigen/Core>\n");
  write(root / "src" / "element_matrices" / "e.hpp", "#include \"linear_algebra/la.hpp\"\n");
  const fs::path tool = kSource / "tools" / "check-eigen-hidden";
  ToolRun r = run_python(tool, root, "eigen-good");
  EXPECT_EQ(r.status, 0) << r.output;
  write(root / "src" / "element_matrices" / "e.cpp", "#include <Eigen/Dense>\n");
  r = run_python(tool, root, "eigen-bad");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "src/element_matrices/e.cpp:1")) << r.output;
}

// @req NFR-TRACE-9
// tools/check-function-length on the repository (must pass: its allowed list is true) and on a
// fixture: a function of exactly 80 lines (signature to closing brace) passes, 81 fails naming
// its file, line, name and length; a lambda and a class inside do not count as functions of
// their own, a namespace and a struct are not functions.
TEST(FunctionLength, LongFunctionFailsWithItsLength) {
  const fs::path tool = kSource / "tools" / "check-function-length";
  ToolRun r = run_python(tool, kSource, "function-length-repository");
  EXPECT_EQ(r.status, 0) << r.output;
  const auto function = [](const std::string& name, const int lines) {
    std::string text = "int " + name + "(int a) {\n  const auto f = [](int x) {\n    return x;\n  };\n";
    for (int i = 4; i < lines - 2; ++i) {
      text += "  a += f(" + std::to_string(i) + ");  // { a brace in a comment\n";
    }
    return text + "  return a;\n}\n";
  };
  const fs::path root = fresh("function-length");
  write(root / "src" / "m" / "m.cpp",
        "namespace flexb {\nstruct S {\n  int x;\n};\n" + function("eighty", 80) + "}\n");
  r = run_python(tool, root, "function-length-good");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "1 functions in src/")) << r.output;
  write(root / "src" / "m" / "n.cpp", "#include <string>\n" + function("too_long", 81));
  r = run_python(tool, root, "function-length-bad");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "src/m/n.cpp:2: too_long: 81 lines, longer than 80")) << r.output;
  EXPECT_FALSE(contains(r.output, "eighty:")) << r.output;
}

// @req NFR-TRACE-10
// tools/check-mis on the repository (must pass: its allowed list is true) and on a fixture
// module m whose header a test includes: agreeing MIS and header pass; a function added to the
// header without its MIS row fails naming it; an MIS row whose function is gone fails naming it;
// a function in an internal header (included by the module only) needs no row.
TEST(MisDrift, AccessProgramsAndHeaderAgree) {
  const fs::path tool = kSource / "tools" / "check-mis";
  ToolRun r = run_python(tool, kSource, "mis-repository");
  EXPECT_EQ(r.status, 0) << r.output;
  const fs::path root = fresh("mis");
  const std::string mis = "# MIS: m\n### Access programs\n| Name | In | Out | Exceptions |\n"
                          "|---|---|---|---|\n| `area(w, h)` | m, m | m^2 | InvalidArgument |\n"
                          "### Semantics\n";
  write(root / "interfaces" / "m.md", mis);
  write(root / "src" / "m" / "m.hpp",
        "#pragma once\nnamespace flexb::m {\n/// Area.\ndouble area(double w, double h);\n"
        "namespace detail {\nint helper();\n}\n}  // namespace flexb::m\n");
  write(root / "src" / "m" / "internal.hpp", "#pragma once\nint internal_only(int n);\n");
  write(root / "src" / "m" / "m.cpp", "#include \"m/m.hpp\"\n#include \"m/internal.hpp\"\n");
  write(root / "tests" / "m" / "test_m.cpp", "#include \"m/m.hpp\"\n");
  r = run_python(tool, root, "mis-good");
  EXPECT_EQ(r.status, 0) << r.output;
  write(root / "src" / "m" / "m.hpp",
        "#pragma once\nnamespace flexb::m {\ndouble area(double w, double h);\n"
        "[[nodiscard]] double perimeter(double w, double h);\n}  // namespace flexb::m\n");
  r = run_python(tool, root, "mis-undocumented");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "declares perimeter()")) << r.output;
  write(root / "src" / "m" / "m.hpp", "#pragma once\nnamespace flexb::m {\n}\n");
  r = run_python(tool, root, "mis-gone");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "lists access program `area`")) << r.output;
}

// @req NFR-TRACE-8
// tools/check-references on the repository (must pass) and on fixture trees (no git, so every file
// of the places is scanned): the allowed look-alikes pass; each forbidden reference — written here
// in pieces so that this file does not contain it — fails naming its file and line.
TEST(References, NothingOutsideTheRepositoryIsCited) {
  const fs::path tool = kSource / "tools" / "check-references";
  ToolRun r = run_python(tool, kSource, "references-repository");
  EXPECT_EQ(r.status, 0) << r.output;
  const fs::path root = fresh("references");
  write(root / "README.md", "See docs/scenes.md and `docs/outputs.md`.\n");
  write(root / "src" / "m" / "m.cpp",
        "// tissue 3 is no citation; a numerical issue is none either; nor is debug 3\n");
  write(root / "notes" / "x.md", std::string("outside the places: ../") + "shared\n");
  r = run_python(tool, root, "references-good");
  EXPECT_EQ(r.status, 0) << r.output;
  const std::vector<std::pair<fs::path, std::string>> bad{
      {root / "requirements" / "r.md", std::string("- **Source:** ") + "Issue" + " #12\n"},
      {root / "src" / "m" / "m.hpp", std::string("// see ../") + "shared/brief\n"},
      {root / "scenes" / "s.toml", std::string("# (") + "DESIGN" + ".md)\n"},
      {root / "interfaces" / "i.md", std::string("the ") + "scenes" + ".md contract\n"},
      {root / "tests" / "t.cpp", std::string("// ") + "issues" + " 5 and 6\n"},
      {root / "cmake" / "c.cmake", std::string("# (GCC ") + "bug" + " 105651)\n"},
      {root / "bench" / "b.cpp", std::string("// fixed in ") + "PR" + " #12\n"}};
  for (const auto& [path, line] : bad) {
    write(path, "first line\n" + line);
  }
  r = run_python(tool, root, "references-bad");
  EXPECT_EQ(r.status, 1) << r.output;
  for (const auto& [path, line] : bad) {
    EXPECT_TRUE(contains(r.output, fs::relative(path, root).string() + ":2:"))
        << path << " not reported:\n" << r.output;
  }
}

// @req NFR-CI-1
// tools/gcovr-skips passes gcovr's warnings only where every unparsed gcov line carries a negative
// count (a lost increment of the plain counters on a thread: an executed line, skipped), and
// fails on any other unparsed line or gcovr error. The texts are gcovr 5.2's warning format.
TEST(GcovrSkips, OnlyNegativeCountsPass) {
  const fs::path tool = kSource / "tools" / "gcovr-skips";
  const fs::path root = fresh("gcovr-skips");
  const std::string head = "(WARNING) Unrecognized GCOV output for /r/src/a.cpp\n";
  const std::string tail =
      "\tThis is indicative of a gcov output parse error.\n\tPlease report this to the gcovr "
      "developers\n\tat <https://github.com/gcovr/gcovr/issues>.\n(WARNING) Exception during "
      "parsing:\n\tUnknownLineType:        -3:   12:  foo();\n";
  write(root / "negative.err",
        head + "\t         -3:   12:  foo();\n\t  branch  0 taken -1\n" + tail);
  ToolRun r = run_python(tool, root / "negative.err", "gcovr-skips-negative");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "2 line(s) with a negative count")) << r.output;
  write(root / "empty.err", "");
  r = run_python(tool, root / "empty.err", "gcovr-skips-empty");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "0 line(s)")) << r.output;
  write(root / "other.err", head + "\t         -3:   12:  foo();\n\t  something else\n" + tail);
  r = run_python(tool, root / "other.err", "gcovr-skips-other");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "something else")) << r.output;
  write(root / "error.err", "(ERROR) Exiting because of parse errors.\n");
  r = run_python(tool, root / "error.err", "gcovr-skips-error");
  EXPECT_EQ(r.status, 1) << r.output;
}

// @req NFR-CI-1
TEST(CiGates, GateDefinitionsAreNotWeakened) {
  const std::string check = read(kSource / "tools" / "check");
  EXPECT_TRUE(contains(check, "set -euo pipefail"));
  // Coverage gate: gcovr fails under a line coverage that must stay >= 90 %.
  // (std::regex is avoided in this file: GCC 12 reports a false -Wmaybe-uninitialized inside
  // libstdc++'s regex automaton at -Og and -O1, a false positive of that compiler.)
  const std::string flag = "--fail-under-line ";
  const auto at = check.find(flag);
  ASSERT_NE(at, std::string::npos) << "tools/check has no --fail-under-line";
  EXPECT_GE(std::stod(check.substr(at + flag.size())), 90.0);
  EXPECT_TRUE(contains(check, "--filter 'src/'"));
  // One instrumented build for both gates: every test runs once, under ASan and UBSan (not
  // recoverable), in the build whose gcov counters gcovr reads.
  EXPECT_TRUE(contains(check, "ctest --preset check"));
  EXPECT_TRUE(contains(check, "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1"));
  EXPECT_TRUE(contains(check, "--txt build/check/coverage.txt build/check"));
  const std::string presets = read(kSource / "CMakePresets.json");
  const auto preset = presets.find("\"name\": \"check\"");
  ASSERT_NE(preset, std::string::npos) << "CMakePresets.json has no preset check";
  const auto preset_end = presets.find('}', presets.find('}', preset) + 1);  // after its cacheVariables
  const std::string ci = presets.substr(preset, preset_end - preset);
  for (const char* option : {"-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                             "--coverage", "-fprofile-update=single"}) {
    EXPECT_TRUE(contains(ci, option)) << "preset check lacks " << option << ":\n" << ci;
  }
  // The plain counters' lost increments (threads) make negative counts that gcovr skips; any
  // other parse error fails the gate (tools/gcovr-skips, GcovrSkips.OnlyNegativeCountsPass).
  EXPECT_TRUE(contains(check, "--gcov-ignore-parse-errors"));
  EXPECT_TRUE(contains(check, "python3 tools/gcovr-skips build/check/gcovr.err"));
  // clang-tidy checks every src/*.cpp (in the units of the check build, joined into batches by
  // tools/tidy-units, which fails when a source is in none) and the release stage compiles what
  // ships.
  EXPECT_TRUE(contains(check, "python3 tools/tidy-units build/check build/clang-tidy/db"));
  EXPECT_TRUE(contains(read(kSource / "tools" / "tidy-units"),
                       "is in no translation unit of %s"));
  EXPECT_TRUE(contains(check, "cmake --preset release -B build/release-check -DFLEXB_BUILD_TESTS=OFF"));
  // The README's commands run, as written, with the release build a user installs; every other
  // test runs in the instrumented build (only readme_commands is left out of its ctest).
  EXPECT_TRUE(contains(check, "ctest --preset check -j \"$jobs\" --timeout 900 -E '^readme_commands$'"));
  EXPECT_TRUE(contains(check, "python3 tools/check-readme . build/release-check/src/flexb"));
  // clang-tidy: every finding fails the run.
  EXPECT_TRUE(contains(check, "clang-tidy-14 -quiet -p build/clang-tidy/db"));
  EXPECT_TRUE(contains(check, "grep -E '(warning|error):' build/clang-tidy.log"));
  EXPECT_TRUE(contains(read(kSource / ".clang-tidy"), "WarningsAsErrors: '*'"));
  // Warnings are errors on the project's own code.
  EXPECT_TRUE(contains(read(kSource / "cmake" / "flexb.cmake"), "-Werror"));
  // CI runs exactly tools/check; the document gates are CTests.
  EXPECT_TRUE(contains(read(kSource / ".ci" / "run"), "bash tools/check"));
  const std::string top = read(kSource / "CMakeLists.txt");
  EXPECT_TRUE(contains(top, "add_test(NAME traceability"));
  EXPECT_TRUE(contains(top, "add_test(NAME eigen_hidden"));
  EXPECT_TRUE(contains(read(kSource / "tests" / "documents" / "CMakeLists.txt"),
                       "add_test(NAME uses_relation"));
}

// @req NFR-CI-2
// The part of the CI budget a test can check: every run of tools/check ends — also when a gate
// fails (an EXIT trap) — with the table of each step's wall and CPU seconds and the final line
// the fit criterion reads, and .ci/run hands tools/setup's seconds to it. (The budget itself,
// under 1,200 s on the 2-core CI machine, is read from each CI run's log.)
TEST(CiGates, EveryRunEndsWithItsStepTable) {
  const std::string check = read(kSource / "tools" / "check");
  EXPECT_TRUE(contains(check, "trap timing_table EXIT"));
  EXPECT_TRUE(contains(check, "\"step\" \"wall s\" \"CPU s\""));
  EXPECT_TRUE(contains(check, "tools/check: all gates passed in"));
  EXPECT_TRUE(contains(check, "FLEXB_SETUP_SECONDS"));
  const std::string ci = read(kSource / ".ci" / "run");
  EXPECT_TRUE(contains(ci, "FLEXB_SETUP_SECONDS=")) << ci;
  EXPECT_TRUE(contains(ci, "bash tools/check")) << ci;
}

// @req NFR-PORT-1
TEST(Portability, DependenciesAreDebianPackagesOnly) {
  // Every find_package must name a dependency that tools/setup installs from Debian.
  const std::map<std::string, std::string> debian = {
      {"Eigen3", "libeigen3-dev"},     {"tomlplusplus", "libtomlplusplus-dev"},
      {"CLI11", "libcli11-dev"},       {"Boost", "libboost-dev"},
      {"Python3", "python3"},          {"GTest", "libgtest-dev"},
      {"benchmark", "libbenchmark-dev"}, {"Threads", "build-essential"},
      {"MPI", "libopenmpi-dev"},
      {"SUNDIALS", "libsundials-dev"}, {"fmt", "libfmt-dev"}};
  const std::string setup = read(kSource / "tools" / "setup");
  EXPECT_TRUE(contains(setup, "apt-get install"));
  for (const char* fetch : {"pip install", "pip3 install", "curl ", "wget ", "git clone"}) {
    EXPECT_FALSE(contains(setup, fetch)) << "tools/setup downloads outside apt: " << fetch;
  }
  std::set<std::string> found;
  for (auto it = fs::recursive_directory_iterator(kSource); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name.starts_with(".") || name.starts_with("build"))) {
      it.disable_recursion_pending();
      continue;
    }
    if (name != "CMakeLists.txt" && it->path().extension() != ".cmake") {
      continue;
    }
    const std::string text = read(it->path());
    for (const char* fetch : {"FetchContent", "ExternalProject", "file(DOWNLOAD"}) {
      EXPECT_FALSE(contains(text, fetch)) << it->path() << " downloads: " << fetch;
    }
    for (auto at = text.find("find_package("); at != std::string::npos;
         at = text.find("find_package(", at + 1)) {
      auto begin = at + std::string("find_package(").size();
      while (begin < text.size() && std::isspace(static_cast<unsigned char>(text[begin])) != 0) {
        ++begin;
      }
      auto end = begin;
      while (end < text.size() &&
             (std::isalnum(static_cast<unsigned char>(text[end])) != 0 || text[end] == '_')) {
        ++end;
      }
      found.insert(text.substr(begin, end - begin));
    }
  }
  EXPECT_TRUE(found.contains("Eigen3")) << "the scan found no find_package at all";
  for (const auto& dep : found) {
    const auto known = debian.find(dep);
    ASSERT_NE(known, debian.end()) << "find_package(" << dep << ") has no known Debian package";
    EXPECT_TRUE(contains(setup, known->second))
        << "find_package(" << dep << ") needs " << known->second << ", not in tools/setup";
  }
}

// @req NFR-TRACE-5
TEST(InterfaceIndex, ListsEveryModuleAndEverySpecification) {
  const std::string index = read(kSource / "interfaces" / "README.md");
  ASSERT_FALSE(index.empty()) << "interfaces/README.md is missing";
  // Every module folder (except the main program, which App. H gives no MIS) has a row naming
  // its specification file.
  for (const auto& entry : fs::directory_iterator(kSource / "src")) {
    const std::string folder = entry.path().filename().string();
    if (!fs::exists(entry.path() / "CMakeLists.txt") || folder == "flexb") {
      continue;
    }
    EXPECT_TRUE(contains(index, folder + ".md"))
        << "interfaces/README.md has no row for src/" << folder << " (its spec " << folder
        << ".md)";
  }
  // Every specification in interfaces/ is listed.
  for (const auto& entry : fs::directory_iterator(kSource / "interfaces")) {
    const std::string name = entry.path().filename().string();
    if (name != "README.md" && entry.path().extension() == ".md") {
      EXPECT_TRUE(contains(index, name)) << "interfaces/README.md does not list " << name;
    }
  }
}

namespace {

/// The theory IDs ("IM:variableDomainElement", "A:axiallyRigid", …) cited in a text: a prefix
/// TM, GD, DD, IM, A, LC or UC after a non-alphanumeric character, a colon, then a lower-case
/// letter and letters or digits.
std::set<std::string> cited_ids(const std::string& text) {
  std::set<std::string> ids;
  for (const std::string prefix : {"TM:", "GD:", "DD:", "IM:", "A:", "LC:", "UC:"}) {
    for (auto at = text.find(prefix); at != std::string::npos; at = text.find(prefix, at + 1)) {
      const auto after = at + prefix.size();
      const bool starts = at == 0 || std::isalnum(static_cast<unsigned char>(text[at - 1])) == 0;
      if (!starts || after >= text.size() ||
          std::islower(static_cast<unsigned char>(text[after])) == 0) {
        continue;
      }
      auto end = after;
      while (end < text.size() && std::isalnum(static_cast<unsigned char>(text[end])) != 0) {
        ++end;
      }
      ids.insert(text.substr(at, end - at));
    }
  }
  return ids;
}

}  // namespace

// @req NFR-TRACE-6
TEST(TheoryIds, EveryCitedIdIsDefinedInTheSrs) {
  const std::string srs = read(kSource / "requirements" / "SRS.md");
  ASSERT_FALSE(srs.empty());
  // Defined: the heading of a model ("#### IM:<id> — …") or the first cell of a table row
  // ("| A:<id> | …", "| LC:<id> | …").
  std::set<std::string> defined;
  std::istringstream lines(srs);
  for (std::string line; std::getline(lines, line);) {
    for (const std::string lead : {"#### ", "| "}) {
      if (line.starts_with(lead)) {
        const auto first = line.substr(lead.size(), line.find(' ', lead.size()) - lead.size());
        const auto ids = cited_ids(first);
        defined.insert(ids.begin(), ids.end());
      }
    }
  }
  EXPECT_TRUE(defined.contains("IM:variableDomainElement"));
  EXPECT_TRUE(defined.contains("A:axiallyRigid"));
  EXPECT_TRUE(defined.contains("LC:rotationParametrisation"));
  EXPECT_FALSE(cited_ids("std::vector, http://x, Type A: none, IMA:x").size() > 0);
  // Cited anywhere in the documents, sources and tests.
  for (const char* top :
       {"requirements", "module-guide", "interfaces", "src", "tests", "verification"}) {
    if (!fs::exists(kSource / top)) {
      continue;
    }
    for (const auto& entry : fs::recursive_directory_iterator(kSource / top)) {
      const auto ext = entry.path().extension();
      if (!entry.is_regular_file() || (ext != ".md" && ext != ".hpp" && ext != ".cpp")) {
        continue;
      }
      for (const auto& id : cited_ids(read(entry.path()))) {
        EXPECT_TRUE(defined.contains(id))
            << fs::relative(entry.path(), kSource) << " cites " << id
            << ", which requirements/SRS.md does not define";
      }
    }
  }
}

namespace {

/// The string value of "key" in json[from, to), as `flexb verify --json` writes it ("key": "…",
/// '\' escapes); empty when the key is absent there.
std::string json_string(const std::string& json, const std::string& key, const std::size_t from,
                        const std::size_t to) {
  const std::string start = "\"" + key + "\": \"";
  const auto at = json.find(start, from);
  std::string value;
  if (at == std::string::npos || at >= to) {
    return value;
  }
  for (auto i = at + start.size(); i < json.size() && json[i] != '"'; ++i) {
    value += json[i] == '\\' && i + 1 < json.size() ? json[++i] : json[i];
  }
  return value;
}

}  // namespace

// @req NFR-TRACE-7
// The checks are those of the whole catalogue as `flexb verify --json` prints them, and the rows
// of the hard-case suite after them ("hard", the short forms): the CTest fixture verify_report
// (tests/flexb) evaluates both once per test run for this test and the CLI's (minutes under ASan).
TEST(VerificationCatalogue, EveryCheckNamesADefinedRequirementAndItsEvidence) {
  // The requirement IDs defined by the headings "### R-AREA-N — …" of requirements/**.md.
  std::set<std::string> defined;
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "requirements")) {
    if (entry.path().extension() != ".md") {
      continue;
    }
    std::istringstream lines(read(entry.path()));
    for (std::string line; std::getline(lines, line);) {
      if (line.starts_with("### ")) {
        defined.insert(line.substr(4, line.find(' ', 4) - 4));
      }
    }
  }
  ASSERT_TRUE(defined.contains("R-VER-1"));
  const std::string json = read(fs::path{FLEXB_BINARY_DIR} / "verify-report.json");
  ASSERT_FALSE(json.empty()) << "no output of the fixture test verify_report: run this with ctest";
  // The catalogue's checks, then (after "hard") the hard cases' rows, each with its own total.
  const std::size_t hard_at = std::min(json.find("\"hard\": {"), json.size());
  ASSERT_LT(hard_at, json.size()) << "no hard cases in the report's JSON (verify --report)";
  std::set<std::string> ids;
  for (const auto& [begin, end] :
       {std::pair{std::size_t{0}, hard_at}, std::pair{hard_at, json.size()}}) {
    std::vector<std::size_t> starts;  // where each check's object begins: its "id"
    for (auto at = json.find("\"id\": \"", begin); at < end;
         at = json.find("\"id\": \"", at + 1)) {
      starts.push_back(at);
    }
    const auto total = json.find("\"total\": ", begin);
    ASSERT_LT(total, end) << "no summary in the catalogue's JSON:\n" << json;
    ASSERT_EQ(starts.size(), std::stoul(json.substr(total + 9))) << "checks in the JSON";
    starts.push_back(begin == 0 ? hard_at : end);
    for (std::size_t k = 0; k + 1 < starts.size(); ++k) {
      const auto field = [&](const char* key) {
        return json_string(json, key, starts[k], starts[k + 1]);
      };
      const std::string id = field("id");
      EXPECT_TRUE(defined.contains(field("requirement")))
          << "check " << id << " names requirement '" << field("requirement")
          << "', not defined in requirements/";
      EXPECT_TRUE(ids.insert(id).second) << "check ID " << id << " is used twice";
      EXPECT_FALSE(field("source").empty()) << "check " << id << " has no source in the thesis";
      EXPECT_FALSE(field("tolerance_reason").empty())
          << "check " << id << " gives no reason for its tolerance";
      if (field("verdict") == flexb::verify::to_string(flexb::verify::Verdict::known_disagreement)) {
        EXPECT_FALSE(field("evidence").empty()) << "known disagreement " << id << " has no evidence";
        const auto expected = json.find("\"expected\": {", starts[k]);
        ASSERT_TRUE(expected < starts[k + 1])
            << "known disagreement " << id << " carries no value its evidence predicts";
        EXPECT_FALSE(json_string(json, "reason", expected, starts[k + 1]).empty())
            << "known disagreement " << id << " gives no reason for its expectation's tolerance";
      }
    }
  }
}

