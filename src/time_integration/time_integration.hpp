// Module: time integration (behaviour-hiding module of its own; see module-guide/MG.md).
// Secret: the integration method and the step-size control — how the state (Y, Ẏ, Ÿ) of a
// second-order system M(t) Ÿ + C(t) Ẏ + K(t) Y = F(t) is advanced from t to t + Δt and how Δt
// is chosen. Dynamic equations only forms the matrices at a given t (dyn::SecondOrderSystem);
// this module decides when to ask for them.
//
// Methods
//  - Newmark, N. M. (1959). A method of computation for structural dynamics. J. Eng. Mech. Div.
//    ASCE 85(EM3), 67–94. Parameters (α, δ) as the thesis names them (App. C, Eqs. 34–45): α is
//    Newmark's β (displacement weight), δ is Newmark's γ (velocity weight). Default α = 1/4,
//    δ = 1/2 (average acceleration: unconditionally stable, second order, no numerical damping).
//    Equilibrium at t + Δt with the matrices formed at t + Δt (App. C, Eq. 43–45).
//  - Generalised-α: Chung, J. & Hulbert, G. M. (1993). A time integration algorithm for
//    structural dynamics with improved numerical dissipation: the generalized-α method.
//    J. Appl. Mech. 60, 371–375. From the spectral radius at infinity ρ∞ ∈ [0, 1]:
//    α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = 1/2 − α_m + α_f, β = (1 − α_m + α_f)²/4.
//    Equilibrium at t_{n+1−α_f}; all matrices and F are formed at t_{n+1−α_f}, where
//    (1−α_m) Ÿ_{n+1} + α_m Ÿ_n approximates Ÿ to second order (Chung & Hulbert, Sec. 3).
//
//  - Radau IIA (3 stages, order 5, stiffly accurate, L-stable): Hairer, E. & Wanner, G. (1996).
//    Solving Ordinary Differential Equations II, 2nd ed., Sec. IV.5 and IV.8. The three stage
//    equilibria (each with its own matrices) solved as one linear system; its own embedded error
//    estimate (IV.8.19–8.20) for the error rule (exponent 1/4), quintic Hermite dense output
//    (radau.hpp, docs/integrators.md). Constant or error control only.
//
// Step controls
//  - constant: Δt fixed (the last step is shortened to land on t_end).
//  - jerk: the thesis's adaptive rule (App. C II, Eqs. 46–50): J = (Ÿ_n − Ÿ_{n−1})/Δt_n,
//    Ĵ_n = max_i |J_i|, J_n = Ĵ_n Δt_n³, Δt_{n+1} = Δt_n (J_cr/J_n)^{1/3}; the factor is limited
//    to [1/4, 4]; no increase right after a decrease and vice versa (the step is then kept).
//    Above Options::jerk_scale J_cr is taken relative to ‖Y‖∞ (beyond the thesis: its J_cr is an
//    absolute displacement, under which a growing solution's step shrinks without end).
//  - error: local-error control with step rejection. Local displacement error estimate of
//    Zienkiewicz, O. C. & Xie, Y. M. (1991). A simple error estimator and adaptive time stepping
//    procedure for dynamic analysis. Earthquake Eng. Struct. Dyn. 20, 871–887:
//    e_{n+1} = (β − 1/6) Δt² (Ÿ_{n+1} − Ÿ_n), used with the method's own β. A step is accepted
//    when ‖e‖∞ ≤ tol · S, S = the largest ‖Y‖∞ seen so far, and at least the loading's
//    static deflection ‖K⁻¹F‖∞ at t_0 and t_end (a load applied suddenly to a beam at rest);
//    the next step is
//    Δt · clamp(0.9 (tol S/‖e‖∞)^{1/3}, 0.2, 2) (no increase right after a rejection).
// Every run, whatever its control, accumulates the same estimate, so every summary reports an
// estimated error.
#pragma once

#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace flexb::integ {

enum class Method {
  newmark,            ///< Newmark (α, δ), App. C
  generalized_alpha,  ///< Chung & Hulbert (1993), from ρ∞
  radau_iia,          ///< Radau IIA, 3 stages, order 5 (Hairer & Wanner 1996); constant or error
};

enum class StepControl {
  constant,  ///< fixed Δt
  jerk,      ///< App. C II, Eqs. 46–50 (J_cr)
  error,     ///< Zienkiewicz–Xie local error estimate, user tolerance, step rejection
};

enum class Status {
  completed,       ///< reached t_end (growth of the solution is physics, not a failure)
  non_finite,      ///< a NaN or ±inf appeared in the state; stopped at the last finite state
  step_collapse,   ///< the adaptive step fell below the floor Δt_floor
  singular_system, ///< M at t_0 or the effective matrix K̂ was numerically singular
  interrupted,     ///< Options::stop_requested returned true; stopped at the last accepted state
  system_failure,  ///< the system could not form its matrices (dyn::FormStatus::numerical_failure)
  budget_exceeded, ///< Options::max_steps attempts or max_wall_seconds used up before t_end
  time_stalled,    ///< a step did not advance t (Δt below the rounding unit of t)
  growth_bound_exceeded,  ///< max‖Y‖∞/‖Y(t_0)‖∞ passed Options::max_growth
  unresolved_step, ///< an adaptive rule accepted a step that does not resolve the motion
};

[[nodiscard]] std::string_view to_string(Method method);
[[nodiscard]] std::string_view to_string(StepControl control);
[[nodiscard]] std::string_view to_string(Status status);

/// Options of one run. Times in s.
struct Options {
  Method method = Method::newmark;
  double newmark_alpha = 0.25;  ///< α of Eq. (35) (Newmark's β), 0 < α ≤ 1/2
  double newmark_delta = 0.5;   ///< δ of Eq. (34) (Newmark's γ), 1/2 ≤ δ ≤ 1
  double rho_infinity = 0.8;    ///< ρ∞ of generalised-α, 0 ≤ ρ∞ ≤ 1

  StepControl control = StepControl::constant;
  double t_start = 0.0;
  double t_end = 1.0;          ///< > t_start
  double dt = 1e-3;            ///< fixed (constant) or initial (adaptive) step, > 0
  double jerk_critical = 1e-5; ///< J_cr of Eq. (48), > 0 (jerk control)
  /// The state's scale (units of the DOFs, > 0; +inf: the thesis's absolute rule): the jerk rule
  /// measures J_n against J_cr·max(1, ‖Y‖∞/jerk_scale), so J_cr is absolute below it and
  /// relative to the state above it (a growing solution keeps its step, R-INT-2).
  double jerk_scale = 1.0;
  double max_factor = 4.0;     ///< largest change of Δt per step, ≥ 1 (App. C II: 4)
  bool no_reversal = true;     ///< App. C II: no increase right after a decrease and vice versa
  double tolerance = 1e-4;     ///< relative local-error tolerance (error control), > 0
  double dt_floor = 0.0;       ///< step collapse below this; 0 → 1e-12 (t_end − t_start)
  double dt_max = 0.0;         ///< largest step allowed; 0 → t_end − t_start

  /// Call the sink at t_start, at exactly t_start + k·interval (the state interpolated within
  /// its step, interfaces/time_integration.md) and at the last step; 0 → every step.
  double output_interval = 0.0;
  /// With output_interval = 0: at most one row per (t_end − t_start)/max_rows (the first
  /// accepted state at or past each multiple of it), so at most max_rows + 2 rows; 0 → every step.
  long max_rows = 0;

  long max_steps = 10'000'000;  ///< step attempts allowed (accepted + rejected), ≥ 1
  double max_wall_seconds = 0.0; ///< wall-clock budget of the run, s; 0 → none
  double max_growth = 0.0;       ///< bound on max‖Y‖∞/‖Y(t_0)‖∞; 0 → none (growth is physics)
  /// Method "auto" (R-INT-23): > 0 an absolute error target for the DOFs `target_dofs`, in
  /// their units (m for a tip deflection): integrate() chooses the method and the relative
  /// tolerance itself (choose_for_target with the scale error_scale at the start) and checks
  /// the run's global error against a run at its tolerance / √10 (Summary::target_runs,
  /// target_estimate); `method`, `control` and `tolerance` are not used; 0 → off.
  double error_target = 0.0;
  /// The DOFs the error target measures (indices of the system's DOFs); empty: every DOF.
  std::vector<la::Index> target_dofs;

  /// Asked before every step attempt; true stops the run with Status::interrupted at the last
  /// accepted state (e.g. a SIGINT seen by the caller). Empty: never asked.
  std::function<bool()> stop_requested;
};

/// The state at one instant: Y, Ẏ, Ÿ (units of the DOFs, per s, per s²).
struct State {
  double t = 0.0;
  la::Vector y;
  la::Vector v;
  la::Vector a;
};

/// One history row: the state and the step Δt that reached it (0 at t_start).
struct Sample {
  const State& state;
  double dt;
  double error_estimate;  ///< this step's relative local error estimate ‖e‖∞ / S
  long steps;             ///< accepted steps so far (0 at t_start)
};

using Sink = std::function<void(const Sample&)>;
/// An optional scalar of the state (e.g. the energy (4.5)) reported at start and end.
using Observable = std::function<double(const State&)>;

struct Summary {
  Status status = Status::completed;
  std::string message;        ///< for a status other than completed: where and why
  long steps = 0;             ///< accepted steps
  long rejected = 0;          ///< rejected attempts (error control)
  long sink_calls = 0;        ///< rows handed to the sink
  double t_reached = 0.0;     ///< time of the last accepted (finite) state
  double dt_min = 0.0;        ///< smallest accepted step (the final step shortened to land on
                              ///< t_end is not counted unless it is the only one)
  double dt_max = 0.0;        ///< largest accepted step
  double dt_min_after_start = 0.0;  ///< smallest accepted step after the start-up ramp: the
                                    ///< initial step and the steps that followed it at the
                                    ///< growth limit (×max_factor) are left out; the thesis's
                                    ///< Table 1 Δt_min reads this way (see MIS)
  double error_estimate = 0.0;      ///< Σ of the local estimates ‖e_n‖∞ / S (a global bound)
  double max_local_error = 0.0;     ///< largest ‖e_n‖∞ / S
  double last_dt = 0.0;             ///< the last accepted step (s), 0 when none
  double last_error = 0.0;          ///< its local estimate ‖e‖∞ / S
  long factorisations = 0;    ///< LU factorisations of the effective matrix (reused while it
                              ///< is bitwise unchanged: a constant system with a constant step)
  double cpu_seconds = 0.0;   ///< processor time of the run
  double observable_start = 0.0;  ///< the observable at t_start (0 when none)
  double observable_end = 0.0;    ///< the observable at t_reached
  double growth = 1.0;        ///< max ‖Y‖∞ over the run / max(‖Y(t_start)‖∞, tiny): physics
  State final_state;          ///< the last accepted (finite) state
  /// The method, control and relative tolerance the run used (with Options::error_target > 0
  /// the chosen ones, else the options' own), and the scale S of the choice (0 without a target).
  Method method = Method::newmark;
  StepControl control = StepControl::constant;
  double tolerance = 0.0;
  double error_scale = 0.0;
  /// With an error target: the runs made (the delivered one and its checks; cpu_seconds is
  /// their sum) and the delivered run's estimated global error: r/(r − 1) (r = √10) times the
  /// largest difference, over its rows and the target DOFs, from the run at its tolerance / r
  /// (that run's rows interpolated by the quintic Hermite interpolant of Y, Ẏ, Ÿ). After the
  /// last level (kTargetLevels) the estimate of the two finest runs; NaN when the check run did
  /// not complete. 0 / 0 without a target.
  int target_runs = 0;
  double target_estimate = 0.0;
};

/// Method "auto": what integrate() runs for an absolute error target (R-INT-23).
struct TargetChoice {
  Method method = Method::radau_iia;
  StepControl control = StepControl::error;
  double tolerance = 0.0;  ///< the relative tolerance of the error rule
};

/// The smallest and largest error target relative to the scale, target / S, that method "auto"
/// takes (the range of relative tolerances its calibration was measured on, docs/integrators.md).
inline constexpr double kTargetRelativeMin = 1e-10;
inline constexpr double kTargetRelativeMax = 1e-1;
/// The calibration c of method "auto": tolerance = c · target / S (docs/integrators.md, the
/// achieved error over the target on the Chapter 4 scenes).
inline constexpr double kTargetCalibration = 1.0;
/// Method "auto"'s check: a run is delivered when its estimated global error is at most
/// kTargetAccept · target; otherwise the run at its tolerance / √10 is checked in turn, at most
/// kTargetLevels times (the tolerance down by 10⁴; docs/integrators.md).
inline constexpr double kTargetAccept = 3.0;
inline constexpr int kTargetLevels = 8;

/// The method and relative tolerance for an absolute error target (units of the DOFs) on a
/// system whose error scale is `scale` (error_scale): Radau IIA's error rule at
/// tolerance = kTargetCalibration · target / scale, the ratio target / scale clamped to
/// [kTargetRelativeMin, kTargetRelativeMax] (docs/integrators.md: the evidence).
/// Pre: target > 0 and scale > 0, both finite (InvalidArgument).
[[nodiscard]] TargetChoice choose_for_target(double target, double scale);

/// The error rules' scale S at the start of a run: max(‖y0‖∞, the static deflection ‖K⁻¹F‖∞ of
/// the loading at t_start and at t_end) (R-INT-3). 0 when all three are 0.
/// Pre: y0 of size system.n_dofs() with finite entries, t_end > t_start (InvalidArgument).
[[nodiscard]] double error_scale(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                                 double t_start, double t_end);

/// Pre-conditions of the options (InvalidArgument naming the option, its value, the range).
void check_options(const Options& options);

/// The number of steps a constant-step run needs, ⌈(t_end − t_start)/min(dt, dt_max)⌉ (as a
/// double: it may exceed any integer type); 0 for an adaptive control (not known in advance).
[[nodiscard]] double estimated_steps(const Options& options);

/// Integrates the system from Y(t_start) = y0, Ẏ(t_start) = v0; the initial acceleration follows
/// from equilibrium at t_start (Eq. 42). Each accepted state is offered to sink (see
/// Options::output_interval); memory does not grow with the number of steps.
/// Pre: y0, v0 of size system.n_dofs() with finite entries; options valid (InvalidArgument).
/// A numerical failure is the returned status, with the history up to the last finite state.
[[nodiscard]] Summary integrate(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                                const la::Vector& v0, const Options& options,
                                const Sink& sink = {}, const Observable& observable = {});

/// The cubic Hermite basis on a step [t_n, t_n + h] at θ = (t − t_n)/h ∈ [0, 1]:
/// y(t) = h00 y_n + h10 h ẏ_n + h01 y_{n+1} + h11 h ẏ_{n+1}; d00, d10, d11 are the θ-derivatives
/// of h00, h10, h11 (that of h01 is −d00), so ẏ(t) = (d00 (y_n − y_{n+1}) + d10 h ẏ_n +
/// d11 h ẏ_{n+1}) / h. The interpolant of the history rows (interfaces/time_integration.md).
struct HermiteBasis {
  double h00, h10, h01, h11, d00, d10, d11;
};
[[nodiscard]] HermiteBasis hermite_basis(double theta);

/// Initial acceleration from equilibrium M Ÿ = F − K Y − C Ẏ at t (Eq. 42). Returns false when M
/// is numerically singular.
[[nodiscard]] bool initial_acceleration(const dyn::SecondOrderSystem& system, double t,
                                        const la::Vector& y, const la::Vector& v,
                                        la::Vector& a);

}  // namespace flexb::integ
