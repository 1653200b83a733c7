// Time integration, internal: the recorder and the step statistics (see recorder.hpp).
#include "time_integration/recorder.hpp"

#include <algorithm>
#include <cmath>

namespace flexb::integ::detail {

void interpolate(const State& before, const State& after, const double t, State& out) {
  const double h = after.t - before.t;
  const double th = h > 0.0 ? std::clamp((t - before.t) / h, 0.0, 1.0) : 1.0;
  const HermiteBasis b = hermite_basis(th);
  out.t = t;
  out.y = b.h00 * before.y + (b.h10 * h) * before.v + b.h01 * after.y + (b.h11 * h) * after.v;
  if (h > 0.0) {
    out.v = (b.d00 / h) * before.y + b.d10 * before.v - (b.d00 / h) * after.y + b.d11 * after.v;
  } else {
    out.v = after.v;
  }
  out.a = (1.0 - th) * before.a + th * after.a;
}

Interpolator::Interpolator(const dyn::SecondOrderSystem& system, const la::Index n_dofs)
    : system_(system), lu_(n_dofs), rhs_(la::zeros(n_dofs)),
      at_{0.0, la::zeros(n_dofs), la::zeros(n_dofs), la::zeros(n_dofs)} {}

const State& Interpolator::at(const State& before, const State& after, const double t) {
  interpolate(before, after, t, at_);
  if (!system_.matrices(t, mats_).formed()) {
    return at_;
  }
  rhs_ = mats_.F;
  rhs_.noalias() -= mats_.K * at_.y;
  rhs_.noalias() -= mats_.C * at_.v;
  if (!mats_.M.allFinite() || !rhs_.allFinite()) {
    return at_;
  }
  lu_.factor(mats_.M);
  if (lu_.pivot_status() == la::Status::success) {
    lu_.solve(rhs_, at_.a);  // Eq. (42) at t
  }
  return at_;
}

Recorder::Recorder(const Sink& sink, const Options& options,
                   const dyn::SecondOrderSystem& system)
    : sink_(sink), t0_(options.t_start), interval_(options.output_interval),
      spacing_(options.max_rows > 0
                   ? (options.t_end - options.t_start) / static_cast<double>(options.max_rows)
                   : 0.0),
      interpolator_(system, system.n_dofs()) {}

void Recorder::emit(const State& s, const double h, const double error, const long steps) {
  if (sink_) {
    sink_(Sample{s, h, error, steps});
    ++calls_;
  }
}

void Recorder::start(const State& s) { emit(s, 0.0, 0.0, 0); }

void Recorder::accepted(const State& before, const State& after, const double h,
                        const double error, const long steps, const bool at_end) {
  if (interval_ <= 0.0) {
    // Every step, or (max_rows) the first step end at or past the next multiple of the spacing.
    if (spacing_ <= 0.0 || at_end || after.t >= t0_ + static_cast<double>(next_k_) * spacing_) {
      emit(after, h, error, steps);
      if (spacing_ > 0.0) {
        next_k_ = static_cast<long>(std::floor((after.t - t0_) / spacing_)) + 1;
      }
    }
    return;
  }
  // An output time within round-off of t_end is the end row itself (one row, not two).
  const double slack = 1e-9 * interval_;
  for (double t_k = t0_ + static_cast<double>(next_k_) * interval_;
       t_k <= after.t && !(at_end && t_k > after.t - slack);
       t_k = t0_ + static_cast<double>(++next_k_) * interval_) {
    if (sink_) {
      emit(interpolator_.at(before, after, t_k), h, error, steps);
    }
  }
  if (at_end) {
    emit(after, h, error, steps);
  }
}

StepStatistics::StepStatistics(const double y0_norm)
    : y0_norm_(y0_norm), y_peak_(y0_norm), scale_(y0_norm), dt_min_(HUGE_VAL),
      dt_min_after_(HUGE_VAL) {}

double StepStatistics::relative_error(const double e_abs, const double y_norm) const {
  const double s_now = std::max(scale_, y_norm);
  return s_now > 0.0 ? e_abs / s_now : (e_abs > 0.0 ? HUGE_VAL : 0.0);
}

void StepStatistics::floor_scale(const double s) { scale_ = std::max(scale_, s); }

void StepStatistics::accept(const double h, const bool clipped, const bool at_growth_limit,
                            const double err, const double y_norm) {
  if (clipped) {
    last_clipped_h_ = h;
  } else {
    dt_min_ = std::min(dt_min_, h);
    dt_max_ = std::max(dt_max_, h);
    if (!start_phase_) {
      dt_min_after_ = std::min(dt_min_after_, h);
    }
    if (!at_growth_limit) {
      start_phase_ = false;  // the next step is the first one the rule chose freely
    }
  }
  last_h_ = h;
  last_err_ = err;
  error_sum_ += err;
  max_error_ = std::max(max_error_, err);
  y_peak_ = std::max(y_peak_, y_norm);
  scale_ = std::max(scale_, y_norm);
}

void StepStatistics::write(Summary& summary) const {
  double dt_min = dt_min_;
  double dt_max = dt_max_;
  if (dt_min == HUGE_VAL) {  // only a final (clipped) step, or none
    dt_min = last_clipped_h_;
    dt_max = std::max(dt_max, last_clipped_h_);
  }
  summary.dt_min = dt_min;
  summary.dt_max = dt_max;
  summary.dt_min_after_start = dt_min_after_ == HUGE_VAL ? dt_min : dt_min_after_;
  summary.error_estimate = error_sum_;
  summary.max_local_error = max_error_;
  summary.last_dt = last_h_;
  summary.last_error = last_err_;
  summary.growth = y0_norm_ > 0.0 ? y_peak_ / y0_norm_ : 0.0;
}

}  // namespace flexb::integ::detail
