// Benchmarks of the stability analysis (speed targets NFR-STAB-1, NFR-STAB-2, NFR-STAB-3).
// Run: build/release/bench/bench_stability --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "stability_analysis/families.hpp"
#include "stability_analysis/stability_analysis.hpp"

#include <benchmark/benchmark.h>

namespace {

constexpr double kRhoA = 0.018389;  // kg/m (SRS Sec. 5.3.1 beam data)
constexpr double kEI = 0.098288;    // N·m²

flexb::stab::FrozenFamily family(const int n) {
  const flexb::dyn::BeamSystem beam{flexb::db::Model(flexb::db::protruding_beam_spec(n, kRhoA, kEI))};
  return flexb::stab::fixed_length_family(beam, 1.0, flexb::stab::Direction::extrusion, 0.0, kRhoA,
                                          kEI);
}

// One frozen eigen-analysis of the n-element beam: M, C_eq, K_eq at U = 5, D (5.4), balanced,
// and its 4n eigenvalues.
void frozen_eigen_analysis(benchmark::State& state, const int n) {
  const flexb::stab::FrozenFamily f = family(n);
  flexb::dyn::SystemMatrices s;
  double U = 5.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(U);
    f(U, s);
    const flexb::stab::FrozenSpectrum r = flexb::stab::frozen_eigenvalues(s);
    benchmark::DoNotOptimize(r.eigenvalues.data());
  }
}

// The ten-element beam (D is 40 × 40). Target ≤ 300 µs.
void BM_FrozenEigenAnalysis10(benchmark::State& state) { frozen_eigen_analysis(state, 10); }

// Every critical value of Table 5.1 for 2, 4 and 10 elements: three full tracked sweeps with
// every value root-found. Target ≤ 0.5 s in all.
void BM_Table5_1AllCriticalValues(benchmark::State& state) {
  const std::vector<std::pair<int, double>> cases{{2, 33.0}, {4, 36.0}, {10, 37.0}};
  std::vector<flexb::stab::FrozenFamily> families;
  families.reserve(cases.size());
  for (const auto& c : cases) {
    families.push_back(family(c.first));
  }
  for (auto _ : state) {
    std::size_t found = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      flexb::stab::SweepOptions o;
      o.U_end = cases[i].second;
      o.step = 0.1;
      found += flexb::stab::analyse(families[i], o).critical.size();
    }
    benchmark::DoNotOptimize(found);
  }
}

// The forty-element beam (D is 160 × 160): the unit of cost of the sweep below.
void BM_FrozenEigenAnalysis40(benchmark::State& state) { frozen_eigen_analysis(state, 40); }

// What `flexb stability` does with Table 5.1's scene at 40 elements: the tracked sweep of U from 0
// to 37 with the command's step (0.25) and modes (3), every critical value root-found to 1e-12,
// and the static values (det K_eq on 20 samples per unit of U). Counters: the eigen-analyses of
// D the sweep made and the critical values found (12), independent of the machine's load.
void BM_Table5_1Sweep40(benchmark::State& state) {
  const flexb::stab::FrozenFamily f = family(40);
  long solves = 0;
  long near = 0;
  std::size_t found = 0;
  for (auto _ : state) {
    flexb::stab::SweepOptions o;
    o.U_end = 37.0;
    o.step = 0.25;
    o.tolerance = 1e-12;
    const flexb::stab::StabilityResult r = flexb::stab::analyse(f, o);
    const std::vector<double> statics =
        flexb::stab::static_critical_values(f, 0.0, 37.0, 740, 1e-12);
    solves = r.eigen_solves;
    near = r.near_solves;
    found = r.critical.size() + statics.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["eigen_solves"] = static_cast<double>(solves);
  state.counters["near_solves"] = static_cast<double>(near);
  state.counters["values"] = static_cast<double>(found);
}

}  // namespace

// @req NFR-STAB-1
BENCHMARK(BM_FrozenEigenAnalysis10)->Unit(benchmark::kMicrosecond);
// @req NFR-STAB-2
BENCHMARK(BM_Table5_1AllCriticalValues)->Unit(benchmark::kMillisecond);
// @req NFR-STAB-3
BENCHMARK(BM_FrozenEigenAnalysis40)->Unit(benchmark::kMillisecond);
// @req NFR-STAB-3
BENCHMARK(BM_Table5_1Sweep40)->Unit(benchmark::kMillisecond)->Iterations(1);
