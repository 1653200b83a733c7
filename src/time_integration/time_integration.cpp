// Time integration: the run — a step (stepper.hpp), a step-size rule (step_control.hpp) and a
// recorder (recorder.hpp) put together. See time_integration.hpp for the methods and the papers
// they come from.
#include "time_integration/time_integration.hpp"

#include "contracts/contracts.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "time_integration/radau.hpp"
#include "time_integration/recorder.hpp"
#include "time_integration/run_core.hpp"
#include "time_integration/step_control.hpp"
#include "time_integration/stepper.hpp"
#include "time_integration/target.hpp"

#include <cmath>
#include <algorithm>
#include <ctime>
#include <memory>
#include <string>
#include <utility>

namespace flexb::integ {

std::string_view to_string(const Method method) {
  switch (method) {
    case Method::newmark: return "newmark";
    case Method::generalized_alpha: return "generalized-alpha";
    case Method::radau_iia: return "radau-iia";
  }
  return "unknown";
}

std::string_view to_string(const StepControl control) {
  switch (control) {
    case StepControl::constant: return "constant";
    case StepControl::jerk: return "jerk";
    case StepControl::error: return "error";
  }
  return "unknown";
}

std::string_view to_string(const Status status) {
  switch (status) {
    case Status::completed: return "completed";
    case Status::non_finite: return "stopped: non-finite state";
    case Status::step_collapse: return "stopped: step collapse";
    case Status::singular_system: return "stopped: singular system";
    case Status::interrupted: return "stopped: interrupted";
    case Status::system_failure: return "stopped: system matrices not formed";
    case Status::budget_exceeded: return "stopped: budget exceeded";
    case Status::time_stalled: return "stopped: time does not advance";
    case Status::growth_bound_exceeded: return "stopped: growth bound exceeded";
    case Status::unresolved_step: return "stopped: a step that does not resolve the motion";
  }
  return "unknown";
}

void check_options(const Options& o) {
  constexpr std::string_view where = "integ::Options";
  require(std::isfinite(o.newmark_alpha) && o.newmark_alpha > 0.0 && o.newmark_alpha <= 0.5,
          where, "newmark_alpha", o.newmark_alpha, "0 < alpha <= 1/2");
  require(std::isfinite(o.newmark_delta) && o.newmark_delta >= 0.5 && o.newmark_delta <= 1.0,
          where, "newmark_delta", o.newmark_delta, "1/2 <= delta <= 1");
  require(std::isfinite(o.rho_infinity) && o.rho_infinity >= 0.0 && o.rho_infinity <= 1.0, where,
          "rho_infinity", o.rho_infinity, "0 <= rho_infinity <= 1");
  require(o.method != Method::radau_iia || o.control != StepControl::jerk, where, "control",
          static_cast<double>(static_cast<int>(o.control)),
          "constant or error control with the Radau IIA method (the jerk rule is Newmark's)");
  require_finite(where, "t_start", o.t_start);
  require(std::isfinite(o.t_end) && o.t_end > o.t_start, where, "t_end", o.t_end,
          "a finite time > t_start s");
  require_positive(where, "dt", o.dt, "s");
  require_positive(where, "jerk_critical", o.jerk_critical);
  require(o.jerk_scale > 0.0, where, "jerk_scale", o.jerk_scale,
          "a scale > 0 in the DOFs' units (+inf: the absolute rule)");
  require(std::isfinite(o.max_factor) && o.max_factor >= 1.0, where, "max_factor", o.max_factor,
          "a finite value >= 1");
  require_positive(where, "tolerance", o.tolerance);
  require_non_negative(where, "dt_floor", o.dt_floor, "s");
  require_non_negative(where, "dt_max", o.dt_max, "s");
  require_non_negative(where, "output_interval", o.output_interval, "s");
  require(o.max_rows >= 0, where, "max_rows", static_cast<double>(o.max_rows),
          "at least 0 (0: a row every step)");
  require(o.max_steps >= 1, where, "max_steps", static_cast<double>(o.max_steps), "at least 1");
  require_non_negative(where, "max_wall_seconds", o.max_wall_seconds, "s");
  require_non_negative(where, "max_growth", o.max_growth);
  require(std::isfinite(o.error_target) && o.error_target >= 0.0, where, "error_target",
          o.error_target, "0 (off) or a finite error target > 0 in the DOFs' units");
}

TargetChoice choose_for_target(const double target, const double scale) {
  constexpr std::string_view where = "integ::choose_for_target";
  require(std::isfinite(target) && target > 0.0, where, "target", target,
          "a finite error target > 0 in the DOFs' units");
  require(std::isfinite(scale) && scale > 0.0, where, "scale", scale,
          "a finite error scale S > 0 in the DOFs' units");
  TargetChoice c;
  c.tolerance =
      kTargetCalibration * std::clamp(target / scale, kTargetRelativeMin, kTargetRelativeMax);
  return c;
}

double error_scale(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                   const double t_start, const double t_end) {
  constexpr std::string_view where = "integ::error_scale";
  require(y0.size() == system.n_dofs() && y0.allFinite(), where, "y0.size()",
          static_cast<double>(y0.size()),
          "finite entries, as many as the system's DOFs " + std::to_string(system.n_dofs()));
  require(std::isfinite(t_start) && std::isfinite(t_end) && t_end > t_start, where, "t_end",
          t_end, "a finite time > t_start s");
  double s = y0.size() > 0 ? y0.cwiseAbs().maxCoeff() : 0.0;
  for (const double t : {t_start, t_end}) {
    dyn::SystemMatrices m;
    if (system.matrices(t, m).formed()) {
      s = std::max(s, detail::static_deflection(m));
    }
  }
  return s;
}

double estimated_steps(const Options& o) {
  if (o.control != StepControl::constant) {
    return 0.0;
  }
  const double span = o.t_end - o.t_start;
  const double dt = o.dt_max > 0.0 ? std::min(o.dt, o.dt_max) : o.dt;
  return std::ceil(span / dt * (1.0 - 1e-12));  // 1e-12: the end within round-off of a step
}

namespace {

using detail::equilibrium_acceleration;
using detail::make_controller;
using detail::Recorder;
using detail::StepController;
using detail::Stepper;
using detail::StepResult;
using detail::Trial;
using detail::Verdict;


void check_initial_state(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                         const la::Vector& v0) {
  const la::Index n = system.n_dofs();
  constexpr std::string_view where = "integ::integrate";
  require(y0.size() == n, where, "y0.size()", static_cast<double>(y0.size()),
          "the system's number of DOFs " + std::to_string(n));
  require(v0.size() == n, where, "v0.size()", static_cast<double>(v0.size()),
          "the system's number of DOFs " + std::to_string(n));
  require(y0.allFinite(), where, "y0", NAN, "finite entries");
  require(v0.allFinite(), where, "v0", NAN, "finite entries");
}

/// One run of integrate: the step, the rule and the recorder on the shared state (RunCore).
class Run final : public detail::RunCore {
public:
  Run(const dyn::SecondOrderSystem& system, const la::Vector& y0, const la::Vector& v0,
      const Options& options, const Sink& sink)
      : RunCore(system, y0, v0, options), recorder_(sink, options, system) {}

  /// Ÿ(t_0) by Eq. (42), the first row and the stepper; false (with the status) on failure.
  bool start() {
    dyn::SystemMatrices initial;
    if (!initial_state(initial)) {
      return false;
    }
    recorder_.start(current_);
    if (o_.control == StepControl::error) {  // only the error rule uses the scale S
      floor_scale(initial);
    }
    stepper_ = std::make_unique<Stepper>(std::move(initial), system_, detail::family(o_));
    const double dt_cap = o_.dt_max > 0.0 ? o_.dt_max : span_;
    controller_ = make_controller(o_, dt_cap);
    err_coeff_ = std::abs(stepper_->parameters().beta - 1.0 / 6.0);
    e_work_ = la::zeros(system_.n_dofs());
    return true;
  }

  /// The summary, with the observable at the end.
  Summary finish(const Observable& observable, const double observable_start,
                 const std::clock_t cpu_start) {
    return RunCore::finish(observable, observable_start, cpu_start, stepper_ != nullptr,
                           recorder_.calls(), stepper_ ? stepper_->factorisations() : 0);
  }

  /// The summary of a run refused before its first step.
  Summary refuse(const Status status, std::string message, const std::clock_t cpu_start) {
    stop(status, std::move(message));
    return finish({}, 0.0, cpu_start);
  }

private:
  /// True (with the status unresolved_step) when an accepted step of a rule that chose Δt does
  /// not resolve the motion, by either of two measures of the step against the state itself
  /// (Q = vᵀMv + |yᵀK_eq y|, Stepper::energy_measure, with the step's matrices):
  /// - the energy: Q(t_n+1) < 1e-2 Q(t_n). A resolved step (ω Δt ≲ 1) changes a mode's energy
  ///   by at least e^(−2ξωΔt) ≥ e^(−2) with physical damping ξ < 1, and the axial power acts on
  ///   the time scale L/|L̇| ≫ Δt; a loss of 99 % is numerical dissipation (generalised-α with
  ///   ρ∞ < 1 at ωΔt ≫ 1) annihilating the solution;
  /// - the error rule's estimate: ε_E = √(|eᵀK_eq e| / max(Q_n, Q_n+1)) > 1 with the
  ///   Zienkiewicz–Xie vector e = (β − 1/6) Δt² (Ÿ_n+1 − Ÿ_n): the local error estimated in the
  ///   energy norm exceeds the state. The rule measures e against the largest ‖Y‖∞ so far, S,
  ///   so once the state is far below S (a beam retracting to a short length) it accepts steps
  ///   of ωΔt ≫ 1; ε_E ~ (ωΔt)² sees them (scale-free: S does not enter).
  bool unresolved(const double h) {
    constexpr double kEnergyCollapse = 1e-2;  // e^(−4.6): beyond any resolved step (above)
    constexpr double kEstimateBound = 1.0;    // an error as large as the state vouches for nothing
    const double q0 = stepper_->energy_measure(current_.y, current_.v);
    const double q1 = stepper_->energy_measure(trial_.y, trial_.v);
    const bool collapse = q0 > 0.0 && q1 < kEnergyCollapse * q0;
    double eps = 0.0;
    if (o_.control == StepControl::error && std::max(q0, q1) > 0.0) {
      e_work_.noalias() = (err_coeff_ * h * h) * (trial_.a - current_.a);
      eps = std::sqrt(stepper_->stiffness_measure(e_work_) / std::max(q0, q1));
    }
    if (!collapse && !(eps > kEstimateBound)) {
      return false;
    }
    const std::string what =
        collapse ? "took the energy measure v'Mv + |y'Ky| from " + format_value(q0) + " to " +
                       format_value(q1) + " (no step that resolves the motion loses 99 % of it)"
                 : "has a local-error estimate larger than the state itself in the energy norm "
                   "(sqrt(|e'Ke| / (v'Mv + |y'Ky|)) = " +
                       format_value(eps) +
                       " > 1; the estimate, relative to the largest |Y| so far, missed it)";
    const bool alpha = o_.method == Method::generalized_alpha;
    stop(Status::unresolved_step,
         "the " + std::string(to_string(o_.control)) + " rule accepted the step from t = " +
             format_value(current_.t) + " s (dt = " + format_value(h) + " s) that " + what +
             ": the method's numerical dissipation is annihilating the solution (" +
             (alpha ? "use a smaller time.tolerance, time.rho_inf = 1 or Newmark)"
                    : "use a smaller time.tolerance or time.jerk_critical)"));
    return true;
  }

  /// One step attempt; false when the run stops.
  bool attempt() override {
    const double remaining = o_.t_end - current_.t;
    double h = controller_->proposed();
    const bool clipped = h >= remaining - eps_t_;
    if (clipped) {
      h = remaining;
    }
    if (!stepped(stepper_->step(current_, h, trial_), h)) {
      return false;
    }
    if (!place_trial(h, clipped, controller_->adaptive())) {
      return false;
    }
    // Zienkiewicz–Xie: e = (β − 1/6) Δt² (Ÿ_{n+1} − Ÿ_n), relative to S.
    const double e_abs = err_coeff_ * h * h * (trial_.a - current_.a).cwiseAbs().maxCoeff();
    const double y_norm = trial_.y.cwiseAbs().maxCoeff();
    const double err = stats_.relative_error(e_abs, y_norm);
    const Verdict verdict = controller_->judge(Trial{current_, trial_, h, err, clipped});
    if (!verdict.accepted) {
      ++summary_.rejected;
      return !collapsed(controller_->proposed(), "error-controlled");
    }
    if (controller_->adaptive() && unresolved(h)) {
      return false;
    }
    bool at_end = false;
    if (!accept(recorder_, Accepted{h, clipped, verdict.at_growth_limit, err, y_norm}, at_end)) {
      return false;
    }
    return at_end || !controller_->adaptive() ||
           !collapsed(controller_->proposed(), to_string(o_.control));
  }

  /// The stepper's result as a status; false when the run stops.
  bool stepped(const StepResult result, const double h) {
    switch (result) {
      case StepResult::ok: return true;
      case StepResult::singular:
        stop(Status::singular_system, "the effective matrix at t = " +
                                          format_value(current_.t + h) + " s (dt = " +
                                          format_value(h) + " s) is numerically singular");
        return false;
      case StepResult::non_finite:
        stop(Status::non_finite, "a non-finite value appeared in the step from t = " +
                                     format_value(current_.t) + " s with dt = " +
                                     format_value(h) + " s: " +
                                     stepper_->non_finite_detail(trial_));
        return false;
      case StepResult::system_failure:
        stop(Status::system_failure,
             "the system matrices at t = " + format_value(stepper_->t_eval()) +
                 " s (the step from t = " + format_value(current_.t) + " s, dt = " +
                 format_value(h) + " s) could not be formed: " + stepper_->failure_reason());
        return false;
    }
    return false;
  }

  Recorder recorder_;
  std::unique_ptr<Stepper> stepper_;
  std::unique_ptr<StepController> controller_;
  double err_coeff_ = 0.0;
  la::Vector e_work_;  // the error rule's local-error vector (unresolved)
};

}  // namespace

HermiteBasis hermite_basis(const double theta) {
  const double t2 = theta * theta;
  const double t3 = t2 * theta;
  return {2.0 * t3 - 3.0 * t2 + 1.0, t3 - 2.0 * t2 + theta, -2.0 * t3 + 3.0 * t2, t3 - t2,
          6.0 * t2 - 6.0 * theta,    3.0 * t2 - 4.0 * theta + 1.0, 3.0 * t2 - 2.0 * theta};
}

bool initial_acceleration(const dyn::SecondOrderSystem& system, const double t,
                          const la::Vector& y, const la::Vector& v, la::Vector& a) {
  dyn::SystemMatrices m;
  return system.matrices(t, m).formed() && detail::equilibrium_acceleration(m, y, v, a);
}

namespace detail {

Summary integrate_method(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                         const la::Vector& v0, const Options& options, const Sink& sink,
                         const Observable& observable) {
  if (options.method == Method::radau_iia) {
    return detail::integrate_radau(system, y0, v0, options, sink, observable);
  }
  const std::clock_t cpu_start = std::clock();
  Run run(system, y0, v0, options, sink);
  if (const double n = estimated_steps(options); n > static_cast<double>(options.max_steps)) {
    return run.refuse(Status::budget_exceeded,
                      "a constant step of " + format_value(options.dt) + " s needs " +
                          format_value(n) + " steps, more than max_steps = " +
                          std::to_string(options.max_steps),
                      cpu_start);
  }
  if (!run.start()) {
    return run.finish({}, 0.0, cpu_start);
  }
  const double observable_start = observable ? observable(run.current()) : 0.0;
  run.advance();
  return run.finish(observable, observable_start, cpu_start);
}

}  // namespace detail

Summary integrate(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                  const la::Vector& v0, const Options& options, const Sink& sink,
                  const Observable& observable) {
  check_options(options);
  check_initial_state(system, y0, v0);
  if (options.error_target > 0.0) {  // method "auto" (R-INT-23)
    for (const la::Index i : options.target_dofs) {
      require(i >= 0 && i < system.n_dofs(), "integ::Options", "target_dofs", static_cast<double>(i),
              "a DOF of the system, in [0, " + std::to_string(system.n_dofs()) + ")");
    }
    return detail::integrate_to_target(system, y0, v0, options, sink, observable);
  }
  Summary r = detail::integrate_method(system, y0, v0, options, sink, observable);
  r.method = options.method;
  r.control = options.control;
  r.tolerance = options.control == StepControl::error ? options.tolerance : 0.0;
  return r;
}

}  // namespace flexb::integ
