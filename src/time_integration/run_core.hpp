// Time integration, internal: what every run shares, whatever its method — the state, the
// statistics, the summary, the stop request, the budgets, the growth bound, a step that does not
// advance t, the step floor, the error rule's scale floor and the summary at the end. A run
// (Newmark's family in time_integration.cpp, Radau IIA in radau.cpp) derives from it and adds
// its step, its rule and its rows. Not part of the module's interface.
#pragma once

#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "time_integration/recorder.hpp"
#include "time_integration/time_integration.hpp"

#include <chrono>
#include <ctime>
#include <string>
#include <string_view>
#include <utility>

namespace flexb::integ::detail {

/// ‖K⁻¹F‖∞ of matrices m: the static deflection of the loading (transverse loads, fields, the
/// rotating frame's loads); 0 without loading or with a singular K. The error rules measure
/// their estimate against S = max(the largest ‖Y‖∞ so far, this scale at t_0 and t_end): a load
/// applied suddenly to a beam at rest moves it by about its static deflection, while ‖Y‖∞ is
/// O(Δt²) after the first step; measured against that alone, the first step's relative error
/// ~ Δt·|M⁻¹C Ÿ_0|/|Ÿ_0| (the top modes' damping) drove Δt to 1e-11 s at t_0.
[[nodiscard]] double static_deflection(const dyn::SystemMatrices& m);

class RunCore {
public:
  RunCore(const dyn::SecondOrderSystem& system, const la::Vector& y0, const la::Vector& v0,
          const Options& options);
  RunCore(const RunCore&) = delete;
  RunCore& operator=(const RunCore&) = delete;
  RunCore(RunCore&&) = delete;
  RunCore& operator=(RunCore&&) = delete;
  virtual ~RunCore() = default;

  [[nodiscard]] const State& current() const { return current_; }
  /// Sets the status and its message; returns false (`return stop(…)` in a bool function).
  bool stop(Status status, std::string message);
  /// Step attempts until t_end or a stop (the stop request asked before each).
  void advance();

  /// One step attempt of the derived run; false when the run stops.
  virtual bool attempt() = 0;
  /// Forms the matrices at t_0 into initial and sets Ÿ(t_0) by Eq. (42); false (with the
  /// status) when they cannot be formed or M is singular.
  bool initial_state(dyn::SystemMatrices& initial);
  /// Raises the error rule's scale S to the loading's static deflection at t_0 (initial) and
  /// at t_end.
  void floor_scale(const dyn::SystemMatrices& initial);
  /// True (with the status) when max_steps attempts were made or the wall-clock budget is used
  /// up (the clock read every 256 attempts).
  bool over_budget();
  /// True (with the status) when the accepted state's growth passed max_growth.
  bool grew_past_bound(double y_norm);
  /// True (with the status time_stalled) when trial_.t is not after current_.t.
  bool stalled(double h);
  /// Sets the trial step's end time: t_end for the last (clipped) step, t_0 + (n+1)h for a
  /// constant step (no sum of n steps accumulating round-off), else t_n + h as the step set it.
  /// False (with the status time_stalled) when that time is not after t_n.
  bool place_trial(double h, bool clipped, bool adaptive);

  /// What the rule knew of an accepted step of size h (s).
  struct Accepted {
    double h;
    bool clipped;
    bool at_growth_limit;
    double err;     ///< relative error estimate of the step
    double y_norm;  ///< max |Y| of the new state
  };
  /// An accepted step: counted, given to the output (Recorder or Radau's dense output, each
  /// with accepted(before, after, h, error, steps, at_end)) and made the current state.
  /// at_end: the step reached t_end. False (with the status) when the run stops here because
  /// the state grew past max_growth.
  template <class Output>
  bool accept(Output& output, const Accepted& a, bool& at_end) {
    ++summary_.steps;
    stats_.accept(a.h, a.clipped, a.at_growth_limit, a.err, a.y_norm);
    at_end = o_.t_end - trial_.t <= eps_t_;
    output.accepted(current_, trial_, a.h, a.err, summary_.steps, at_end);
    std::swap(current_, trial_);
    return at_end || !grew_past_bound(a.y_norm);
  }
  /// True (with the status) when the rule's next step dt is below the floor.
  bool collapsed(double dt, std::string_view rule);
  /// The summary: the statistics (when started), the rows, the observable at the end.
  Summary finish(const Observable& observable, double observable_start, std::clock_t cpu_start,
                 bool started, long sink_calls, long factorisations);

  // The shared state, public: the base of a run is its state, read and written by the run's own
  // step and rule (clang-tidy's non-private-member rule accepts an all-public class).
  const dyn::SecondOrderSystem& system_;
  const Options& o_;
  double span_;
  double dt_floor_;
  double eps_t_;  // "at t_end" within round-off of the time sum
  State current_;
  State trial_;
  StepStatistics stats_;
  Summary summary_;
  double y0_norm_;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace flexb::integ::detail
