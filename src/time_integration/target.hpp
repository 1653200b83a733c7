// Time integration, internal: method "auto" (R-INT-23) — a run for an absolute error target,
// its method and tolerance chosen (choose_for_target) and its global error checked against a
// run at its tolerance / √10 (docs/integrators.md). Not part of the module's interface.
#pragma once

#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "time_integration/time_integration.hpp"

namespace flexb::integ::detail {

/// integrate() of the method the options name (no error target); defined in
/// time_integration.cpp. Pre: the options and the initial state checked.
[[nodiscard]] Summary integrate_method(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                                       const la::Vector& v0, const Options& options,
                                       const Sink& sink, const Observable& observable);

/// integrate() with options.error_target > 0: the chosen method at the chosen tolerance, its
/// rows kept; the run at the tolerance / √10; the first run whose estimated error (its rows'
/// difference from the next finer run's, extrapolated) is at most kTargetAccept · target (at
/// the target DOFs) is delivered: its
/// rows handed to sink, its summary returned with the choice, the runs made and the estimate.
/// Pre: as integrate(), target_dofs inside the system.
[[nodiscard]] Summary integrate_to_target(const dyn::SecondOrderSystem& system,
                                          const la::Vector& y0, const la::Vector& v0,
                                          const Options& options, const Sink& sink,
                                          const Observable& observable);

}  // namespace flexb::integ::detail
