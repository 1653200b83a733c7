// Time integration, internal: the Radau IIA (order 5) run (see radau.hpp).
//
// The step. For ẋ = f(t, x), x = (Y, Ẏ), the three stages at t_n + c_i h satisfy
// X_i = x_n + h Σ_j a_ij f(t_j, X_j) (Hairer & Wanner 1996, Table IV.5.6). With the stage
// accelerations A_j as unknowns the stage velocities and displacements are
//   V_i = Ẏ_n + h Σ_j a_ij A_j,   Q_i = Y_n + c_i h Ẏ_n + h² Σ_j (a²)_ij A_j   (Σ_j a_ij = c_i),
// and equilibrium at each stage time, M_i A_i + C_i V_i + K_i Q_i = F_i, is one linear system of
// 3n unknowns: block (i, j) = δ_ij M_i + h a_ij C_i + h² (a²)_ij K_i, right-hand side
// F_i − C_i Ẏ_n − K_i (Y_n + c_i h Ẏ_n). The system is linear, so the stage equations are solved
// exactly (no Newton iteration), with each stage's own matrices (no frozen Jacobian). The unknowns
// are interleaved (index 3 k + i for DOF k, stage i), so that the 3n × 3n matrix is banded with
// half-bandwidth 3b + 2 when M, C, K have half-bandwidth b. The method is stiffly accurate
// (c_3 = 1, b_j = a_3j): Y_{n+1} = Q_3, Ẏ_{n+1} = V_3, and Ÿ_{n+1} = A_3 satisfies equilibrium at
// t_{n+1} exactly.
//
// The error estimate (Hairer & Wanner 1996, Eqs. IV.8.19–8.20, as RADAU5 computes it): with
// Z_i = X_i − x_n, γ0 the real eigenvalue of A, e = γ0 (d_1, d_2, d_3),
// d = (−(13 + 7√6)/3, (−13 + 7√6)/3, −1/3),
//   err = (I − h γ0 J)⁻¹ [h γ0 f(t_n, x_n) + Σ_i e_i Z_i],   J = [0 I; −M⁻¹K −M⁻¹C] at t_{n+1}:
// the difference of the order-5 solution and an embedded order-3 one, filtered by
// (I − h γ0 J)⁻¹ so that it stays bounded on the stiff (heavily damped) modes. In the second-order
// unknowns, with g = h γ0: (M + g C + g² K) err_v = M r_v − g K r_y, err_y = r_y + g err_v.
// Its displacement part is the step's local error: ‖err_y‖∞ / S, S as for the other methods.
#include "time_integration/radau.hpp"

#include "contracts/contracts.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "time_integration/recorder.hpp"
#include "time_integration/run_core.hpp"
#include "time_integration/stepper.hpp"
#include "time_integration/step_control.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <string>
#include <utility>

namespace flexb::integ::detail {

namespace {

/// The Radau IIA tableau (s = 3), its square and the estimate's weights.
struct Tableau {
  std::array<double, 3> c{};
  std::array<std::array<double, 3>, 3> a{};
  std::array<std::array<double, 3>, 3> a2{};  // A²
  std::array<double, 3> e{};                  // γ0 d_i
  double gamma0 = 0.0;                        // the real eigenvalue of A

  Tableau() {
    const double s6 = std::sqrt(6.0);
    c = {(4.0 - s6) / 10.0, (4.0 + s6) / 10.0, 1.0};
    a = {{{(88.0 - 7.0 * s6) / 360.0, (296.0 - 169.0 * s6) / 1800.0, (-2.0 + 3.0 * s6) / 225.0},
          {(296.0 + 169.0 * s6) / 1800.0, (88.0 + 7.0 * s6) / 360.0, (-2.0 - 3.0 * s6) / 225.0},
          {(16.0 - s6) / 36.0, (16.0 + s6) / 36.0, 1.0 / 9.0}}};
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        a2[i][j] = a[i][0] * a[0][j] + a[i][1] * a[1][j] + a[i][2] * a[2][j];
      }
    }
    // γ0 = 1/u1, u1 the real eigenvalue of A⁻¹ (RADAU5): γ0 = (6 + 81^{1/3} − 9^{1/3})/30.
    gamma0 = (6.0 + std::cbrt(81.0) - std::cbrt(9.0)) / 30.0;
    e = {-gamma0 * (13.0 + 7.0 * s6) / 3.0, gamma0 * (-13.0 + 7.0 * s6) / 3.0, -gamma0 / 3.0};
  }
};

/// One Radau IIA step and its error estimate; storage sized once.
class RadauStep {
public:
  RadauStep(const dyn::SecondOrderSystem& system)
      : system_(system), n_(system.n_dofs()),
        b_(std::clamp<la::Index>(system.bandwidth(), 0, n_ - 1)),
        b3_(std::min<la::Index>(3 * b_ + 2, 3 * n_ - 1)), lu3_(3 * n_), lu1_(n_),
        g_(la::zeros(3 * n_, 3 * n_)), e_(la::zeros(n_, n_)), rhs3_(la::zeros(3 * n_)),
        x3_(la::zeros(3 * n_)), ry_(la::zeros(n_)), rv_(la::zeros(n_)), rhs1_(la::zeros(n_)),
        err_y_(la::zeros(n_)), err_v_(la::zeros(n_)) {
    for (std::size_t i = 0; i < 3; ++i) {
      q_[i] = la::zeros(n_);
      v_[i] = la::zeros(n_);
      acc_[i] = la::zeros(n_);
    }
  }

  /// out = the step of size h from s; err_y() its displacement error estimate.
  StepResult step(const State& s, const double h, State& out) {
    for (std::size_t i = 0; i < 3; ++i) {
      t_fail_ = s.t + tab_.c[i] * h;
      const dyn::FormResult formed = system_.matrices(t_fail_, m_[i]);
      if (!formed.formed()) {
        failure_reason_ = formed.reason;
        return StepResult::system_failure;
      }
    }
    if (!assemble(s, h)) {
      return StepResult::non_finite;
    }
    lu3_.factor(g_, b3_, b3_);
    ++factorisations_;
    if (lu3_.pivot_status() != la::Status::success) {
      return StepResult::singular;
    }
    lu3_.solve(rhs3_, x3_);
    stages(s, h);
    out.t = s.t + h;
    out.y = q_[2];
    out.v = v_[2];
    out.a = acc_[2];
    if (!out.y.allFinite() || !out.v.allFinite() || !out.a.allFinite()) {
      return StepResult::non_finite;
    }
    return estimate(s, h) ? StepResult::ok : StepResult::singular;
  }

  [[nodiscard]] const la::Vector& err_y() const { return err_y_; }
  [[nodiscard]] long factorisations() const { return factorisations_; }
  [[nodiscard]] const char* failure_reason() const { return failure_reason_; }
  [[nodiscard]] double t_fail() const { return t_fail_; }

private:
  /// The 3n × 3n stage matrix (band only; zero elsewhere from the constructor) and its
  /// right-hand side; false when an entry is not finite.
  bool assemble(const State& s, const double h) {
    double sum = 0.0;  // NaN or inf when an entry is
    for (la::Index j = 0; j < n_; ++j) {
      const BandRows r = band_rows(j, n_, b_);
      for (la::Index k = r.first; k <= r.last; ++k) {
        for (std::size_t i = 0; i < 3; ++i) {
          const double mk = m_[i].M(k, j);
          const double ck = h * m_[i].C(k, j);
          const double kk = h * h * m_[i].K(k, j);
          for (std::size_t l = 0; l < 3; ++l) {
            const double g = (i == l ? mk : 0.0) + tab_.a[i][l] * ck + tab_.a2[i][l] * kk;
            g_(3 * k + static_cast<la::Index>(i), 3 * j + static_cast<la::Index>(l)) = g;
            sum += g * 0.0;
          }
        }
      }
    }
    for (std::size_t i = 0; i < 3; ++i) {
      rv_ = m_[i].F;
      rv_.noalias() -= m_[i].C * s.v;
      ry_ = s.y + (tab_.c[i] * h) * s.v;
      rv_.noalias() -= m_[i].K * ry_;
      for (la::Index k = 0; k < n_; ++k) {
        rhs3_(3 * k + static_cast<la::Index>(i)) = rv_(k);
      }
    }
    return sum == 0.0 && rhs3_.allFinite();
  }

  /// The stage accelerations, velocities and displacements from the solution x3_.
  void stages(const State& s, const double h) {
    for (std::size_t i = 0; i < 3; ++i) {
      for (la::Index k = 0; k < n_; ++k) {
        acc_[i](k) = x3_(3 * k + static_cast<la::Index>(i));
      }
    }
    for (std::size_t i = 0; i < 3; ++i) {
      v_[i] = s.v;
      q_[i] = s.y + (tab_.c[i] * h) * s.v;
      for (std::size_t l = 0; l < 3; ++l) {
        v_[i] += (h * tab_.a[i][l]) * acc_[l];
        q_[i] += (h * h * tab_.a2[i][l]) * acc_[l];
      }
    }
  }

  /// err = (I − g J)⁻¹ [g f(x_n) + Σ e_i Z_i] with J at t_{n+1} (file comment); false when
  /// M + g C + g² K is singular.
  bool estimate(const State& s, const double h) {
    const double g = h * tab_.gamma0;
    ry_ = g * s.v;
    rv_ = g * s.a;
    for (std::size_t i = 0; i < 3; ++i) {
      ry_ += tab_.e[i] * (q_[i] - s.y);
      rv_ += tab_.e[i] * (v_[i] - s.v);
    }
    const dyn::SystemMatrices& m = m_[2];
    for (la::Index j = 0; j < n_; ++j) {
      const BandRows r = band_rows(j, n_, b_);
      for (la::Index k = r.first; k <= r.last; ++k) {
        e_(k, j) = m.M(k, j) + g * m.C(k, j) + g * g * m.K(k, j);
      }
    }
    lu1_.factor(e_, b_, b_);
    if (lu1_.pivot_status() != la::Status::success) {
      return false;
    }
    rhs1_.noalias() = m.M * rv_;
    rhs1_.noalias() -= g * (m.K * ry_);
    lu1_.solve(rhs1_, err_v_);
    err_y_ = ry_ + g * err_v_;
    return true;
  }

  const dyn::SecondOrderSystem& system_;
  Tableau tab_;
  la::Index n_;
  la::Index b_;   // the system's half-bandwidth
  la::Index b3_;  // the stage matrix's
  la::StepSolver lu3_;
  la::StepSolver lu1_;
  std::array<dyn::SystemMatrices, 3> m_;
  la::Matrix g_;
  la::Matrix e_;
  la::Vector rhs3_;
  la::Vector x3_;
  std::array<la::Vector, 3> q_;
  std::array<la::Vector, 3> v_;
  std::array<la::Vector, 3> acc_;
  la::Vector ry_;
  la::Vector rv_;
  la::Vector rhs1_;
  la::Vector err_y_;
  la::Vector err_v_;
  long factorisations_ = 0;
  double t_fail_ = 0.0;
  const char* failure_reason_ = "";
};

/// The error rule of the run (RADAU5's, Hairer & Wanner 1996, Sec. IV.8, with Gustafsson's
/// predictive controller): with the normalised estimate q = err/τ, τ = tol^{4/5}, a trial is
/// accepted when q ≤ 1; the next step is h/quot, quot = clamp(q^{1/4}/0.7, 1/max_factor, 5)
/// (so h grows by at most max_factor and shrinks by at most 5), after an acceptance that
/// follows another one quot = max(quot, clamp((h_prev/h)(q²/q_prev)^{1/4}/0.7, …)) (the
/// predictive step: it anticipates a growing estimate and spares rejections), and no increase
/// right after a rejection. The exponent 1/4: the estimate is O(h⁴) (the local error of the
/// embedded order-3 solution). τ = tol^{4/5}: a step h with estimate τ ∝ h⁴ leaves the order-5
/// solution a global error ∝ h⁵ ∝ τ^{5/4} = tol, so the run's global error relative to S
/// follows tol itself (docs/integrators.md), as RADAU5 maps its tolerance (there tol^{2/3},
/// which makes its local error ∝ tol). The safety factor 0.7 (RADAU5: 0.9): the estimate of an
/// oscillating solution varies with the phase of the step by a factor ~5 at equal h, and 0.9
/// rejected one attempt in 7 on Yuh–Young's test case 1; 0.7 rejects one in 30 and, at equal
/// error, takes 12 % less CPU (bench_integration, BM_RadauTestCase1).
class RadauControl {
public:
  RadauControl(const Options& o, const double dt_cap)
      : adaptive_(o.control == StepControl::error), tol_(std::pow(o.tolerance, 0.8)),
        growth_(o.max_factor), cap_(dt_cap), dt_(std::min(o.dt, dt_cap)) {}
  [[nodiscard]] double proposed() const { return dt_; }
  [[nodiscard]] bool adaptive() const { return adaptive_; }
  /// The verdict on a trial of step h with relative estimate err (clipped: shortened to t_end).
  Verdict judge(const double h, const double err, const bool clipped) {
    Verdict v;
    if (!adaptive_) {
      return v;
    }
    constexpr double kSafety = 0.7;
    constexpr double kMaxShrink = 5.0;
    const double q = err / tol_;
    const double quot_min = 1.0 / growth_;
    double quot = std::clamp(std::sqrt(std::sqrt(q)) / kSafety, quot_min, kMaxShrink);
    if (q > 1.0) {
      rejected_last_ = true;
      have_previous_ = false;
      dt_ = h / std::max(quot, 1.0 / kSafety);
      v.accepted = false;
      return v;
    }
    if (have_previous_) {
      const double predictive =
          (h_prev_ / h) * std::sqrt(std::sqrt(q * q / q_prev_)) / kSafety;
      quot = std::max(quot, std::clamp(predictive, quot_min, kMaxShrink));
    }
    if (!clipped) {
      v.at_growth_limit = quot <= quot_min;
      double next = h / quot;
      if (rejected_last_) {
        next = std::min(next, h);
      }
      dt_ = std::min(next, cap_);
      h_prev_ = h;
      q_prev_ = std::max(1e-2, q);
      have_previous_ = true;
    }
    rejected_last_ = false;
    return v;
  }

private:
  bool adaptive_;
  double tol_;
  double growth_;
  double cap_;
  double dt_;
  bool rejected_last_ = false;
  bool have_previous_ = false;  // an accepted step before this one (the predictive controller)
  double h_prev_ = 0.0;
  double q_prev_ = 1.0;
};

/// The rows handed to the sink: as the Recorder hands them (interfaces/time_integration.md), and
/// with an output interval a grid state inside a step is the quintic Hermite interpolant
/// (quintic_interpolate) instead of the Recorder's cubic one, which would double the run's
/// error on a 1 ms grid (measured on test case 1: 5.9e-7 against 3.3e-7 m at tol = 1e-5).
class RadauOutput {
public:
  RadauOutput(const Sink& sink, const Options& o, const dyn::SecondOrderSystem& system)
      : sink_(sink), recorder_(sink, o, system), t0_(o.t_start), interval_(o.output_interval),
        at_{0.0, la::zeros(system.n_dofs()), la::zeros(system.n_dofs()),
            la::zeros(system.n_dofs())} {}
  void start(const State& s) { recorder_.start(s); }
  void accepted(const State& before, const State& after, const double h, const double error,
                const long steps, const bool at_end) {
    if (interval_ <= 0.0 || !sink_) {
      recorder_.accepted(before, after, h, error, steps, at_end);
      return;
    }
    const double slack = 1e-9 * interval_;  // an output time this close to t_end is the end row
    for (double t_k = t0_ + static_cast<double>(next_k_) * interval_;
         t_k <= after.t && !(at_end && t_k > after.t - slack);
         t_k = t0_ + static_cast<double>(++next_k_) * interval_) {
      quintic_interpolate(before, after, t_k, at_);
      emit(at_, h, error, steps);
    }
    if (at_end) {
      emit(after, h, error, steps);
    }
  }
  [[nodiscard]] long calls() const { return recorder_.calls() + calls_; }

private:
  void emit(const State& s, const double h, const double error, const long steps) {
    sink_(Sample{s, h, error, steps});
    ++calls_;
  }
  const Sink& sink_;
  Recorder recorder_;  // the first row, and every row without an output interval
  double t0_;
  double interval_;
  long next_k_ = 1;
  long calls_ = 0;
  State at_;
};

/// One Radau IIA run: the step, the rule and the rows on the shared state (RunCore).
class RadauRun final : public RunCore {
public:
  RadauRun(const dyn::SecondOrderSystem& system, const la::Vector& y0, const la::Vector& v0,
           const Options& o, const Sink& sink)
      : RunCore(system, y0, v0, o), step_(system),
        control_(o, o.dt_max > 0.0 ? o.dt_max : span_), output_(sink, o, system) {}

  /// Ÿ(t_0) by Eq. (42), the first row and the error scale's floor; false on failure.
  bool start() {
    dyn::SystemMatrices initial;
    if (!initial_state(initial)) {
      return false;
    }
    output_.start(current_);
    if (control_.adaptive()) {
      floor_scale(initial);
    }
    started_ = true;
    return true;
  }

  Summary finish(const Observable& observable, const double observable_start,
                 const std::clock_t cpu_start) {
    return RunCore::finish(observable, observable_start, cpu_start, started_, output_.calls(),
                           step_.factorisations());
  }

private:
  /// One step attempt; false when the run stops.
  bool attempt() override {
    const double remaining = o_.t_end - current_.t;
    double h = control_.proposed();
    const bool clipped = h >= remaining - eps_t_;
    if (clipped) {
      h = remaining;
    }
    if (!stepped(step_.step(current_, h, trial_), h)) {
      return false;
    }
    if (!place_trial(h, clipped, control_.adaptive())) {
      return false;
    }
    const double y_norm = trial_.y.cwiseAbs().maxCoeff();
    const double err = stats_.relative_error(step_.err_y().cwiseAbs().maxCoeff(), y_norm);
    const Verdict verdict = control_.judge(h, err, clipped);
    if (!verdict.accepted) {
      ++summary_.rejected;
      return !collapsed(control_.proposed(), kRule);
    }
    bool at_end = false;
    if (!accept(output_, Accepted{h, clipped, verdict.at_growth_limit, err, y_norm}, at_end)) {
      return false;
    }
    return at_end || !control_.adaptive() || !collapsed(control_.proposed(), kRule);
  }

  /// The step's result as a status; false when the run stops (allocates only then).
  bool stepped(const StepResult result, const double h) {
    if (result == StepResult::ok) {
      return true;
    }
    const std::string where =
        " the step from t = " + format_value(current_.t) + " s with dt = " + format_value(h) + " s";
    switch (result) {
      case StepResult::ok: return true;
      case StepResult::singular:
        return stop(Status::singular_system,
                    "the Radau IIA stage matrix (or M + g C + g^2 K of its error estimate) of" +
                        where + " is numerically singular");
      case StepResult::non_finite:
        return stop(Status::non_finite, "a non-finite value appeared in" + where +
                                            " (the matrices, the stage equations or the state)");
      case StepResult::system_failure:
        return stop(Status::system_failure, "the system matrices at t = " +
                                                format_value(step_.t_fail()) + " s (a stage of" +
                                                where + ") could not be formed: " +
                                                step_.failure_reason());
    }
    return false;
  }

  static constexpr std::string_view kRule = "error-controlled Radau IIA";
  RadauStep step_;
  RadauControl control_;
  RadauOutput output_;
  bool started_ = false;
};

}  // namespace

void quintic_interpolate(const State& before, const State& after, const double t, State& out) {
  const double h = after.t - before.t;
  const double th = h > 0.0 ? std::clamp((t - before.t) / h, 0.0, 1.0) : 1.0;
  // The basis as polynomials in θ (coefficients of θ⁰ … θ⁵): values, Ẏ·h, Ÿ·h² at θ = 0, 1.
  static constexpr std::array<std::array<double, 6>, 6> kBasis{{
      {1.0, 0.0, 0.0, -10.0, 15.0, -6.0},  // Y_n
      {0.0, 1.0, 0.0, -6.0, 8.0, -3.0},    // h Ẏ_n
      {0.0, 0.0, 0.5, -1.5, 1.5, -0.5},    // h² Ÿ_n
      {0.0, 0.0, 0.0, 10.0, -15.0, 6.0},   // Y_{n+1}
      {0.0, 0.0, 0.0, -4.0, 7.0, -3.0},    // h Ẏ_{n+1}
      {0.0, 0.0, 0.0, 0.5, -1.0, 0.5},     // h² Ÿ_{n+1}
  }};
  std::array<std::array<double, 3>, 6> w{};  // value, d/dθ, d²/dθ² of each basis polynomial
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& c = kBasis[k];
    w[k][0] = c[0] + th * (c[1] + th * (c[2] + th * (c[3] + th * (c[4] + th * c[5]))));
    w[k][1] = c[1] + th * (2.0 * c[2] + th * (3.0 * c[3] + th * (4.0 * c[4] + th * 5.0 * c[5])));
    w[k][2] = 2.0 * c[2] + th * (6.0 * c[3] + th * (12.0 * c[4] + th * 20.0 * c[5]));
  }
  const std::array<const la::Vector*, 6> y{&before.y, &before.v, &before.a,
                                           &after.y,  &after.v,  &after.a};
  const std::array<double, 6> scale{1.0, h, h * h, 1.0, h, h * h};
  out.t = t;
  out.y.setZero();
  out.v.setZero();
  out.a.setZero();
  for (std::size_t k = 0; k < 6; ++k) {
    out.y += (w[k][0] * scale[k]) * *y[k];
    if (h > 0.0) {
      out.v += (w[k][1] * scale[k] / h) * *y[k];
      out.a += (w[k][2] * scale[k] / (h * h)) * *y[k];
    }
  }
  if (!(h > 0.0)) {
    out.v = after.v;
    out.a = after.a;
  }
}

}  // namespace flexb::integ::detail

namespace flexb::integ::detail {

Summary integrate_radau(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                        const la::Vector& v0, const Options& options, const Sink& sink,
                        const Observable& observable) {
  const std::clock_t cpu_start = std::clock();
  RadauRun run(system, y0, v0, options, sink);
  if (const double n = estimated_steps(options); n > static_cast<double>(options.max_steps)) {
    run.stop(Status::budget_exceeded, "a constant step of " + format_value(options.dt) +
                                          " s needs " + format_value(n) +
                                          " steps, more than max_steps = " +
                                          std::to_string(options.max_steps));
    return run.finish({}, 0.0, cpu_start);
  }
  if (!run.start()) {
    return run.finish({}, 0.0, cpu_start);
  }
  const double observable_start = observable ? observable(run.current()) : 0.0;
  run.advance();
  return run.finish(observable, observable_start, cpu_start);
}

}  // namespace flexb::integ::detail
