// Benchmarks of the output module (speed target NFR-OUT-1).
// Run: build/release/bench/bench_output --benchmark_repetitions=5
//      (add --benchmark_report_aggregates_only=true for the medians only)
#include "output/output.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>

namespace out = flexb::out;

namespace {

// One row of history.csv's shape through the CsvWriter into an std::ofstream as AtomicFile
// opens it (to /dev/null: the formatting and the stream's buffering, not the disk): t, L, tip_y,
// energy, dt, error_estimate as a constant-step run of test case 1 writes them — t = k Δt
// (Δt = 1e-4 s, integrate's t_0 + (n+1)Δt), L = 0.525 − 0.1145 t, the tip, the energy and the
// estimate with all 17 digits significant, dt short. Target ≤ 0.2 µs per row.
void BM_HistoryRow(benchmark::State& state) {
  std::ofstream file("/dev/null", std::ios::binary | std::ios::trunc);
  out::CsvWriter csv(file, {"t", "L", "tip_y", "energy", "dt", "error_estimate"});
  constexpr double kDt = 1e-4;  // s
  long k = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(++k) * kDt;
    const double c = std::cos(31.4 * t);
    csv.row({t, 0.525 - 0.1145 * t, 0.01 * c, 1.2345678901234567e-3 * (1.0 + c * c), kDt,
             3.3e-9 * c});
  }
  benchmark::DoNotOptimize(csv.rows());
}

}  // namespace

// @req NFR-OUT-1
BENCHMARK(BM_HistoryRow);
