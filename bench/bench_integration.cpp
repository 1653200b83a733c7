// Benchmarks of the time integration (issue 5 speed targets, NFR-INT-1, NFR-INT-2).
// Run: build/release/bench/bench_integration --benchmark_repetitions=5
//      (add --benchmark_report_aggregates_only=true for the medians only)
#include "invariants/invariants.hpp"
#include "time_integration/time_integration.hpp"
#include "verification_catalogue/beam_runs.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace verify = flexb::verify;
namespace integ = flexb::integ;

namespace {

/// 1000 constant steps of the 4-element beam (test case 1's profile, root force, no damping)
/// per iteration with the given method; the counter "step" is the time per step.
void constant_steps(benchmark::State& state, const integ::Method method) {
  verify::BeamCase c = verify::yuh_young_test_case(1, false);
  const flexb::db::Model model = verify::make_model(c);
  const flexb::dyn::BeamSystem sys(model);
  const flexb::la::Vector y0 = verify::initial_deflection(c, model);
  const flexb::la::Vector v0 = flexb::la::zeros(model.n_dofs());
  integ::Options o = verify::thesis_options(c);
  o.method = method;
  o.control = integ::StepControl::constant;
  o.dt = 1e-4;
  o.t_end = 0.1;  // 1000 steps
  long steps = 0;
  for (auto _ : state) {
    const integ::Summary s = integ::integrate(sys, y0, v0, o);
    steps += s.steps;
    benchmark::DoNotOptimize(s.final_state.y.data());
  }
  state.counters["step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate |
                                                         benchmark::Counter::kInvert);
}

// One Newmark step of the 4-element beam: forming M, C_eq, K_eq at t + Δt, the effective
// matrix, its LU factorisation, the solve, the update. Target ≤ 2 µs.
void BM_NewmarkStep4(benchmark::State& state) { constant_steps(state, integ::Method::newmark); }

// One generalised-α step (ρ∞ = 0.8, the default) of the same beam: the same work as Newmark
// plus the α_m M Ÿ_n term, the matrices formed at t_{n+1−α_f}. Same target as Newmark's step.
void BM_GeneralizedAlphaStep4(benchmark::State& state) {
  constant_steps(state, integ::Method::generalized_alpha);
}

// Yuh–Young test case 1 as App. C ran it: 4 elements, J_cr = 1e-5, Δt_0 = 1e-6 s, Yuh–Young's
// modal damping (an eigen-solve per step for ω1, ω2), start to finish. Target ≤ 10 ms.
void BM_YuhYoungTestCase1(benchmark::State& state) {
  const verify::BeamCase c = verify::yuh_young_test_case(1, true);
  const integ::Options o = verify::thesis_options(c);
  for (auto _ : state) {
    const verify::RunResult r = verify::run_case(c, o);
    benchmark::DoNotOptimize(r.summary.steps);
  }
}

/// The tip deflection at t = k·0.01 s (cubic Hermite between accepted steps, from y and ẏ).
std::vector<double> sampled_tip(const verify::BeamCase& c, const integ::Options& options,
                                long& steps) {
  const flexb::db::Model model = verify::make_model(c);
  const flexb::dyn::BeamSystem sys(model);
  const flexb::la::Index tip = model.free_dof(model.node_dof(model.tip_node(), 0));
  const flexb::la::Vector y0 = verify::initial_deflection(c, model);
  std::vector<double> out;
  double t0 = 0.0;
  double y_prev = y0(tip);
  double v_prev = 0.0;
  double next = 0.0;
  const integ::Summary s = integ::integrate(
      sys, y0, flexb::la::zeros(model.n_dofs()), options, [&](const integ::Sample& x) {
        const double t1 = x.state.t;
        const double y1 = x.state.y(tip);
        const double v1 = x.state.v(tip);
        while (next <= t1 + 1e-12) {
          const double h = t1 - t0;
          const double u = h > 0.0 ? (next - t0) / h : 1.0;
          const double h00 = 2 * u * u * u - 3 * u * u + 1;
          const double h10 = u * u * u - 2 * u * u + u;
          const double h01 = -2 * u * u * u + 3 * u * u;
          const double h11 = u * u * u - u * u;
          out.push_back(h00 * y_prev + h10 * h * v_prev + h01 * y1 + h11 * h * v1);
          next += 0.01;
        }
        t0 = t1;
        y_prev = y1;
        v_prev = v1;
      });
  steps = s.steps;
  return out;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    e = std::max(e, std::abs(a[i] - b[i]));
  }
  return e;
}

// At equal accuracy (max tip error against a converged reference, Δt = 2e-6 s), the steps of
// the error-controlled Newmark against the jerk rule (J_cr = 1e-5) on test case 1 (damped):
// the tolerance is bisected (in log) until the error matches the jerk run's within 10 %. The
// counters report both step counts and their ratio (error / jerk).
void BM_ErrorVsJerkStepRatio(benchmark::State& state) {
  const verify::BeamCase c = verify::yuh_young_test_case(1, true);
  integ::Options ref = verify::thesis_options(c);
  ref.control = integ::StepControl::constant;
  ref.dt = 2e-6;
  long ref_steps = 0;
  const std::vector<double> reference = sampled_tip(c, ref, ref_steps);
  long jerk_steps = 0;
  const double jerk_error =
      max_difference(sampled_tip(c, verify::thesis_options(c), jerk_steps), reference);
  double lo = -10.0;
  double hi = -2.0;
  long error_steps = 0;
  double error_error = 0.0;
  integ::Options e = verify::thesis_options(c);
  e.control = integ::StepControl::error;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    e.tolerance = std::pow(10.0, mid);
    error_error = max_difference(sampled_tip(c, e, error_steps), reference);
    if (std::abs(error_error / jerk_error - 1.0) < 0.1) {
      break;
    }
    (error_error > jerk_error ? hi : lo) = mid;
  }
  for (auto _ : state) {
    long s = 0;
    benchmark::DoNotOptimize(sampled_tip(c, e, s));
  }
  state.counters["jerk_steps"] = static_cast<double>(jerk_steps);
  state.counters["error_steps"] = static_cast<double>(error_steps);
  state.counters["ratio"] = static_cast<double>(error_steps) / static_cast<double>(jerk_steps);
  state.counters["jerk_error_m"] = jerk_error;
  state.counters["error_error_m"] = error_error;
  state.counters["tolerance"] = e.tolerance;
}

}  // namespace

// @req NFR-INT-1
BENCHMARK(BM_NewmarkStep4);
// @req NFR-INT-1
BENCHMARK(BM_GeneralizedAlphaStep4);
// @req NFR-INT-1
BENCHMARK(BM_YuhYoungTestCase1)->Unit(benchmark::kMillisecond);
// @req NFR-INT-2
BENCHMARK(BM_ErrorVsJerkStepRatio)->Unit(benchmark::kMillisecond)->Iterations(1);
