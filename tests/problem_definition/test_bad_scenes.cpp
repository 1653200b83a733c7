// The bad-input corpus: every file of bad_scenes/ (listed in bad_scenes/MANIFEST with its
// expected exit status, line and message fragment) is run through the real `flexb scene-check`
// binary; plus the cases generated here (a 10 MB file, a missing file, a directory).
//
// Test plan: one malformed scene per way a scene can be wrong (missing keys and tables, wrong
// types, zero/negative/non-finite/implausible numbers, unknown names, keys and tables, L(t)
// reaching zero, the time interval reversed, the parabolic profile from t = 0, damping ratios
// outside [0, 1), syntax errors, binary and invalid UTF-8 data, oversize files). The expected
// message fragments were written from the requirement (key, value, expected range), not copied
// from the program's output.
#include "flexb_runner.hpp"
#include "flexb_test_support.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using flexb::testing::run_flexb;

namespace {

const fs::path kCorpus = fs::path(FLEXB_SOURCE_DIR) / "tests/problem_definition/bad_scenes";

struct Entry {
  std::string file;
  int status = 0;
  int line = 0;
  std::string fragment;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  const auto e = s.find_last_not_of(' ');
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<Entry> manifest() {
  std::vector<Entry> entries;
  std::ifstream in(kCorpus / "MANIFEST");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
      const std::size_t bar = line.find('|', start);
      parts.push_back(trim(line.substr(start, bar - start)));
      start = bar + 1;
    }
    parts.push_back(trim(line.substr(start)));
    entries.push_back({parts[0], std::stoi(parts[1]), std::stoi(parts[2]), parts[3]});
  }
  return entries;
}

}  // namespace

// @req R-SCENE-3 R-SCENE-4 R-SCENE-5 R-SCENE-6 R-SCENE-10 R-SCENE-11 R-CLI-2
// Every corpus file is refused with its exit status, a message naming the file and (where the
// fault has one) the line, and the expected fragment (key, value, what was expected).
TEST(BadScenes, CorpusIsRefusedWithItsMessage) {
  const std::vector<Entry> entries = manifest();
  ASSERT_GE(entries.size(), 30U) << "the corpus must hold at least 30 malformed scenes";
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(kCorpus)) {
    files += e.path().extension() == ".toml" ? 1U : 0U;
  }
  EXPECT_EQ(files, entries.size()) << "every corpus file must be listed in MANIFEST";
  for (const Entry& e : entries) {
    SCOPED_TRACE(e.file);
    const auto r = run_flexb({"scene-check", e.file}, kCorpus);
    EXPECT_EQ(r.status, e.status) << r.err;
    EXPECT_TRUE(r.out.empty()) << "a refused scene prints no resolved scene: " << r.out;
    EXPECT_NE(r.err.find(e.fragment), std::string::npos)
        << "message \"" << r.err << "\" lacks \"" << e.fragment << "\"";
    const std::string where = e.file + (e.line > 0 ? ":" + std::to_string(e.line) + ":" : ": ");
    EXPECT_NE(r.err.find("flexb: bad scene: " + where), std::string::npos)
        << "message \"" << r.err << "\" does not start with the file and line " << where;
  }
}

// @req R-SCENE-6 R-CLI-2
// A 10 MB file (generated here, not committed) is refused by its size before parsing.
TEST(BadScenes, TenMegabyteFileIsRefused) {
  const fs::path big = fs::path(FLEXB_BINARY_DIR) / "bad-scene-10MB.toml";
  {
    std::ofstream out(big);
    const std::string line = "# " + std::string(97, 'x') + "\n";  // 100 bytes
    for (int i = 0; i < 100000; ++i) {
      out << line;
    }
  }
  ASSERT_EQ(fs::file_size(big), 10000000U);
  const auto r = run_flexb({"scene-check", big.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("(file) = 10000000 bytes; expected a scene of at most 1048576 bytes"),
            std::string::npos)
      << r.err;
  fs::remove(big);
}

// @req R-SCENE-6 R-CLI-2
// A missing file and a directory are bad input (exit 2) with a message naming them.
TEST(BadScenes, MissingFileAndDirectoryAreRefused) {
  const auto missing = run_flexb({"scene-check", "no-such-scene.toml"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("no-such-scene.toml: (file) = not found"), std::string::npos)
      << missing.err;
  const auto dir = run_flexb({"scene-check", kCorpus.string()});
  EXPECT_EQ(dir.status, 2);
  EXPECT_NE(dir.err.find("(file) = not a regular file"), std::string::npos) << dir.err;
}

// @req R-SCENE-6 R-CLI-2
// A scene path that is a symlink loop (a → b → a) is bad input (exit 2) named as a loop that
// cannot be resolved, not as a missing file; a dangling link is still "not found".
TEST(BadScenes, SymlinkLoopIsNamedAsSuch) {
  const fs::path dir = fs::path(FLEXB_BINARY_DIR) / "bad-scene-links";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("loop-b.toml", dir / "loop-a.toml");
  fs::create_symlink("loop-a.toml", dir / "loop-b.toml");
  fs::create_symlink("no-such-target.toml", dir / "dangling.toml");
  const auto loop = run_flexb({"scene-check", (dir / "loop-a.toml").string()});
  EXPECT_EQ(loop.status, 2);
  EXPECT_NE(loop.err.find("loop-a.toml: (file) = a symlink loop (cannot be resolved"),
            std::string::npos)
      << loop.err;
  EXPECT_EQ(loop.err.find("not found"), std::string::npos) << loop.err;
  const auto dangling = run_flexb({"scene-check", (dir / "dangling.toml").string()});
  EXPECT_EQ(dangling.status, 2);
  EXPECT_NE(dangling.err.find("dangling.toml: (file) = not found"), std::string::npos)
      << dangling.err;
  fs::remove_all(dir);
}

// @req R-INPUT-1
// Every command that reads a scene takes --set (repeatable); scene-check prints the override;
// a bad override value exits 2 with the file's message naming the override as its source.
TEST(BadScenes, EveryCommandTakesSet) {
  const std::string scene = (fs::path(FLEXB_SOURCE_DIR) / "scenes/example-retraction.toml").string();
  for (const char* command : {"scene-check", "modes", "run", "stability", "accuracy"}) {
    SCOPED_TRACE(command);
    const auto help = run_flexb({command, "--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--set"), std::string::npos) << help.out;
    std::vector<std::string> args{command, scene, "--set", "axial.L0=-1"};
    if (std::string(command) == "run" || std::string(command) == "accuracy") {
      args.insert(args.end(), {"--out", (fs::path(FLEXB_BINARY_DIR) / "set-unused").string()});
    }
    const auto bad = run_flexb(args);
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("flexb: bad scene: --set axial.L0=-1: axial.L0 = -1; expected a finite "
                           "number in [1e-12, 10000] m"),
              std::string::npos)
        << bad.err;
  }
  const auto ok = run_flexb({"scene-check", scene, "--set", "axial.v=-0.2", "--set", "tip.mass=0.01"});
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("v = -0.2\n"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("mass = 0.01\n"), std::string::npos) << ok.out;
}

// @req R-INPUT-2
// Outputs never replace the scene (stability --loci S, run --plot=S, accuracy --plot=S: exit 2,
// the scene unchanged); --out "" is refused; an unknown command is named as such; `flexb help`
// prints the help; modes takes -q as every analysis command does.
TEST(BadScenes, OutputsNeverReplaceTheInputAndCommandWordsAreChecked) {
  const fs::path dir = fs::path(FLEXB_BINARY_DIR) / "outputs-vs-input";
  fs::create_directories(dir);
  const fs::path scene = dir / "s.toml";
  fs::copy_file(fs::path(FLEXB_SOURCE_DIR) / "scenes/ch5-table5.1-n2.toml", scene,
                fs::copy_options::overwrite_existing);
  const auto size = fs::file_size(scene);
  const auto loci = run_flexb({"stability", scene.string(), "--loci", scene.string()});
  EXPECT_EQ(loci.status, 2) << loci.err;
  EXPECT_NE(loci.err.find("--loci"), std::string::npos) << loci.err;
  const auto plot = run_flexb({"run", scene.string(), "--out", (dir / "d").string(),
                               "--plot=" + scene.string()});
  EXPECT_EQ(plot.status, 2) << plot.err;
  EXPECT_NE(plot.err.find("--plot"), std::string::npos) << plot.err;
  EXPECT_EQ(fs::file_size(scene), size);
  const auto empty = run_flexb({"run", scene.string(), "--out", ""});
  EXPECT_EQ(empty.status, 2) << empty.err;
  const auto unknown = run_flexb({"frobnicate", scene.string()});
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("unknown command \"frobnicate\""), std::string::npos) << unknown.err;
  const auto help = run_flexb({"help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("scene-check"), std::string::npos) << help.out;
  const auto quiet = run_flexb({"modes", "-q", scene.string()});
  EXPECT_EQ(quiet.status, 0) << quiet.err;
}
