// Time integration, internal: what every run shares (see run_core.hpp).
#include "time_integration/run_core.hpp"

#include "contracts/contracts.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "time_integration/stepper.hpp"

#include <algorithm>
#include <utility>

namespace flexb::integ::detail {

double static_deflection(const dyn::SystemMatrices& m) {
  if (m.F.size() == 0 || m.F.cwiseAbs().maxCoeff() == 0.0 || !m.K.allFinite()) {
    return 0.0;
  }
  const la::LuSolver lu(m.K);
  if (lu.status() != la::Status::success) {
    return 0.0;
  }
  const la::Vector y = lu.solve(m.F);
  return y.allFinite() ? y.cwiseAbs().maxCoeff() : 0.0;
}

RunCore::RunCore(const dyn::SecondOrderSystem& system, const la::Vector& y0, const la::Vector& v0,
                 const Options& options)
    : system_(system), o_(options), span_(options.t_end - options.t_start),
      dt_floor_(options.dt_floor > 0.0 ? options.dt_floor : 1e-12 * span_),
      eps_t_(1e-12 * span_), current_{options.t_start, y0, v0, la::zeros(system.n_dofs())},
      trial_{options.t_start, la::zeros(system.n_dofs()), la::zeros(system.n_dofs()),
             la::zeros(system.n_dofs())},
      stats_(y0.cwiseAbs().maxCoeff()), y0_norm_(y0.cwiseAbs().maxCoeff()),
      wall_start_(std::chrono::steady_clock::now()) {
  summary_.t_reached = current_.t;
  summary_.final_state = current_;
}

bool RunCore::stop(const Status status, std::string message) {
  summary_.status = status;
  summary_.message = std::move(message);
  return false;
}

void RunCore::advance() {
  while (o_.t_end - current_.t > eps_t_) {
    if (o_.stop_requested && o_.stop_requested()) {
      stop(Status::interrupted, "interrupted at t = " + format_value(current_.t) + " s after " +
                                    std::to_string(summary_.steps) + " steps");
      return;
    }
    if (over_budget() || !attempt()) {
      return;
    }
  }
}

bool RunCore::initial_state(dyn::SystemMatrices& initial) {
  const dyn::FormResult formed = system_.matrices(current_.t, initial);
  if (!formed.formed()) {
    return stop(Status::system_failure, "the system matrices at t = " + format_value(current_.t) +
                                            " s could not be formed: " + formed.reason);
  }
  if (!equilibrium_acceleration(initial, current_.y, current_.v, current_.a)) {
    return stop(Status::singular_system, "the mass matrix at t = " + format_value(current_.t) +
                                             " s is numerically singular (initial accelerations, "
                                             "Eq. 42)");
  }
  summary_.final_state = current_;
  return true;
}

void RunCore::floor_scale(const dyn::SystemMatrices& initial) {
  dyn::SystemMatrices end;
  const double at_end = system_.matrices(o_.t_end, end).formed() ? static_deflection(end) : 0.0;
  stats_.floor_scale(std::max(static_deflection(initial), at_end));
}

bool RunCore::over_budget() {
  const long attempts = summary_.steps + summary_.rejected;
  if (attempts >= o_.max_steps) {
    stop(Status::budget_exceeded, "the step budget max_steps = " + std::to_string(o_.max_steps) +
                                      " was used up at t = " + format_value(current_.t) +
                                      " s (of " + format_value(o_.t_end) + " s)");
    return true;
  }
  if (o_.max_wall_seconds > 0.0 && attempts % 256 == 0) {
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - wall_start_;
    if (wall.count() > o_.max_wall_seconds) {
      stop(Status::budget_exceeded,
           "the wall-clock budget max_wall_seconds = " + format_value(o_.max_wall_seconds) +
               " s was used up at t = " + format_value(current_.t) + " s (of " +
               format_value(o_.t_end) + " s) after " + std::to_string(summary_.steps) +
               " steps");
      return true;
    }
  }
  return false;
}

bool RunCore::grew_past_bound(const double y_norm) {
  if (o_.max_growth <= 0.0 || !(y0_norm_ > 0.0) || y_norm <= o_.max_growth * y0_norm_) {
    return false;
  }
  stop(Status::growth_bound_exceeded,
       "the growth max|Y|/|Y(t_0)| = " + format_value(y_norm / y0_norm_) +
           " passed the bound max_growth = " + format_value(o_.max_growth) + " at t = " +
           format_value(current_.t) + " s");
  return true;
}

bool RunCore::stalled(const double h) {
  if (trial_.t > current_.t) {
    return false;
  }
  stop(Status::time_stalled, "the step dt = " + format_value(h) + " s does not advance t = " +
                                 format_value(current_.t) +
                                 " s (dt is below the rounding unit of t there)");
  return true;
}

bool RunCore::place_trial(const double h, const bool clipped, const bool adaptive) {
  if (clipped) {
    trial_.t = o_.t_end;
  } else if (!adaptive) {
    trial_.t = o_.t_start + static_cast<double>(summary_.steps + 1) * h;
  }
  return !stalled(h);
}

bool RunCore::collapsed(const double dt, const std::string_view rule) {
  if (dt >= dt_floor_) {
    return false;
  }
  stop(Status::step_collapse, "the " + std::string(rule) + " step fell to " + format_value(dt) +
                                  " s below the floor " + format_value(dt_floor_) +
                                  " s at t = " + format_value(current_.t) + " s");
  return true;
}

Summary RunCore::finish(const Observable& observable, const double observable_start,
                        const std::clock_t cpu_start, const bool started, const long sink_calls,
                        const long factorisations) {
  if (started) {  // otherwise the Summary's defaults stand
    stats_.write(summary_);
  }
  summary_.sink_calls = sink_calls;
  summary_.t_reached = current_.t;
  summary_.factorisations = factorisations;
  summary_.observable_start = observable_start;
  if (observable) {
    summary_.observable_end = observable(current_);
  }
  summary_.final_state = current_;
  summary_.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return std::move(summary_);
}

}  // namespace flexb::integ::detail
