// Time integration: method "auto" (target.hpp; R-INT-23, docs/integrators.md).
#include "time_integration/target.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <ctime>
#include <utility>
#include <vector>

namespace flexb::integ::detail {

namespace {

/// The smallest relative tolerance a check level goes to: Radau IIA's internal tolerance
/// tol^{4/5} is then 4e-11, near the round-off of an order-5 step of a stiff system.
/// (Below 1e-10 the scene reader's target range does not reach: kTargetRelativeMin.)
constexpr double kToleranceFloor = 1e-13;
/// Each check run at the tolerance / √10: a level costs about 10^(1/10) = 1.26× the steps
/// (order 5), and the error falls by about √10 (R-INT-22's error ∝ tol).
const double kLevelRatio = std::sqrt(10.0);
/// With the error ∝ tol, the coarser run's error is its difference from the finer one times
/// r / (r − 1) (Richardson's extrapolation in the tolerance).
const double kRichardson = kLevelRatio / (kLevelRatio - 1.0);

/// A row of a run, kept until the run is the one delivered.
struct KeptRow {
  State state;
  double dt;
  double error_estimate;
  long steps;
};

struct KeptRun {
  Summary summary;
  std::vector<KeptRow> rows;
};

KeptRun run_kept(const dyn::SecondOrderSystem& system, const la::Vector& y0, const la::Vector& v0,
                 const Options& o, const Observable& observable) {
  KeptRun r;
  const Sink keep = [&r](const Sample& s) {
    r.rows.push_back(KeptRow{s.state, s.dt, s.error_estimate, s.steps});
  };
  r.summary = integrate_method(system, y0, v0, o, keep, observable);
  return r;
}

/// |a's row − b at its time| at the DOFs (all when dofs is empty), b the quintic Hermite
/// interpolant of (Y, Ẏ, Ÿ) at its rows p, q around t (error O(h⁶), as Radau IIA's own rows;
/// exact at a common row time).
double row_difference(const KeptRow& r, const KeptRow& p, const KeptRow& q,
                      const std::vector<la::Index>& dofs) {
  const double h = q.state.t - p.state.t;
  const double s = h > 0.0 ? std::clamp((r.state.t - p.state.t) / h, 0.0, 1.0) : 1.0;
  const double s3 = s * s * s;
  const double s4 = s3 * s;
  const double s5 = s4 * s;
  // The quintic Hermite basis on [0, 1]: values, slopes and curvatures at both ends.
  const double w0 = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5;
  const double w1 = (s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5) * h;
  const double w2 = 0.5 * (s * s - 3.0 * s3 + 3.0 * s4 - s5) * h * h;
  const double w3 = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
  const double w4 = (-4.0 * s3 + 7.0 * s4 - 3.0 * s5) * h;
  const double w5 = 0.5 * (s3 - 2.0 * s4 + s5) * h * h;
  double worst = 0.0;
  const auto at = [&](const la::Index d) {
    const double yb = w0 * p.state.y(d) + w1 * p.state.v(d) + w2 * p.state.a(d) +
                      w3 * q.state.y(d) + w4 * q.state.v(d) + w5 * q.state.a(d);
    worst = std::max(worst, std::abs(r.state.y(d) - yb));
  };
  if (dofs.empty()) {
    for (la::Index d = 0; d < r.state.y.size(); ++d) {
      at(d);
    }
  } else {
    std::for_each(dofs.begin(), dofs.end(), at);
  }
  return worst;
}

/// The largest difference over a's rows between a and b (b interpolated); NaN when b has no
/// row around one of a's.
double difference(const std::vector<KeptRow>& a, const std::vector<KeptRow>& b,
                  const std::vector<la::Index>& dofs) {
  if (b.empty()) {
    return NAN;
  }
  double worst = 0.0;
  std::size_t j = 0;
  for (const KeptRow& r : a) {
    while (j + 1 < b.size() && b[j + 1].state.t < r.state.t) {
      ++j;
    }
    const KeptRow& q = j + 1 < b.size() ? b[j + 1] : b[j];
    if (r.state.t > q.state.t || r.state.t < b[j].state.t) {
      return NAN;
    }
    worst = std::max(worst, row_difference(r, b[j], q, dofs));
  }
  return worst;
}

}  // namespace

Summary integrate_to_target(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                            const la::Vector& v0, const Options& options, const Sink& sink,
                            const Observable& observable) {
  const std::clock_t cpu_start = std::clock();
  const double scale = error_scale(system, y0, options.t_start, options.t_end);
  // A run from rest without loading stays at rest: any tolerance serves (the coarsest).
  const TargetChoice c =
      choose_for_target(options.error_target, scale > 0.0 ? scale : options.error_target);
  Options o = options;
  o.error_target = 0.0;
  o.method = c.method;
  o.control = c.control;
  o.tolerance = c.tolerance;
  KeptRun delivered = run_kept(system, y0, v0, o, observable);
  int runs = 1;
  double estimate = NAN;
  for (int level = 1; level <= kTargetLevels && delivered.summary.status == Status::completed &&
                      o.tolerance / kLevelRatio >= kToleranceFloor;
       ++level) {
    Options finer = o;
    finer.tolerance = o.tolerance / kLevelRatio;
    KeptRun check = run_kept(system, y0, v0, finer, observable);
    ++runs;
    if (check.summary.status != Status::completed) {
      estimate = NAN;
      break;
    }
    estimate = kRichardson * difference(delivered.rows, check.rows, options.target_dofs);
    if (estimate <= kTargetAccept * options.error_target) {
      break;
    }
    // Not met: the finer run is the candidate; the estimate stays that of the pair (an upper
    // estimate of the finer run's error) until a finer check replaces it.
    delivered = std::move(check);
    o = finer;
  }
  if (sink) {
    for (const KeptRow& r : delivered.rows) {
      sink(Sample{r.state, r.dt, r.error_estimate, r.steps});
    }
  }
  Summary s = std::move(delivered.summary);
  s.method = o.method;
  s.control = o.control;
  s.tolerance = o.tolerance;
  s.error_scale = scale;
  s.target_runs = runs;
  s.target_estimate = estimate;
  s.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return s;
}

}  // namespace flexb::integ::detail
