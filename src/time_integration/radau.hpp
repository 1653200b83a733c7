// Time integration, internal: the three-stage Radau IIA collocation method of order 5 for the
// second-order system, a run of its own (its step, its embedded error estimate, its step rule
// and its dense output). Not part of the module's interface (interfaces/time_integration.md
// states the method; docs/integrators.md gives the reasons for the choice).
//
// Hairer, E. & Wanner, G. (1996). Solving Ordinary Differential Equations II: Stiff and
// Differential-Algebraic Problems, 2nd ed. Springer. Sec. IV.5 (Radau IIA, Table 5.6), Sec. IV.8
// (the embedded error estimate (8.19)–(8.20) and the step-size rule of RADAU5).
#pragma once

#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "time_integration/time_integration.hpp"

namespace flexb::integ::detail {

/// integrate() for Options::method == Method::radau_iia (options and initial state already
/// checked by the caller). Constant or error control (check_options refuses the jerk rule).
[[nodiscard]] Summary integrate_radau(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                                      const la::Vector& v0, const Options& options,
                                      const Sink& sink, const Observable& observable);

/// The quintic Hermite interpolant on a step [t_n, t_n + h] at θ ∈ [0, 1] from Y, Ẏ, Ÿ at both
/// ends (error O(h⁶) in Y, O(h⁵) in Ẏ, O(h⁴) in Ÿ): the dense output of the Radau IIA run.
/// Writes out.t = t, out.y, out.v, out.a into out's storage.
void quintic_interpolate(const State& before, const State& after, double t, State& out);

}  // namespace flexb::integ::detail
