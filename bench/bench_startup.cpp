// Benchmark of the command's start-up (speed target NFR-CLI-1).
// Run: build/release/bench/bench_startup --benchmark_repetitions=5
//      (add --benchmark_report_aggregates_only=true for the medians only)
#include <benchmark/benchmark.h>

#include "child_process.hpp"

#include <cstdlib>
#include <string>

namespace {

using flexb::bench::children_cpu;
using flexb::bench::run_child;

/// Spawns argv once per iteration; the counter "cpu_ms" is the children's CPU time (user +
/// system, getrusage) per run: the process's own cost, not the spawning's.
void time_children(benchmark::State& state, char** argv) {
  const double cpu0 = children_cpu();
  long runs = 0;
  for (auto _ : state) {
    if (const char* error = run_child(argv); *error != '\0') {
      state.SkipWithError(error);
      break;
    }
    ++runs;
  }
  state.counters["cpu_ms"] = runs > 0 ? 1e3 * (children_cpu() - cpu0) / static_cast<double>(runs) : 0.0;
}

// `flexb --version` start to exit (the dynamic loader, the libraries' static initialisation,
// the command line's construction), its standard output to /dev/null. Target ≤ 2 ms of the
// child's CPU. FLEXB_STARTUP_BINARY in the environment names another flexb to time (a build
// before a change, for the comparison).
void BM_FlexbVersion(benchmark::State& state) {
  const char* other = std::getenv("FLEXB_STARTUP_BINARY");
  std::string binary = other != nullptr ? other : FLEXB_BINARY;
  std::string version = "--version";
  char* argv[] = {binary.data(), version.data(), nullptr};
  time_children(state, argv);
}

// The floor beside it: /bin/true (a C program: the dynamic loader and the C library only), timed
// the same way, so that a median of BM_FlexbVersion taken on a loaded machine can be read
// against what any process costs there at the same time.
void BM_BinTrue(benchmark::State& state) {
  std::string binary = "/bin/true";
  char* argv[] = {binary.data(), nullptr};
  time_children(state, argv);
}

}  // namespace

// @req NFR-CLI-1
BENCHMARK(BM_FlexbVersion)->Unit(benchmark::kMillisecond);
// @req NFR-CLI-1
BENCHMARK(BM_BinTrue)->Unit(benchmark::kMillisecond);
