// Benchmarks of the time integration (speed targets NFR-INT-1, NFR-INT-2).
// Run: build/release/bench/bench_integration --benchmark_repetitions=5
//      (add --benchmark_report_aggregates_only=true for the medians only)
#include "invariants/invariants.hpp"
#include "time_integration/time_integration.hpp"
#include "verification_catalogue/beam_runs.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace verify = flexb::verify;
namespace integ = flexb::integ;

namespace {

/// Constant steps (Δt = 1e-4 s) of test case 1's beam with the given elements, method and
/// damping per iteration; the counter "step" is the CPU time per step. 1000 steps for ≤ 16
/// elements, 400 at 64 and 200 at 256 (the start-up's dense LU of M amortised).
void constant_steps(benchmark::State& state, const integ::Method method, const bool damped,
                    const int elements) {
  verify::BeamCase c = verify::yuh_young_test_case(1, damped, elements);
  const flexb::db::Model model = verify::make_model(c);
  const flexb::dyn::BeamSystem sys(model);
  const flexb::la::Vector y0 = verify::initial_deflection(c, model);
  const flexb::la::Vector v0 = flexb::la::zeros(model.n_dofs());
  integ::Options o = verify::thesis_options(c);
  o.method = method;
  o.control = integ::StepControl::constant;
  o.dt = 1e-4;
  o.t_end = elements <= 16 ? 0.1 : (elements <= 64 ? 0.04 : 0.02);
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

void constant_steps(benchmark::State& state, const integ::Method method) {
  constant_steps(state, method, false, 4);
}

// One Newmark step of the 4-element beam: forming M, C_eq, K_eq at t + Δt, the effective
// matrix, its LU factorisation, the solve, the update. Target ≤ 2 µs (NFR-INT-1), ≤ 0.3 µs
// (NFR-INT-5).
void BM_NewmarkStep4(benchmark::State& state) { constant_steps(state, integ::Method::newmark); }

// One generalised-α step (ρ∞ = 0.8, the default) of the same beam: the same work as Newmark
// plus the α_m M Ÿ_n term, the matrices formed at t_{n+1−α_f}. Same target as Newmark's step.
void BM_GeneralizedAlphaStep4(benchmark::State& state) {
  constant_steps(state, integ::Method::generalized_alpha);
}

// One Newmark step of test case 1 with Yuh–Young's damping refitted each instant (4.2), (5.13):
// the same work plus C_p = α_c M + β_c K element by element.
void BM_NewmarkStep4Damped(benchmark::State& state) {
  constant_steps(state, integ::Method::newmark, true, 4);
}

// One Newmark step at state.range(0) elements (16, 64, 256): the scaling of the step with the
// mesh; the effective matrix is banded (kl = ku = 3) and factorised by the fixed-band LU above
// 8 elements (la::StepSolver), and M, C, K and the effective matrix are in band storage
// (la::BandMatrix, dyn::BandedSystemMatrices). Target (NFR-INT-4): the 64-element step ≤ 20×
// the 4-element one.
void BM_NewmarkStepElements(benchmark::State& state) {
  constant_steps(state, integ::Method::newmark, false, static_cast<int>(state.range(0)));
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

// At equal accuracy — the max tip error (samples every 10 ms) against a converged reference
// (Richardson extrapolation of constant-step runs, h = 5e-4 s, verify::converged_tip_reference;
// its own error estimate is reported) — the steps of the error-controlled Newmark against the
// jerk rule (J_cr = 1e-5) on test case 1 (damped). The error-controlled steps at exactly the jerk
// run's error are interpolated in (log error, log steps) between the two tolerances of the
// quarter-decade sequence that bracket it (verify::work_at_error); the constant step likewise,
// for comparison. Counters: steps, errors, ratio = error-controlled / jerk steps.
void BM_ErrorVsJerkStepRatio(benchmark::State& state) {
  constexpr double kInterval = 0.01;  // s
  const verify::BeamCase c = verify::yuh_young_test_case(1, true);
  const verify::TipReference reference = verify::converged_tip_reference(c, 5e-4, kInterval);
  const verify::TipSamples jerk = verify::sampled_tip(c, verify::thesis_options(c), kInterval);
  const double jerk_error = verify::max_difference(jerk.tip, reference.tip);
  std::vector<double> tolerances;
  std::vector<double> steps;
  for (int k = 8; k <= 28; ++k) {
    tolerances.push_back(std::pow(10.0, -0.25 * k));  // 1e-2 … 1e-7
    steps.push_back(0.01 * std::pow(2.0, -0.25 * (k - 8)));  // 10 ms … 0.3 ms
  }
  const auto error_run = [&](const double tol) {
    integ::Options o = verify::thesis_options(c);
    o.control = integ::StepControl::error;
    o.tolerance = tol;
    return verify::sampled_tip(c, o, kInterval);
  };
  const auto constant_run = [&](const double dt) {
    integ::Options o = verify::thesis_options(c);
    o.control = integ::StepControl::constant;
    o.dt = dt;
    return verify::sampled_tip(c, o, kInterval);
  };
  verify::WorkAtError error_work{};
  verify::WorkAtError constant_work{};
  for (auto _ : state) {
    error_work = verify::work_at_error(error_run, tolerances, reference.tip, jerk_error);
    constant_work = verify::work_at_error(constant_run, steps, reference.tip, jerk_error);
  }
  const auto jerk_steps = static_cast<double>(jerk.summary.steps);
  state.counters["jerk_steps"] = jerk_steps;
  state.counters["jerk_error_m"] = jerk_error;
  state.counters["reference_error_m"] = reference.error_estimate;
  state.counters["error_steps"] = error_work.steps;
  state.counters["ratio"] = error_work.steps / jerk_steps;
  state.counters["constant_steps"] = constant_work.steps;
  state.counters["constant_ratio"] = constant_work.steps / jerk_steps;
}

/// Yuh–Young test case 1 as the integrators' accuracy is compared on it: 4 elements, the modal
/// damping refitted each instant, the static tip-load shape of 0.01 m, t ∈ [0, 1.4] s.
verify::BeamCase test_case_1() {
  verify::BeamCase c = verify::yuh_young_test_case(1, true);
  c.tip_deflection = 0.01;
  return c;
}

constexpr double kGrid = 1e-3;  // s: the tip is compared on this grid

/// The reference tip on the 1 ms grid: Radau IIA with the constant step 1e-4 s (its error,
/// estimated from the run at 2e-4 s as |R(h) − R(2h)|/(2⁵ − 1), is reported by
/// BM_RadauTestCase1 as reference_error_m).
struct RadauReference {
  std::vector<double> tip;
  double error = 0.0;
};
const RadauReference& radau_reference() {
  static const RadauReference ref = [] {
    const verify::BeamCase c = test_case_1();
    integ::Options o = verify::thesis_options(c);
    o.method = integ::Method::radau_iia;
    o.control = integ::StepControl::constant;
    o.output_interval = kGrid;
    o.dt = 1e-4;
    const verify::TipSamples fine = verify::sampled_tip(c, o, kGrid);
    o.dt = 2e-4;
    const verify::TipSamples coarse = verify::sampled_tip(c, o, kGrid);
    return RadauReference{fine.tip, verify::max_difference(fine.tip, coarse.tip) / 31.0};
  }();
  return ref;
}

/// One error-controlled run of test case 1 per iteration (no sink: the solver's own work) with
/// method and tolerance 10^(−range(0)); counters: steps, rejected steps and the max tip error on
/// the 1 ms grid (a separate run with output_interval = 1 ms) against radau_reference().
void error_controlled_case_1(benchmark::State& state, const integ::Method method) {
  const verify::BeamCase c = test_case_1();
  integ::Options o = verify::thesis_options(c);
  o.method = method;
  o.control = integ::StepControl::error;
  o.tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  integ::Options sampled = o;
  sampled.output_interval = kGrid;
  const verify::TipSamples tip = verify::sampled_tip(c, sampled, kGrid);
  const RadauReference& ref = radau_reference();
  const flexb::db::Model model = verify::make_model(c);
  const flexb::dyn::BeamSystem sys(model);
  const flexb::la::Vector y0 = verify::initial_deflection(c, model);
  const flexb::la::Vector v0 = flexb::la::zeros(model.n_dofs());
  integ::Summary s;
  for (auto _ : state) {
    s = integ::integrate(sys, y0, v0, o);
    benchmark::DoNotOptimize(s.final_state.y.data());
  }
  state.counters["steps"] = static_cast<double>(s.steps);
  state.counters["rejected"] = static_cast<double>(s.rejected);
  state.counters["error_m"] = verify::max_difference(tip.tip, ref.tip);
  state.counters["reference_error_m"] = ref.error;
}

// Radau IIA (order 5) with its own error estimate on test case 1, tolerances 1e-2 … 1e-9: the
// tip errors 1e-4 … 1e-9 m (R-INT-22, NFR-INT-20).
void BM_RadauTestCase1(benchmark::State& state) {
  error_controlled_case_1(state, integ::Method::radau_iia);
}

// Newmark (1/4, 1/2) with the Zienkiewicz–Xie error control on the same case, tolerances
// 1e-3 … 1e-9.
void BM_NewmarkErrorTestCase1(benchmark::State& state) {
  error_controlled_case_1(state, integ::Method::newmark);
}

}  // namespace

// @req NFR-INT-1 NFR-INT-5
BENCHMARK(BM_NewmarkStep4);
// @req NFR-INT-1
BENCHMARK(BM_GeneralizedAlphaStep4);
// @req NFR-INT-1 NFR-INT-5
BENCHMARK(BM_NewmarkStep4Damped);
// @req NFR-INT-4
BENCHMARK(BM_NewmarkStepElements)->Arg(16)->Arg(64)->Arg(256);
// @req NFR-INT-1
BENCHMARK(BM_YuhYoungTestCase1)->Unit(benchmark::kMillisecond);
// @req NFR-INT-2
BENCHMARK(BM_ErrorVsJerkStepRatio)->Unit(benchmark::kMillisecond)->Iterations(1);
// @req NFR-INT-20
BENCHMARK(BM_RadauTestCase1)->DenseRange(2, 9)->Unit(benchmark::kMillisecond);
// @req NFR-INT-20
BENCHMARK(BM_NewmarkErrorTestCase1)->DenseRange(3, 9)->Unit(benchmark::kMillisecond);
