// Test support for the flexb command: runs the real binary (FLEXB_EXE) as a subprocess and
// captures its exit status, standard output and standard error (through files, so neither
// stream can block the other). gcov records the subprocess's coverage (same build tree).
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;  // NOLINT: POSIX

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
  std::vector<std::string> argv_s{FLEXB_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::filesystem::path previous = std::filesystem::current_path();
  if (!cwd.empty()) {
    std::filesystem::current_path(cwd);
  }
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  if (!cwd.empty()) {
    std::filesystem::current_path(previous);
  }
  posix_spawn_file_actions_destroy(&actions);
  FlexbRun r;
  if (spawned != 0) {
    r.err = "cannot start " + argv_s[0];
    return r;
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace flexb::testing
