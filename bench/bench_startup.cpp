// Benchmark of the command's start-up (speed target NFR-CLI-1).
// Run: build/release/bench/bench_startup --benchmark_repetitions=5
//      (add --benchmark_report_aggregates_only=true for the medians only)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace {

/// User + system CPU seconds of the waited-for children so far.
double children_cpu() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// `flexb --version` start to exit (the dynamic loader, the libraries' static initialisation,
// the command line's construction), its standard output to /dev/null. The counter "cpu" is the
// child's CPU time (user + system, getrusage) per run: the process's own cost, not the
// spawning's. Target ≤ 2 ms. FLEXB_STARTUP_BINARY in the environment names another flexb to
// time (a build before a change, for the comparison).
void BM_FlexbVersion(benchmark::State& state) {
  const char* other = std::getenv("FLEXB_STARTUP_BINARY");
  std::string binary = other != nullptr ? other : FLEXB_BINARY;
  std::string version = "--version";
  char* argv[] = {binary.data(), version.data(), nullptr};
  const char* arg0 = binary.c_str();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  const double cpu0 = children_cpu();
  long runs = 0;
  for (auto _ : state) {
    pid_t pid = 0;
    if (posix_spawn(&pid, arg0, &actions, nullptr, argv, environ) != 0) {
      state.SkipWithError("posix_spawn failed");
      break;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("flexb --version failed");
      break;
    }
    ++runs;
  }
  posix_spawn_file_actions_destroy(&actions);
  state.counters["cpu_ms"] = runs > 0 ? 1e3 * (children_cpu() - cpu0) / static_cast<double>(runs) : 0.0;
}

}  // namespace

// @req NFR-CLI-1
BENCHMARK(BM_FlexbVersion)->Unit(benchmark::kMillisecond);
