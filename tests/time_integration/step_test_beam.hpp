// Shared by the time-stepping tests of the planar beam (test_step_allocations.cpp,
// test_band_storage.cpp): test case 1's beam and the options of one method and step control.
#pragma once

#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "time_integration/time_integration.hpp"

namespace flexb::testing {

/// Test case 1's beam (Table 4.1 profile L = 0.525 − 0.1145 t, root force; Yuh & Young's
/// ρA, EI) of `elements` elements, with or without Yuh–Young's damping; or the same beam
/// driven by another profile.
inline dyn::BeamSystem step_test_beam(const bool damped,
                                      const kin::AxialProfile& profile = kin::polynomial(
                                          0.525, -0.1145, 0.0),
                                      const int elements = 4) {
  db::ModelSpec spec = db::protruding_beam_spec(elements, 0.018389, 0.098288);
  spec.profile = profile;
  spec.cause = db::Cause::root_force;
  if (damped) {
    spec.damping.kind = db::DampingKind::yuh_young;
  }
  spec.effects = db::implied_effects(spec);
  return dyn::BeamSystem{db::Model(spec)};
}

/// Options of a method and step control with the initial (or constant) step dt, the error
/// rule's tolerance and the jerk rule's J_cr; the rest the defaults.
inline integ::Options step_test_options(const integ::Method method,
                                        const integ::StepControl control, const double dt,
                                        const double tolerance, const double jerk_critical) {
  integ::Options o;
  o.method = method;
  o.control = control;
  o.dt = dt;
  o.tolerance = tolerance;
  o.jerk_critical = jerk_critical;
  return o;
}

}  // namespace flexb::testing
