// Output: plots drawn by tools/plot.py (interfaces/output.md).
#include "output/output.hpp"

#include "contracts/contracts.hpp"

#include <array>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace flexb::out {

const char* to_string(const PlotKind kind) {
  switch (kind) {
    case PlotKind::history:
      return "history";
    case PlotKind::energy:
      return "energy";
    case PlotKind::loci:
      return "loci";
    case PlotKind::work_precision:
      return "work-precision";
    case PlotKind::checks:
      return "checks";
    case PlotKind::run:
      return "run";
    case PlotKind::balances:
      return "balances";
    case PlotKind::sweep_curves:
      return "sweep-curves";
    case PlotKind::sweep_map:
      return "sweep-map";
    case PlotKind::snapshots:
      return "snapshots";
    case PlotKind::animation:
      return "animation";
  }
  return "?";
}

PlotResult plot(const PlotKind kind, const std::filesystem::path& csv,
                const std::filesystem::path& png, const PlotLabels& labels) {
  const std::array<PlotJob, 1> job{PlotJob{kind, csv, png}};
  return plot(job, labels);
}

namespace {

/// tools/plot.py's options for labels (those not empty).
void add_label_options(const PlotLabels& labels, std::vector<std::string>& args) {
  const std::array<std::pair<const char*, std::string>, 4> options{{
      {"--title", labels.title},
      {"--marks", labels.marks.string()},
      {"--x-label", labels.x_label},
      {"--y-unit", labels.y_unit},
  }};
  for (const auto& [name, value] : options) {
    if (!value.empty()) {
      args.emplace_back(name);
      args.push_back(value);
    }
  }
}

}  // namespace

PlotResult plot(const std::span<const PlotJob> jobs, const PlotLabels& labels) {
  require(!jobs.empty(), "out::plot", "jobs.size()", 0.0, "at least one plot");
  const char* from_env = std::getenv("FLEXB_PYTHON");  // NOLINT(concurrency-mt-unsafe): read-only
  const std::string python = from_env != nullptr && *from_env != '\0' ? from_env : FLEXB_PYTHON;
  std::vector<std::string> args{python, FLEXB_PLOT_SCRIPT};
  add_label_options(labels, args);
  for (const auto& j : jobs) {
    args.emplace_back(to_string(j.kind));
    args.push_back(j.csv.string());
    args.push_back(j.png.string());
  }
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (auto& a : args) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);

  std::array<int, 2> fds{};
  if (::pipe(fds.data()) != 0) {
    return {false, "cannot create a pipe for the plotter"};
  }
  posix_spawn_file_actions_t actions{};
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  std::string output;
  std::array<char, 4096> buffer{};
  while (true) {
    const ssize_t n = ::read(fds[0], buffer.data(), buffer.size());
    if (n <= 0) {
      break;
    }
    output.append(buffer.data(), static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (spawned != 0) {
    return {false, "cannot start " + python + " (set FLEXB_PYTHON to a Python 3 with matplotlib)"};
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return {false, "plotting failed: " + output};
  }
  return {true, {}};
}

}  // namespace flexb::out
