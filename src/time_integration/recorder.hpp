// Time integration, internal: what a run records — the rows handed to the sink on the output
// grid, and the statistics of the accepted steps that make up the Summary. Not part of the
// module's interface (interfaces/time_integration.md states what the sink receives).
#pragma once

#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "time_integration/time_integration.hpp"

namespace flexb::integ::detail {

/// The state at t ∈ [before.t, after.t] of a step of size h = after.t − before.t: Y the cubic
/// Hermite interpolant of (Y, Ẏ) at both ends, Ẏ its derivative (quadratic), Ÿ linear. It
/// reproduces the step-end states exactly and its own error is O(h⁴) in Y, O(h³) in Ẏ, below
/// the O(h²) global error of both methods. Writes into out's storage (no allocation).
void interpolate(const State& before, const State& after, double t, State& out);

/// The interpolated state with Ÿ from equilibrium at its own t (Eq. 42, as the integrator's
/// Ÿ(t_0)), so that the state satisfies the equations of motion as every step-end state of
/// Newmark does; Ÿ stays the linear interpolant when the matrices cannot be formed or M is
/// singular there. Storage is sized once.
class Interpolator {
public:
  Interpolator(const dyn::SecondOrderSystem& system, la::Index n_dofs);
  /// The state at t within the step from before to after.
  const State& at(const State& before, const State& after, double t);

private:
  const dyn::SecondOrderSystem& system_;
  dyn::SystemMatrices mats_;
  la::StepSolver lu_;
  la::Vector rhs_;
  State at_;
};

/// Hands states to the sink: t_0; with Options::output_interval = Δ > 0 the state at exactly
/// t_0 + kΔ (k = 1, 2, … while < t_end, interpolated within the step that contains it) and the
/// last state; with Δ = 0 every accepted state, or with Options::max_rows = R > 0 the first
/// accepted state at or past each t_0 + k·(t_end − t_0)/R, and the last.
class Recorder {
public:
  Recorder(const Sink& sink, const Options& options, const dyn::SecondOrderSystem& system);
  /// The row at t_0.
  void start(const State& s);
  /// The accepted step from before to after (after `steps` steps, step h, its estimate);
  /// at_end: the run has reached t_end.
  void accepted(const State& before, const State& after, double h, double error, long steps,
                bool at_end);
  /// Rows handed to the sink.
  [[nodiscard]] long calls() const { return calls_; }

private:
  void emit(const State& s, double h, double error, long steps);
  const Sink& sink_;
  double t0_;
  double interval_;
  double spacing_;   // Δ = 0 with max_rows: the least time between rows (0: every step)
  long next_k_ = 1;  // the next output time is t0_ + next_k_·interval_ (or ·spacing_)
  long calls_ = 0;
  Interpolator interpolator_;
};

/// The step sizes, the error estimates and the growth over the accepted steps.
class StepStatistics {
public:
  /// y0_norm = ‖Y(t_0)‖∞.
  explicit StepStatistics(double y0_norm);
  /// The relative local error ‖e‖∞ / S of a trial with ‖e‖∞ = e_abs and ‖Y‖∞ = y_norm, S the
  /// largest ‖Y‖∞ so far including the trial.
  [[nodiscard]] double relative_error(double e_abs, double y_norm) const;
  /// Raises S to at least s (m): the loading's static deflection (Run::static_deflection).
  void floor_scale(double s);
  /// An accepted step h (clipped: shortened to land on t_end) with estimate err and ‖Y‖∞.
  void accept(double h, bool clipped, bool at_growth_limit, double err, double y_norm);
  /// Writes dt_min, dt_max, dt_min_after_start, error_estimate, max_local_error, growth.
  void write(Summary& summary) const;

private:
  double y0_norm_;
  double y_peak_;
  double scale_;  // S: the largest ‖Y‖∞ so far (at least the floor_scale)
  bool start_phase_ = true;
  double dt_min_;
  double dt_min_after_;
  double dt_max_ = 0.0;
  double last_clipped_h_ = 0.0;
  double last_h_ = 0.0;
  double last_err_ = 0.0;
  double error_sum_ = 0.0;
  double max_error_ = 0.0;
};

}  // namespace flexb::integ::detail
