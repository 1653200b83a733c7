// The flexb command: what a run of a beam scene will cost before it runs (steps, CPU time) and
// the warnings of a run whose estimate exceeds its budget (flexb scene-check, flexb run; see
// analyses.hpp and docs/outputs.md).
//
// Method. A constant step's count is exact (integ::estimated_steps). An adaptive rule (jerk,
// error) is probed: the scene itself is integrated for a few hundred step attempts (no rows
// written); if the probe reaches time.end its count is the run's, otherwise the count is
// extrapolated by the frequency of the beam, which sets the step of both rules: with
// ω1 ∝ 1/L(t)² (the clamped-free beam, Eq. (3.32)'s stiffness over its mass), steps ≈ probe
// attempts · ∫ L⁻² dt over the run / ∫ L⁻² dt over the probe. The CPU time is the probe's CPU
// per attempt times the steps (writing rows not included).
#include "dynamic_equations/beam_system.hpp"
#include "flexb/analyses.hpp"
#include "output/output.hpp"
#include "problem_definition/model.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace flexb::cli {

namespace {

constexpr double kProbeSeconds = 0.2;  // wall-clock bound of a probe (a large mesh)
constexpr int kWeightSamples = 2000;   // the profile is smooth: 2000 samples integrate L⁻²

/// ∫ L(t)⁻² dt over [a, b] (trapezoid rule on the profile).
double inverse_square_length(const db::Model& model, const double a, const double b) {
  if (!(b > a)) {
    return 0.0;
  }
  const double h = (b - a) / kWeightSamples;
  double sum = 0.0;
  for (int k = 0; k <= kWeightSamples; ++k) {
    const double L = model.axial_state(a + h * k).L;
    const double w = (k == 0 || k == kWeightSamples) ? 0.5 : 1.0;
    sum += w / (L * L);
  }
  return sum * h;
}

/// The probe's integration: the scene's own system (planar, or spatial: spatial_run_of) from
/// its initial state.
integ::Summary probe_run(const scene::Scene& s, const dyn::BeamSystem& planar,
                         const integ::Options& probe) {
  integ::Options o = probe;  // a tip-error target measures the tips, as in flexb run
  if (s.is_spatial()) {
    const SpatialRun run = spatial_run_of(s);
    o.target_dofs = tip_dofs(run.system);
    return integ::integrate(run.system, run.y0, la::zeros(run.system.n_dofs()), o);
  }
  o.target_dofs = tip_dofs(planar.model());
  return integ::integrate(planar, initial_deflection(s, planar.model()),
                          la::zeros(planar.model().n_dofs()), o);
}

}  // namespace

RunEstimate estimate_run(const scene::Scene& s, const long probe_attempts) {
  const scene::Time& tm = *s.time;
  const dyn::BeamSystem system{db::Model(scene::model_spec(s))};
  const db::Model& model = system.model();
  const integ::Options full = integration_options(tm);
  integ::Options probe = full;
  probe.max_steps = std::max(1L, std::min(full.max_steps, probe_attempts));
  probe.max_wall_seconds = kProbeSeconds;
  probe.output_interval = 0.0;
  const bool constant = full.control == integ::StepControl::constant;
  if (constant) {  // a span of the probe's steps (a longer one would be refused)
    probe.t_end = std::min(full.t_end, full.t_start + static_cast<double>(probe.max_steps) * full.dt);
  }
  RunEstimate e;
  if (!(probe.t_end > probe.t_start)) {  // steps below the rounding unit of t: nothing to probe
    e.exact = true;
    e.steps = integ::estimated_steps(full);
    e.probe_status = integ::Status::time_stalled;
    return e;
  }
  const integ::Summary r = probe_run(s, system, probe);
  e.probe_attempts = r.steps + r.rejected;
  e.probe_t = r.t_reached;
  e.probe_status = r.status;
  e.method = r.method;
  e.tolerance = r.tolerance;
  e.error_scale = r.error_scale;
  const double per_attempt =
      e.probe_attempts > 0 ? r.cpu_seconds / static_cast<double>(e.probe_attempts) : 0.0;
  if (constant) {
    e.exact = true;
    e.steps = integ::estimated_steps(full);
  } else if (r.status == integ::Status::completed) {
    e.exact = true;
    e.steps = static_cast<double>(e.probe_attempts);
  } else if (r.status == integ::Status::budget_exceeded && r.t_reached > full.t_start) {
    e.steps = static_cast<double>(e.probe_attempts) *
              inverse_square_length(model, full.t_start, full.t_end) /
              inverse_square_length(model, full.t_start, r.t_reached);
  }
  e.cpu_seconds = per_attempt * e.steps;
  return e;
}

std::vector<std::string> budget_warnings(const scene::Scene& s, const RunEstimate& e) {
  const scene::Time& tm = *s.time;
  std::vector<std::string> w;
  const std::string how = e.exact ? "" : " (estimated from a probe of " +
                                             std::to_string(e.probe_attempts) + " steps)";
  if (e.steps > static_cast<double>(tm.max_steps)) {
    w.push_back("time.max_steps = " + std::to_string(tm.max_steps) + ": the run needs about " +
                out::format_double(std::round(e.steps)) + " steps" + how +
                "; it will stop with budget-exceeded before time.end (raise time.max_steps or "
                "shorten the run)");
  }
  if (tm.max_wall_seconds > 0.0 && e.cpu_seconds > tm.max_wall_seconds) {
    w.push_back("time.max_wall_seconds = " + out::format_double(tm.max_wall_seconds) +
                ": the run needs about " + out::format_double(e.cpu_seconds) + " s of CPU" + how +
                "; it will stop with budget-exceeded before time.end");
  }
  return w;
}

}  // namespace flexb::cli
