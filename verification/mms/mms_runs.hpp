// The runs of the manufactured-solution tests: the beam, the two L(t), one integration of the
// finite-element model from the manufactured initial state and its error at t_end.
#pragma once

#include "manufactured_solution.hpp"
#include "yuh_young_beam.hpp"

#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "time_integration/time_integration.hpp"

#include <algorithm>
#include <cmath>

namespace flexb::mms {

/// Yuh & Young's beam (SRS Sec. 5.3.1): ρA = 0.018389 kg/m, EI = 0.098288 N m².
inline constexpr double kRhoA = testing::kYuhYoungRhoA;
inline constexpr double kEI = testing::kYuhYoungEI;
/// The span of every run, s: a quarter period of s(t) at ω = 10 rad/s and more.
inline constexpr double kSpan = 0.2;

/// Extending, L̇ = 0.4 … 0.64 m/s, L̈ = 1.2 m/s² over the span (L from 0.8 to 0.904 m).
inline kin::AxialProfile extending() { return kin::polynomial(0.8, 0.4, 1.2); }
/// Retracting, L̇ = −0.4 … −0.64 m/s, L̈ = −1.2 m/s² (L from 1.0 to 0.896 m).
inline kin::AxialProfile retracting() { return kin::polynomial(1.0, -0.4, -1.2); }

/// The model of n elements with the solution's profile and the given cause of the axial motion.
inline db::Model mms_model(const int n, const ManufacturedSolution& mms, const db::Cause cause) {
  db::ModelSpec spec = db::protruding_beam_spec(n, kRhoA, kEI);
  spec.cause = cause;
  spec.profile = mms.profile();
  spec.effects = db::implied_effects(spec);
  return db::Model(spec);
}

/// The errors at t_end of one run (m): the tip deflection's and the largest nodal deflection's.
struct RunError {
  double tip = 0.0;
  double nodal_max = 0.0;
  double tip_value = 0.0;  ///< the computed tip deflection at t_end, m
  bool completed = false;
};

/// One constant-step run of model (its elements equal, from the wall) from the solution's state
/// at t = 0 to kSpan, driven by the solution's source and tip loads.
inline RunError mms_run_on(const ManufacturedSolution& mms, const db::Model& model,
                           const integ::Method method, const double dt) {
  const int n = model.n_elements();
  const dyn::BeamSystem system(model, mms.load());
  integ::Options o;
  o.method = method;
  o.control = integ::StepControl::constant;
  o.t_end = kSpan;
  o.dt = dt;
  o.max_rows = 1;
  const integ::Summary r = integ::integrate(system, mms.nodal(model, 0.0, false),
                                            mms.nodal(model, 0.0, true), o);
  RunError e;
  e.completed = r.status == integ::Status::completed;
  const la::Vector exact = mms.nodal(model, kSpan, false);
  for (int k = 1; k <= n; ++k) {
    const la::Index f = model.free_dof(model.node_dof(k, 0));
    const double d = std::abs(r.final_state.y(f) - exact(f));
    e.nodal_max = std::max(e.nodal_max, d);
    if (k == n) {
      e.tip = d;
      e.tip_value = r.final_state.y(f);
    }
  }
  return e;
}

/// mms_run_on with the model of n elements and the solution's own cause.
inline RunError mms_run(const ManufacturedSolution& mms, const int n, const integ::Method method,
                        const double dt) {
  return mms_run_on(mms, mms_model(n, mms, mms.cause()), method, dt);
}

}  // namespace flexb::mms
