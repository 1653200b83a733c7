// Module: peer solvers (behaviour-hiding module beyond the thesis's thirteen; see
// module-guide/MG.md and interfaces/peer_solvers.md).
// Secret: how a third-party ODE/DAE code is called — which library (SUNDIALS 6.4: CVODE and
// IDA, Hindmarsh et al. 2005), how flexb's second-order system M(t) Ÿ + C(t) Ẏ + K(t) Y = F(t)
// is handed to it (first-order form for CVODE, implicit residual for IDA, dense Newton with the
// exact Jacobian), how its output is read at given times (the code's own interpolant) and how
// its failures become a status. Whether the library is built in at all is also hidden here:
// without it available() is false and integrate() returns Status::unavailable.
//
//   CVODE (BDF, variable order ≤ 5):  x = [Y, Ẏ],  ẋ = [Ẏ, M⁻¹(F − C Ẏ − K Y)],
//                                      ∂ẋ/∂x = [0, I; −M⁻¹K, −M⁻¹C]
//   IDA (BDF, variable order ≤ 5):    G(t, x, ẋ) = [Ẏ' − Ẏ, M Ẏ' + C Ẏ + K Y − F] = 0,
//                                      ∂G/∂x + c_j ∂G/∂ẋ = [c_j I, −I; K, c_j M + C]
// with M, C, K, F formed by the system at each time the code asks for (cached per t).
//
// Hindmarsh, A. C., Brown, P. N., Grant, K. E., Lee, S. L., Serban, R., Shumaker, D. E. &
// Woodward, C. S. (2005). SUNDIALS: Suite of nonlinear and differential/algebraic equation
// solvers. ACM Trans. Math. Softw. 31(3), 363–396.
#pragma once

#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flexb::peer {

/// The third-party codes (stable names: to_string).
enum class Solver {
  cvode_bdf,  ///< "cvode-bdf": SUNDIALS CVODE, BDF, dense Newton, on the first-order form
  ida,        ///< "ida": SUNDIALS IDA (BDF) on the implicit residual
};

[[nodiscard]] std::string_view to_string(Solver solver);
/// The solver of a stable name; empty when the name is unknown.
[[nodiscard]] std::optional<Solver> solver_from_string(std::string_view name);
/// Every solver, in the order above.
[[nodiscard]] std::span<const Solver> all_solvers();

/// Whether flexb was built with the library (CMake found SUNDIALS and FLEXB_WITH_SUNDIALS=ON).
[[nodiscard]] bool available() noexcept;
/// The library and its version ("SUNDIALS 6.4.1"), or why there is none: "flexb was built
/// without SUNDIALS (install the Debian package libsundials-dev and rebuild)".
[[nodiscard]] std::string description();

enum class Status {
  completed,        ///< reached t_end
  solver_failure,   ///< the code stopped with an error (its message in Summary::message)
  system_failure,   ///< M, C, K, F could not be formed, or M was numerically singular
  budget_exceeded,  ///< Options::max_steps steps before t_end
  unavailable,      ///< flexb was built without the library (description())
};

[[nodiscard]] std::string_view to_string(Status status);

/// A run's options. Times in s.
struct Options {
  Solver solver = Solver::cvode_bdf;
  double t_start = 0.0;
  double t_end = 1.0;                    ///< > t_start
  double relative_tolerance = 1e-6;      ///< the code's rtol, in [1e-14, 1)
  /// The code's absolute tolerances: atol of each displacement DOF (m or rad) and of each
  /// velocity DOF (m/s or rad/s); > 0 each (a state that starts at zero needs one).
  double absolute_tolerance_y = 1e-9;
  double absolute_tolerance_v = 1e-7;
  long max_steps = 1000000;              ///< ≥ 1
  double initial_dt = 0.0;               ///< ≥ 0; 0: the code's own estimate
};

/// The state at an output time: t (s), Y and Ẏ over the free DOFs.
using Sink = std::function<void(double t, const la::Vector& y, const la::Vector& v)>;

struct Summary {
  Status status = Status::completed;
  std::string message;          ///< for a status other than completed: where and why
  long steps = 0;               ///< the code's accepted steps
  long rejected = 0;            ///< error-test and nonlinear-convergence failures
  long function_evaluations = 0;  ///< right-hand sides (CVODE) or residuals (IDA)
  long jacobian_evaluations = 0;
  long formations = 0;          ///< times M, C, K, F were formed (distinct t)
  double dt_min = 0.0;          ///< smallest accepted step, s (0 when none)
  double dt_max = 0.0;          ///< largest accepted step, s
  int last_order = 0;           ///< the BDF order of the last step
  double t_reached = 0.0;       ///< the code's time when it stopped, s
  double cpu_seconds = 0.0;     ///< processor time of the run (std::clock), set-up included
};

/// Pre-conditions of a run (InvalidArgument naming the field, its value and the range):
/// the options above; y0, v0 of size system.n_dofs() and finite; output_times ascending within
/// [t_start, t_end].
void check_run(const dyn::SecondOrderSystem& system, const la::Vector& y0, const la::Vector& v0,
               const Options& options, std::span<const double> output_times);

/// Integrates the system from (y0, v0) at t_start to t_end with the chosen code, calling sink
/// at each output time with the state from the code's own interpolant (CVodeGetDky /
/// IDAGetDky of the step that covers it). Pre: check_run. Without the library: status
/// unavailable (no call of the sink).
[[nodiscard]] Summary integrate(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                                const la::Vector& v0, const Options& options,
                                std::span<const double> output_times, const Sink& sink);

}  // namespace flexb::peer
