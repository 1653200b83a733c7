// Time integration, internal: the step-size rules (see step_control.hpp and the MIS).
#include "time_integration/step_control.hpp"

#include <algorithm>
#include <cmath>

namespace flexb::integ::detail {

StepController::StepController(const double dt0, const double dt_cap)
    : dt_(std::min(dt0, dt_cap)), cap_(dt_cap) {}

Verdict StepController::judge(const Trial& trial) {
  double next = dt_;
  const Verdict v = rule(trial, next);
  dt_ = v.accepted ? std::min(next, cap_) : next;
  return v;
}

namespace {

/// Δt fixed: every trial accepted, the step kept.
class ConstantStep final : public StepController {
public:
  using StepController::StepController;
  [[nodiscard]] bool adaptive() const override { return false; }

protected:
  Verdict rule(const Trial& /*trial*/, double& /*next*/) override { return {}; }
};

/// The jerk rule of App. C II, Eqs. (46)–(50): every trial accepted;
/// Δt_{n+1} = Δt_n (J_cr s_n/J_n)^{1/3}, the factor clamped to [1/max_factor, max_factor] and kept
/// at 1 when it would reverse the previous change (no_reversal). s_n = max(1, ‖Y‖∞/jerk_scale)
/// over the step's two ends: J_cr is absolute (the thesis's rule) while the state is below
/// jerk_scale, and relative to the state above it, so that a growing solution keeps its step.
class JerkStep final : public StepController {
public:
  JerkStep(const Options& o, const double dt_cap)
      : StepController(o.dt, dt_cap), j_cr_(o.jerk_critical), scale_(o.jerk_scale),
        max_factor_(o.max_factor), no_reversal_(o.no_reversal) {}
  [[nodiscard]] bool adaptive() const override { return true; }

protected:
  Verdict rule(const Trial& t, double& next) override {
    Verdict v;
    if (t.clipped) {
      return v;
    }
    double factor = jerk_factor(t);
    v.at_growth_limit = factor >= max_factor_;
    factor = std::clamp(factor, 1.0 / max_factor_, max_factor_);
    if (no_reversal_ && ((factor > 1.0 && last_change_ < 0) || (factor < 1.0 && last_change_ > 0))) {
      factor = 1.0;
    }
    last_change_ = factor > 1.0 ? 1 : (factor < 1.0 ? -1 : 0);
    next = t.h * factor;
    return v;
  }

private:
  /// (J_cr s_n/J_n)^{1/3} with J_n = Ĵ_n Δt_n³, Ĵ_n = max_i |Ÿ_n − Ÿ_{n−1}|_i / Δt_n
  /// (Eqs. 46, 47, 50) and the state's scale s_n (above).
  [[nodiscard]] double jerk_factor(const Trial& t) const {
    const double j_n = (t.after.a - t.before.a).cwiseAbs().maxCoeff() * t.h * t.h;
    const double state = std::max(t.before.y.cwiseAbs().maxCoeff(), t.after.y.cwiseAbs().maxCoeff());
    const double s_n = std::max(1.0, state / scale_);
    return j_n > 0.0 ? std::cbrt(j_cr_ * s_n / j_n) : HUGE_VAL;
  }

  double j_cr_;
  double scale_;
  double max_factor_;
  bool no_reversal_;
  int last_change_ = 0;  // −1 decreased, +1 increased, 0 kept (the no-reversal guard)
};

/// Local-error control (Zienkiewicz & Xie 1991): reject when err > tol and retry with
/// h·clamp(0.9 (tol/err)^{1/3}, 0.2, 0.9); after an acceptance
/// h·clamp(0.9 (tol/err)^{1/3}, 0.2, min(2, max_factor)), no increase right after a rejection.
class ErrorStep final : public StepController {
public:
  ErrorStep(const Options& o, const double dt_cap)
      : StepController(o.dt, dt_cap), tol_(o.tolerance),
        growth_limit_(std::min(2.0, o.max_factor)) {}
  [[nodiscard]] bool adaptive() const override { return true; }

protected:
  Verdict rule(const Trial& t, double& next) override {
    Verdict v;
    if (t.error > tol_) {
      rejected_last_ = true;
      next = t.h * std::clamp(0.9 * std::cbrt(tol_ / t.error), 0.2, 0.9);
      v.accepted = false;
      return v;
    }
    if (!t.clipped) {
      double factor = t.error > 0.0 ? 0.9 * std::cbrt(tol_ / t.error) : 2.0;
      v.at_growth_limit = factor >= growth_limit_;
      factor = std::clamp(factor, 0.2, growth_limit_);
      if (rejected_last_) {
        factor = std::min(factor, 1.0);
      }
      next = t.h * factor;
    }
    rejected_last_ = false;
    return v;
  }

private:
  double tol_;
  double growth_limit_;
  bool rejected_last_ = false;
};

}  // namespace

std::unique_ptr<StepController> make_controller(const Options& options, const double dt_cap) {
  switch (options.control) {
    case StepControl::jerk: return std::make_unique<JerkStep>(options, dt_cap);
    case StepControl::error: return std::make_unique<ErrorStep>(options, dt_cap);
    case StepControl::constant: break;
  }
  return std::make_unique<ConstantStep>(options.dt, dt_cap);
}

}  // namespace flexb::integ::detail
