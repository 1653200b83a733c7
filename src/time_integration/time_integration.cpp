// Time integration: Newmark / generalised-α steps and the three step controls.
// See time_integration.hpp for the methods and the papers they come from.
//
// Implementation note. Both methods are one family: generalised-α with α_m = α_f = 0 is Newmark
// (β = α, γ = δ). The step is solved for Ÿ_{n+1} (acceleration form) rather than for Y_{n+1} as
// App. C, Eq. (45) writes it. The two are algebraically identical ([K̂] = S/(α Δt²)), but
// recovering Ÿ from Eq. (37) divides a difference of displacements by α Δt²; with the thesis's
// initial Δt = 1e-6 s that cancellation loses about 12 digits of the acceleration, which the
// jerk rule then reads. The acceleration form has no such cancellation.
#include "time_integration/time_integration.hpp"

#include "contracts/contracts.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>

namespace flexb::integ {

std::string_view to_string(const Method method) {
  switch (method) {
    case Method::newmark: return "newmark";
    case Method::generalized_alpha: return "generalized-alpha";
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
  require_finite(where, "t_start", o.t_start);
  require(std::isfinite(o.t_end) && o.t_end > o.t_start, where, "t_end", o.t_end,
          "a finite time > t_start s");
  require_positive(where, "dt", o.dt, "s");
  require_positive(where, "jerk_critical", o.jerk_critical);
  require(std::isfinite(o.max_factor) && o.max_factor >= 1.0, where, "max_factor", o.max_factor,
          "a finite value >= 1");
  require_positive(where, "tolerance", o.tolerance);
  require_non_negative(where, "dt_floor", o.dt_floor, "s");
  require_non_negative(where, "dt_max", o.dt_max, "s");
  require_non_negative(where, "output_interval", o.output_interval, "s");
}

namespace {

bool all_finite(const la::Vector& x) { return x.allFinite(); }

/// The generalised-α family's four parameters.
struct Family {
  double alpha_m = 0.0;
  double alpha_f = 0.0;
  double beta = 0.25;
  double gamma = 0.5;
};

Family family(const Options& o) {
  if (o.method == Method::newmark) {
    return {0.0, 0.0, o.newmark_alpha, o.newmark_delta};
  }
  const double r = o.rho_infinity;
  const double am = (2.0 * r - 1.0) / (r + 1.0);
  const double af = r / (r + 1.0);
  const double g = 0.5 - am + af;
  const double b = 0.25 * (1.0 - am + af) * (1.0 - am + af);
  return {am, af, b, g};
}

enum class StepResult { ok, singular, non_finite };

/// One step of the family from (t, y, v, a) with step h into (y1, v1, a1).
/// Hot path (NFR-INT-1): every work array is sized once in the constructor; a step allocates
/// nothing (tests/time_integration/test_step_allocations.cpp). The LU factorisation of the
/// effective matrix is reused when the matrix is bitwise the one of the previous step (a
/// constant system with a constant step), so the result is the same to the last bit.
class Stepper {
public:
  Stepper(const dyn::SystemMatrices& initial, const dyn::SecondOrderSystem& system,
          const Family& f)
      : system_(system), f_(f), mats_(initial), lu_(initial.M) {
    const la::Index n = system.n_dofs();
    rhs_ = la::zeros(n);
    yp_ = la::zeros(n);
    vp_ = la::zeros(n);
    work_ = la::zeros(n);
    s_matrix_ = la::zeros(n, n);
    factored_ = la::zeros(n, n);
  }

  StepResult step(const State& s, const double h, State& out) {
    const double t_eval = s.t + (1.0 - f_.alpha_f) * h;
    system_.matrices(t_eval, mats_);
    // Predictors: the parts of Y_{n+1}, Ẏ_{n+1} that do not depend on Ÿ_{n+1} (Eqs. 34, 35).
    yp_ = s.y + h * s.v + (h * h * (0.5 - f_.beta)) * s.a;
    vp_ = s.v + (h * (1.0 - f_.gamma)) * s.a;
    const double wf = 1.0 - f_.alpha_f;
    // Equilibrium at t_{n+1−α_f} (Eq. 36 for Newmark), solved for Ÿ_{n+1}.
    s_matrix_ = (1.0 - f_.alpha_m) * mats_.M + (wf * f_.gamma * h) * mats_.C +
                (wf * f_.beta * h * h) * mats_.K;
    // rhs = F − α_m M Ÿ_n − C (w_f Ṽ + α_f Ẏ_n) − K (w_f Ỹ + α_f Y_n), products into
    // preallocated storage (noalias: no temporaries).
    rhs_ = mats_.F;
    if (f_.alpha_m != 0.0) {
      rhs_.noalias() -= f_.alpha_m * (mats_.M * s.a);
    }
    work_ = wf * vp_ + f_.alpha_f * s.v;
    rhs_.noalias() -= mats_.C * work_;
    work_ = wf * yp_ + f_.alpha_f * s.y;
    rhs_.noalias() -= mats_.K * work_;
    if (!s_matrix_.allFinite() || !rhs_.allFinite()) {
      return StepResult::non_finite;
    }
    if (!has_factor_ || s_matrix_ != factored_) {
      lu_.factor(s_matrix_);
      factored_ = s_matrix_;
      has_factor_ = true;
      ++factorisations_;
    }
    if (lu_.pivot_status() != la::Status::success) {
      return StepResult::singular;
    }
    lu_.solve(rhs_, out.a);
    out.y = yp_ + (h * h * f_.beta) * out.a;
    out.v = vp_ + (h * f_.gamma) * out.a;
    out.t = s.t + h;
    return all_finite(out.y) && all_finite(out.v) && all_finite(out.a) ? StepResult::ok
                                                                       : StepResult::non_finite;
  }

  [[nodiscard]] const Family& parameters() const { return f_; }
  [[nodiscard]] long factorisations() const { return factorisations_; }

private:
  const dyn::SecondOrderSystem& system_;
  Family f_;
  dyn::SystemMatrices mats_;
  la::LuSolver lu_;
  la::Matrix s_matrix_;
  la::Matrix factored_;  // the matrix lu_ factorises
  bool has_factor_ = false;
  long factorisations_ = 0;
  la::Vector rhs_;
  la::Vector yp_;
  la::Vector vp_;
  la::Vector work_;
};

/// The jerk rule of App. C II: the factor Δt_{n+1}/Δt_n from Eqs. (46)–(50).
double jerk_factor(const State& before, const State& after, const double h,
                   const double j_cr) {
  // J_n = Ĵ_n Δt_n³ with Ĵ_n = max_i |Ÿ_n − Ÿ_{n−1}|_i / Δt_n   (Eqs. 46, 47)
  const double j_n = (after.a - before.a).cwiseAbs().maxCoeff() * h * h;
  if (j_n <= 0.0) {
    return HUGE_VAL;
  }
  return std::cbrt(j_cr / j_n);  // Eq. (50)
}

}  // namespace

namespace {

/// Eq. (42) with the matrices m already formed at t.
bool equilibrium_acceleration(const dyn::SystemMatrices& m, const la::Vector& y,
                              const la::Vector& v, la::Vector& a) {
  const la::Vector rhs = m.F - m.K * y - m.C * v;  // Eq. (42)
  if (!m.M.allFinite() || !rhs.allFinite()) {
    return false;
  }
  const la::LuSolver lu(m.M);
  if (lu.status() != la::Status::success) {
    return false;
  }
  a = lu.solve(rhs);
  return true;
}

}  // namespace

bool initial_acceleration(const dyn::SecondOrderSystem& system, const double t,
                          const la::Vector& y, const la::Vector& v, la::Vector& a) {
  dyn::SystemMatrices m;
  system.matrices(t, m);
  return equilibrium_acceleration(m, y, v, a);
}

Summary integrate(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                  const la::Vector& v0, const Options& options, const Sink& sink,
                  const Observable& observable) {
  check_options(options);
  const la::Index n = system.n_dofs();
  constexpr std::string_view where = "integ::integrate";
  require(y0.size() == n, where, "y0.size()", static_cast<double>(y0.size()),
          "the system's number of DOFs " + std::to_string(n));
  require(v0.size() == n, where, "v0.size()", static_cast<double>(v0.size()),
          "the system's number of DOFs " + std::to_string(n));
  require(y0.allFinite(), where, "y0", NAN, "finite entries");
  require(v0.allFinite(), where, "v0", NAN, "finite entries");

  const std::clock_t cpu_start = std::clock();
  const double span = options.t_end - options.t_start;
  const double dt_floor = options.dt_floor > 0.0 ? options.dt_floor : 1e-12 * span;
  const double dt_cap = options.dt_max > 0.0 ? options.dt_max : span;
  const double eps_t = 1e-12 * span;  // "at t_end" within round-off of the time sum

  Summary summary;
  State current{options.t_start, y0, v0, la::zeros(n)};
  summary.t_reached = current.t;
  summary.final_state = current;
  dyn::SystemMatrices initial_matrices;
  system.matrices(current.t, initial_matrices);
  if (!equilibrium_acceleration(initial_matrices, current.y, current.v, current.a)) {
    summary.status = Status::singular_system;
    summary.message = "the mass matrix at t = " + format_value(current.t) +
                      " s is numerically singular (initial accelerations, Eq. 42)";
    summary.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    return summary;
  }
  summary.final_state = current;
  if (observable) {
    summary.observable_start = observable(current);
  }
  const double y0_norm = current.y.cwiseAbs().maxCoeff();
  double y_peak = y0_norm;
  double scale = y0_norm;  // S: the largest ‖Y‖∞ so far

  const auto emit = [&](const State& s, const double h, const double err) {
    if (sink) {
      sink(Sample{s, h, err});
      ++summary.sink_calls;
    }
  };
  emit(current, 0.0, 0.0);
  double next_output = options.t_start + options.output_interval;

  Stepper stepper(initial_matrices, system, family(options));
  const double err_coeff = std::abs(stepper.parameters().beta - 1.0 / 6.0);
  State trial{current.t, la::zeros(n), la::zeros(n), la::zeros(n)};
  double dt = std::min(options.dt, dt_cap);
  int last_change = 0;  // −1 decreased, +1 increased, 0 kept (the no-reversal guard)
  bool start_phase = true;
  bool rejected_last = false;
  double dt_min = HUGE_VAL;
  double dt_min_after = HUGE_VAL;
  double dt_max = 0.0;
  double last_clipped_h = 0.0;

  while (options.t_end - current.t > eps_t) {
    const double remaining = options.t_end - current.t;
    double h = dt;
    bool clipped = false;
    if (h >= remaining - eps_t) {
      h = remaining;
      clipped = true;
    }
    const StepResult result = stepper.step(current, h, trial);
    if (result == StepResult::singular) {
      summary.status = Status::singular_system;
      summary.message = "the effective matrix at t = " + format_value(current.t + h) +
                        " s (dt = " + format_value(h) + " s) is numerically singular";
      break;
    }
    if (result == StepResult::non_finite) {
      summary.status = Status::non_finite;
      summary.message = "a non-finite state appeared in the step from t = " +
                        format_value(current.t) + " s with dt = " + format_value(h) + " s";
      break;
    }
    // Zienkiewicz–Xie: e = (β − 1/6) Δt² (Ÿ_{n+1} − Ÿ_n), relative to S.
    const double e_abs = err_coeff * h * h * (trial.a - current.a).cwiseAbs().maxCoeff();
    const double s_now = std::max(scale, trial.y.cwiseAbs().maxCoeff());
    const double err = s_now > 0.0 ? e_abs / s_now : (e_abs > 0.0 ? HUGE_VAL : 0.0);

    if (options.control == StepControl::error && err > options.tolerance) {
      // Reject and retry with a smaller step.
      ++summary.rejected;
      rejected_last = true;
      const double factor = std::clamp(0.9 * std::cbrt(options.tolerance / err), 0.2, 0.9);
      dt = h * factor;
      if (dt < dt_floor) {
        summary.status = Status::step_collapse;
        summary.message = "the error-controlled step fell to " + format_value(dt) +
                          " s below the floor " + format_value(dt_floor) + " s at t = " +
                          format_value(current.t) + " s";
        break;
      }
      continue;
    }

    // Accept.
    const State& before = current;
    double next_dt = dt;
    bool at_growth_limit = false;
    if (!clipped) {
      switch (options.control) {
        case StepControl::constant: break;
        case StepControl::jerk: {
          double factor = jerk_factor(before, trial, h, options.jerk_critical);
          at_growth_limit = factor >= options.max_factor;
          factor = std::clamp(factor, 1.0 / options.max_factor, options.max_factor);
          if (options.no_reversal &&
              ((factor > 1.0 && last_change < 0) || (factor < 1.0 && last_change > 0))) {
            factor = 1.0;
          }
          last_change = factor > 1.0 ? 1 : (factor < 1.0 ? -1 : 0);
          next_dt = h * factor;
          break;
        }
        case StepControl::error: {
          double factor = err > 0.0 ? 0.9 * std::cbrt(options.tolerance / err) : 2.0;
          const double growth_limit = std::min(2.0, options.max_factor);
          at_growth_limit = factor >= growth_limit;
          factor = std::clamp(factor, 0.2, growth_limit);
          if (rejected_last) {
            factor = std::min(factor, 1.0);
          }
          next_dt = h * factor;
          break;
        }
      }
    }
    rejected_last = false;
    ++summary.steps;
    if (clipped) {
      last_clipped_h = h;
    } else {
      dt_min = std::min(dt_min, h);
      dt_max = std::max(dt_max, h);
      if (!start_phase) {
        dt_min_after = std::min(dt_min_after, h);
      }
      if (!at_growth_limit) {
        start_phase = false;  // the next step is the first one the rule chose freely
      }
    }
    summary.error_estimate += err;
    summary.max_local_error = std::max(summary.max_local_error, err);
    std::swap(current, trial);
    const double y_norm = current.y.cwiseAbs().maxCoeff();
    y_peak = std::max(y_peak, y_norm);
    scale = std::max(scale, y_norm);

    const bool at_end = options.t_end - current.t <= eps_t;
    if (options.output_interval <= 0.0 || at_end ||
        current.t >= next_output - 1e-9 * options.output_interval) {
      emit(current, h, err);
      if (options.output_interval > 0.0) {
        while (next_output <= current.t + 1e-9 * options.output_interval) {
          next_output += options.output_interval;
        }
      }
    }
    dt = std::min(next_dt, dt_cap);
    if (options.control != StepControl::constant && dt < dt_floor && !at_end) {
      summary.status = Status::step_collapse;
      summary.message = "the " + std::string(to_string(options.control)) + " step fell to " +
                        format_value(dt) + " s below the floor " + format_value(dt_floor) +
                        " s at t = " + format_value(current.t) + " s";
      break;
    }
  }

  if (dt_min == HUGE_VAL) {  // only a final (clipped) step, or none
    dt_min = last_clipped_h;
    dt_max = std::max(dt_max, last_clipped_h);
  }
  summary.dt_min = dt_min;
  summary.dt_max = dt_max;
  summary.dt_min_after_start = dt_min_after == HUGE_VAL ? dt_min : dt_min_after;
  summary.t_reached = current.t;
  summary.growth = y0_norm > 0.0 ? y_peak / y0_norm : 0.0;
  if (observable) {
    summary.observable_end = observable(current);
  }
  summary.final_state = current;
  summary.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return summary;
}

}  // namespace flexb::integ
