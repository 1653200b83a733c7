// Benchmarks of the nested beam of Sec. 4.3 (24 DOFs: 4 + 4 + 4 + 4 elements, Fig. 4.20),
// NFR-NEST-1. Run: build/release/bench/bench_nested --benchmark_repetitions=5
//                  --benchmark_report_aggregates_only=true
// Envelopes: the stiff section inferred from Table 5.3 (docs/nested-envelope-fit.md).
#include "data_base/data_base.hpp"
#include "data_base/nested.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "time_integration/time_integration.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

namespace db = flexb::db;
namespace integ = flexb::integ;
namespace la = flexb::la;

constexpr double kInterval = 0.01;  // s, tip samples

/// Simulation 1's profile through the stiff envelope, root force; damped: (5.13).
db::Model stiff_nested(const bool damped) {
  db::NestedSpec n;
  n.support = db::EnvelopeSupport::simply_supported;
  n.beam = {0.018389, 0.098288};
  n.envelope = {0.326, 63.5};
  n.envelope_length = 0.3;
  n.beam_length = 1.7;
  db::ModelSpec s = db::nested_beam_spec(n);
  s.cause = db::Cause::root_force;
  s.effects.axial_load = true;
  if (damped) {
    s.damping.kind = db::DampingKind::yuh_young;
    s.effects.physical_damping = true;
  }
  s.profile = flexb::kin::smooth_ramp(0.35, 0.7, 1.2, false);
  return db::Model(s);
}


struct Sampled {
  std::vector<double> y;  ///< both tips at every kInterval (cubic Hermite between steps), m
  double cpu = 0.0;       ///< s
  long steps = 0;
};

Sampled sampled_run(const db::Model& model, const integ::Options& o) {
  const flexb::dyn::BeamSystem system{model};
  const std::array<la::Index, 2> dof{model.free_dof(model.node_dof(model.tip_node(), 0)),
                                     model.free_dof(model.node_dof(0, 0))};
  const la::Vector y0 =
      flexb::dyn::tip_load_shape(model, 0.35, 0.024, {model.tip_node(), 0});  // both tips
  Sampled out;
  std::array<double, 2> yp{y0(dof[0]), y0(dof[1])};
  std::array<double, 2> vp{0.0, 0.0};
  double t0 = 0.0;
  long k = 0;
  const auto r = integ::integrate(system, y0, la::zeros(model.n_dofs()), o,
                                  [&](const integ::Sample& x) {
    const double t1 = x.state.t;
    for (double next = kInterval * static_cast<double>(k); next <= t1 + 1e-9 * kInterval;
         next = kInterval * static_cast<double>(++k)) {
      const double h = t1 - t0;
      const double u = h > 0.0 ? std::min(1.0, (next - t0) / h) : 1.0;
      for (std::size_t j = 0; j < 2; ++j) {
        const double y1 = x.state.y(dof[j]);
        const double v1 = x.state.v(dof[j]);
        out.y.push_back((1.0 + 2.0 * u) * (1.0 - u) * (1.0 - u) * yp[j] +
                        u * (1.0 - u) * (1.0 - u) * h * vp[j] + u * u * (3.0 - 2.0 * u) * y1 +
                        u * u * (u - 1.0) * h * v1);
      }
    }
    t0 = t1;
    for (std::size_t j = 0; j < 2; ++j) {
      yp[j] = x.state.y(dof[j]);
      vp[j] = x.state.v(dof[j]);
    }
  });
  out.cpu = r.cpu_seconds;
  out.steps = r.steps;
  return out;
}

integ::Options options(const integ::StepControl control, const double parameter) {
  integ::Options o;
  o.t_end = 1.2;
  o.control = control;
  if (control == integ::StepControl::constant) {
    o.dt = parameter;
  } else {
    o.dt = 1e-4;
    o.tolerance = parameter;
  }
  return o;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    m = std::max(m, std::abs(a[i] - b[i]));
  }
  return m;
}

// One Newmark step of the 24-DOF nested beam (stiff envelope, no damping): forming M, C_eq,
// K_eq, the effective matrix, its LU factorisation, the solve, the update.
void BM_NestedStep24(benchmark::State& state) {
  const db::Model model = stiff_nested(false);
  const integ::Options o = options(integ::StepControl::constant, 1e-3);
  long steps = 0;
  for (auto _ : state) {
    const Sampled s = sampled_run(model, o);
    steps += s.steps;
    benchmark::DoNotOptimize(s.y.data());
  }
  state.counters["step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// The CPU time (s) of `method`'s constant step whose error equals `target` (m), interpolated
/// in (log error, log CPU) between the two steps of 16 ms · 2^(−k/4) that bracket it; NaN when
/// none of them reaches it.
double constant_cpu_at(const db::Model& model, const std::vector<double>& reference,
                       const double target, const integ::Method method) {
  double previous_error = 0.0;
  double previous_cpu = 0.0;
  for (int k = 0; k <= 40; ++k) {
    integ::Options o = options(integ::StepControl::constant, 16e-3 * std::pow(2.0, -0.25 * k));
    o.method = method;
    const Sampled c = sampled_run(model, o);
    const double err = max_difference(c.y, reference);
    if (err <= target) {
      if (k == 0) {
        return c.cpu;
      }
      const double w = std::log(previous_error / target) / std::log(previous_error / err);
      return std::exp(std::log(previous_cpu) + w * std::log(c.cpu / previous_cpu));
    }
    previous_error = err;
    previous_cpu = c.cpu;
  }
  return NAN;
}

/// The cheaper of Newmark's and Radau IIA's constant steps at equal error (s).
double best_constant_cpu_at(const db::Model& model, const std::vector<double>& reference,
                            const double target) {
  return std::fmin(constant_cpu_at(model, reference, target, integ::Method::newmark),
                   constant_cpu_at(model, reference, target, integ::Method::radau_iia));
}

// The hard case (Sec. 4.3): the stiff envelope with the thesis's damping (5.13), both tips
// deflected 0.024 m at t = 0. Reference: Richardson extrapolation of Newmark constant steps 1e-4
// and 5e-5 s (its error estimate reported). Each error-controlled run — Newmark (Zienkiewicz–Xie
// estimate) at tolerances 1e-3 and 1e-4, Radau IIA at 1e-3, 1e-4, 1e-5 — against the cheapest
// constant step of equal error (Newmark's or Radau IIA's, best_constant_cpu_at). Counters per
// run: the error (m), the CPU times (s), ratio = error-controlled / constant CPU time.
void BM_NestedStiffEqualAccuracy(benchmark::State& state) {
  const db::Model model = stiff_nested(true);
  const Sampled fine = sampled_run(model, options(integ::StepControl::constant, 5e-5));
  const Sampled coarse = sampled_run(model, options(integ::StepControl::constant, 1e-4));
  std::vector<double> reference(fine.y.size());
  for (std::size_t i = 0; i < reference.size(); ++i) {
    reference[i] = (4.0 * fine.y[i] - coarse.y[i]) / 3.0;
  }
  struct Case {
    const char* tag;
    integ::Method method;
    double tolerance;
  };
  const std::array<Case, 5> cases{{{"_tol1e-3", integ::Method::newmark, 1e-3},
                                   {"_tol1e-4", integ::Method::newmark, 1e-4},
                                   {"_radau_tol1e-3", integ::Method::radau_iia, 1e-3},
                                   {"_radau_tol1e-4", integ::Method::radau_iia, 1e-4},
                                   {"_radau_tol1e-5", integ::Method::radau_iia, 1e-5}}};
  std::array<double, cases.size()> error_m{};
  std::array<double, cases.size()> error_cpu{};
  std::array<double, cases.size()> constant_cpu{};
  for (auto _ : state) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      integ::Options o = options(integ::StepControl::error, cases[i].tolerance);
      o.method = cases[i].method;
      const Sampled e = sampled_run(model, o);
      error_cpu[i] = e.cpu;
      error_m[i] = max_difference(e.y, reference);
      constant_cpu[i] = best_constant_cpu_at(model, reference, error_m[i]);
    }
  }
  state.counters["reference_error_m"] = max_difference(fine.y, coarse.y) / 3.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string tag = cases[i].tag;
    state.counters["error_m" + tag] = error_m[i];
    state.counters["error_cpu_s" + tag] = error_cpu[i];
    state.counters["constant_cpu_s" + tag] = constant_cpu[i];
    state.counters["ratio" + tag] = error_cpu[i] / constant_cpu[i];
  }
}

}  // namespace

// @req NFR-NEST-1
BENCHMARK(BM_NestedStep24);
// @req NFR-NEST-1
BENCHMARK(BM_NestedStiffEqualAccuracy)->Unit(benchmark::kMillisecond)->Iterations(1);
