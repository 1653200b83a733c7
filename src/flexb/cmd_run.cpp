// flexb run SCENE --out DIR [--invariants] [--field] [--quiet] [--plot[=FILE]]
// [--animate[=FILE]]: the time history of a beam scene (SRS Sec. 3.4 "flexb run"; outputs in
// docs/outputs.md).
//
// Writes DIR/history.csv (streamed: one row per output interval, at t_start and at the end; the
// file appears under its final name only when the run stops) and then DIR/summary.json (status,
// effects, steps, step sizes, CPU time, energy at both ends, the estimated local error, the
// growth). A run that stops early (NaN, step collapse, SIGINT/SIGTERM) still commits both files,
// the summary saying why it stopped; its exit status is 1. Everything it needs from the physics
// comes from the modules: the model from the scene's effect set (problem definition, data base),
// the initial shape (verification catalogue), the integration (time integration), the
// invariants (invariants), the files (output).
// A spatial scene (beam.model = "spatial", Ch. 6) integrates dyn::SpatialBeamSystem from the
// tip-load shape in y and z (Sec. 6.7.3) with the same integrators and step rules; its history
// adds tip_z (SpatialRows), and the planar beam's invariants, field and plots are refused.
#include "data_base/data_base.hpp"
#include "data_base/nested.hpp"
#include "data_base/nodes.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/spatial_system.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "flexb/analyses.hpp"
#include "flexb/command.hpp"
#include "invariants/invariants.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "output/output.hpp"
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"
#include "stability_analysis/families.hpp"
#include "time_integration/time_integration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flexb::cli {

namespace {

// ---- the run ------------------------------------------------------------------------------

struct RunOptions {
  SceneInput scene;
  std::string out;
  bool invariants = false;
  bool field = false;
  std::string animation;                 // --animate=FILE (empty: animation.gif in --out)
  const CLI::Option* animate = nullptr;  // given or not
  AnalysisOptions analysis;

  /// The animation's GIF, when --animate is given: FILE relative to the output directory
  /// unless absolute, else DIR/animation.gif (the --plot[=FILE] convention).
  [[nodiscard]] bool animated() const { return animate != nullptr && animate->count() > 0; }
  [[nodiscard]] std::filesystem::path animation_target(const std::filesystem::path& dir) const {
    if (animation.empty()) {
      return dir / "animation.gif";
    }
    const std::filesystem::path file(animation);
    return file.is_absolute() ? file : dir / file;
  }
  /// field.csv is written with --field, and for the snapshots of --plot and --animate.
  [[nodiscard]] bool writes_field() const { return field || analysis.plot() || animated(); }
};

/// The budget check's probe at the start of a run (run_estimate.cpp): 200 steps, milliseconds.
constexpr long kRunProbeAttempts = 200;

/// The files a run writes into its directory (removed first when the directory is reused).
const std::vector<std::string> kRunFiles{"history.csv",  "summary.json", "field.csv",
                                          "history.png",  "energy.png",   "balances.png",
                                          "snapshots.png", "animation.gif"};

/// summary.json's "status": "completed" or why not.
const char* status_name(const integ::Status s) {
  switch (s) {
    case integ::Status::completed: return "completed";
    case integ::Status::non_finite: return "nan";
    case integ::Status::step_collapse: return "step-collapse";
    case integ::Status::singular_system: return "singular-system";
    case integ::Status::interrupted: return "interrupted";
    case integ::Status::system_failure: return "system-failure";
    case integ::Status::budget_exceeded: return "budget-exceeded";
    case integ::Status::time_stalled: return "time-stalled";
    case integ::Status::growth_bound_exceeded: return "growth-bound-exceeded";
    case integ::Status::unresolved_step: return "unresolved-step";
  }
  return "unknown";
}

}  // namespace

integ::Options integration_options(const scene::Time& tm) {
  integ::Options o;
  switch (tm.method) {
    case scene::Method::newmark: o.method = integ::Method::newmark; break;
    case scene::Method::generalized_alpha: o.method = integ::Method::generalized_alpha; break;
    case scene::Method::radau_iia: o.method = integ::Method::radau_iia; break;
    case scene::Method::automatic:  // chosen by the integration from the target (R-INT-23)
      o.method = integ::Method::radau_iia;
      o.error_target = tm.tolerance;
      break;
  }
  o.rho_infinity = tm.rho_inf;
  switch (tm.step) {
    case scene::StepControl::adaptive: o.control = integ::StepControl::jerk; break;
    case scene::StepControl::constant: o.control = integ::StepControl::constant; break;
    case scene::StepControl::error: o.control = integ::StepControl::error; break;
  }
  o.t_start = tm.start;
  o.t_end = tm.end;
  o.dt = tm.dt;
  o.jerk_critical = tm.jerk_critical;
  o.tolerance = tm.method == scene::Method::automatic ? integ::Options{}.tolerance : tm.tolerance;
  o.dt_floor = tm.dt_floor;
  o.output_interval = tm.output_interval;
  o.max_steps = tm.max_steps;
  o.max_rows = tm.max_rows;
  o.max_wall_seconds = tm.max_wall_seconds;
  o.max_growth = tm.max_growth;
  return o;
}

/// Y(t_start) of the scene: the static tip-load shape scaled to initial.tip_deflection (at each
/// free end: both tips of a beam in a simply-supported envelope, Sec. 4.3), the first
/// similarity mode S_1 (largest nodal component 1), or rest.
la::Vector initial_deflection(const scene::Scene& s, const db::Model& model) {
  if (s.initial.shape == scene::InitialShape::similarity_1) {
    const stab::SimilarityPair p =
        stab::first_similarity_pair(s.beam->elements, s.beam->rho_A, s.beam->EI);
    if (p.status != la::Status::success) {
      throw s.error("initial.shape", "\"similarity-1\"",
                    "a model with a first similarity value U_1 below 2.4 pi (more elements)");
    }
    la::Vector S = p.S;
    if (S.size() != model.n_dofs()) {
      throw s.error("initial.shape", "\"similarity-1\"",
                    "a free tip (S_1 is the similarity mode of the clamped-free beam)");
    }
    return S;
  }
  if (s.initial.tip_deflection == 0.0) {
    return la::zeros(model.n_dofs());
  }
  if (s.tip.support != scene::Support::free) {
    throw s.error("initial.tip_deflection", out::format_double(s.initial.tip_deflection),
                  "0 with a pinned or clamped tip (the tip-load shape needs a free tip)");
  }
  return dyn::tip_load_shape(model, s.derived.L, s.initial.tip_deflection);
}

std::vector<la::Index> tip_dofs(const db::Model& model) {
  std::vector<la::Index> dofs;
  const db::FreeEnds ends = db::free_ends(model);
  for (const std::optional<int> node : {std::optional<int>(ends.right), ends.left}) {
    if (node && model.free_dof(model.node_dof(*node, 0)) >= 0) {
      dofs.push_back(model.free_dof(model.node_dof(*node, 0)));
    }
  }
  return dofs;
}

std::vector<la::Index> tip_dofs(const dyn::SpatialBeamSystem& system) {
  std::vector<la::Index> dofs;
  for (const int c : {0, 1}) {
    const la::Index i =
        system.free_dof(dyn::SpatialBeamSystem::node_dof(system.model().tip_node(), c));
    if (i >= 0) {
      dofs.push_back(i);
    }
  }
  return dofs;
}

SpatialRun spatial_run_of(const scene::Scene& s) {
  const db::Model model(scene::model_spec(s));
  scene::SpatialSpec spec = scene::spatial_spec(s, model);
  SpatialRun run{dyn::SpatialBeamSystem(model, std::move(spec.EI_y), spec.rotation), {}};
  const double y_tip = s.initial.tip_deflection;
  const double z_tip = s.initial.tip_deflection_z;
  if (y_tip == 0.0 && z_tip == 0.0) {
    run.y0 = la::zeros(run.system.n_dofs());
    return run;
  }
  run.y0 = run.system.tip_load_shape(s.derived.L, y_tip, z_tip);
  if (run.y0.size() != run.system.n_dofs()) {
    throw s.error("initial.tip_deflection", out::format_double(y_tip),
                  "a model whose static stiffness in each plane is regular (the tip-load shape "
                  "of Sec. 6.7.3 is singular here)");
  }
  return run;
}

namespace {

/// The history's columns: always t, L, tip_y, energy, dt, error_estimate; left_tip_y with a left
/// free end (a simply-supported envelope, Sec. 4.3); with --invariants the
/// invariants of Sec. 2.2 (inv::): P, dP/dt and its right-hand sides (4.7); Q, dQ/dt, (4.6); H_tt,
/// dH_tt/dt, (2.42).
std::vector<std::string> history_columns(const bool invariants, const bool left_tip) {
  std::vector<std::string> c{"t", "L", "tip_y", "energy", "dt", "error_estimate"};
  if (left_tip) {
    c.emplace_back("left_tip_y");
  }
  if (invariants) {
    for (const char* name : {"P", "dP_dt", "shear_root", "root_reaction", "Q", "dQ_dt", "Q_rhs",
                             "H_tt", "dH_dt", "H_rhs"}) {
      c.emplace_back(name);
    }
  }
  return c;
}

/// What the sink accumulates over the rows.
struct RowStats {
  double tip_start = 0.0;
  double max_abs_tip = 0.0;
  double last_t = 0.0;
  long rows = 0;
};

/// The plots of --plot: history.png, energy.png (balances.png with --invariants) and
/// snapshots.png (from field.csv) in the run directory; --plot=FILE one figure of them all
/// (AnalysisOptions::plot_target); --animate the GIF of the field.
std::vector<out::PlotJob> plot_jobs(const RunOptions& o, const std::filesystem::path& csv) {
  const std::filesystem::path dir = csv.parent_path();
  const std::filesystem::path field = dir / "field.csv";
  std::vector<out::PlotJob> jobs;
  if (o.analysis.plot() && !o.analysis.plot_file().empty()) {
    jobs.push_back({out::PlotKind::run, csv, o.analysis.plot_target(dir, "")});
  } else if (o.analysis.plot()) {
    jobs.push_back({out::PlotKind::history, csv, dir / "history.png"});
    jobs.push_back({out::PlotKind::energy, csv, dir / "energy.png"});
    if (o.invariants) {
      jobs.push_back({out::PlotKind::balances, csv, dir / "balances.png"});
    }
    jobs.push_back({out::PlotKind::snapshots, field, dir / "snapshots.png"});
  }
  if (o.animated()) {
    jobs.push_back({out::PlotKind::animation, field, o.animation_target(dir)});
  }
  return jobs;
}

/// The integration options of the scene's [time], the stop request wired to the signals; a
/// constant step that would need more than time.max_steps is refused before anything runs.
integ::Options checked_options(const scene::Scene& s) {
  integ::Options options = integration_options(*s.time);
  options.stop_requested = [] { return StopSignals::requested(); };
  if (const double n = integ::estimated_steps(options);
      n > static_cast<double>(options.max_steps)) {
    throw s.error("time.max_steps", std::to_string(options.max_steps),
                  "at least the " + out::format_double(n) + " steps that the constant step " +
                      "time.dt = " + out::format_double(options.dt) + " s needs over [" +
                      out::format_double(options.t_start) + ", " +
                      out::format_double(options.t_end) + "] s (or a larger time.dt)");
  }
  return options;
}

/// Writes the history rows of one run (the columns of history_columns) and keeps their stats.
class HistoryRows {
public:
  HistoryRows(const dyn::BeamSystem& system, std::ostream& out, const bool invariants,
              const bool free_tip)
      : system_(system),
        model_(system.model()),
        ends_(db::free_ends(system.model())),
        csv_(out, history_columns(invariants, ends_.left.has_value())),
        invariants_(invariants),
        free_tip_(free_tip) {
    cells_.reserve(csv_.columns());
  }

  /// The energy (4.5) is stated for a free tip (boundary conditions (2.34)); with a tip support
  /// the column is NaN and summary.json's energies are null.
  [[nodiscard]] double energy(const integ::State& x) const {
    return free_tip_ ? inv::energy(model_, inv::StateView{x.t, x.y, x.v, x.a}) : NAN;
  }

  /// Writes the row of state st, reached by the step dt with the estimate error; returns L(t).
  double write(const integ::State& st, const double dt, const double error) {
    const double L = model_.axial_state(st.t).L;
    const double tip = inv::deflection(model_, st.y, ends_.right);
    stats_.max_abs_tip = std::max(stats_.max_abs_tip, std::abs(tip));
    stats_.last_t = st.t;
    ++stats_.rows;
    cells_.clear();
    for (const double c : {st.t, L, tip, energy(st), dt, error}) {
      cells_.emplace_back(c);
    }
    if (ends_.left) {
      cells_.emplace_back(inv::deflection(model_, st.y, *ends_.left));
    }
    if (invariants_) {
      const inv::StateView view{st.t, st.y, st.v, st.a};
      const inv::Options o = damping_at(st.t);
      const inv::Balance P = inv::transverse_momentum(model_, view, o);
      const inv::Balance Q = inv::tangential_momentum(model_, view, o);
      const inv::Balance H = inv::hamiltonian_tt(model_, view, o);
      const double reaction = inv::root_reaction(model_, view, o) + P.damping;
      for (const double c : {P.integral, P.lhs, P.rhs, reaction, Q.integral, Q.lhs, Q.rhs,
                             H.integral, H.lhs, H.rhs}) {
        cells_.emplace_back(c);
      }
    }
    csv_.row(cells_);
    return L;
  }

  [[nodiscard]] RowStats& stats() noexcept { return stats_; }
  /// The free ends whose deflections are tip_y and (with a left free end) left_tip_y.
  [[nodiscard]] const db::FreeEnds& ends() const noexcept { return ends_; }

private:
  /// The invariants' options at t: the Rayleigh coefficients the system fits at L(t) (their
  /// damping terms join the balances' right-hand sides), none without damping.
  [[nodiscard]] inv::Options damping_at(const double t) const {
    inv::Options o;
    if (model_.effects().physical_damping) {
      dyn::SystemParts parts;
      const dyn::FormedTerms f = system_.assemble_parts(model_.axial_state(t), true, parts);
      o.alpha_c = f.alpha_c;
      o.beta_c = f.beta_c;
    }
    return o;
  }

  const dyn::BeamSystem& system_;
  const db::Model& model_;
  db::FreeEnds ends_;
  out::CsvWriter csv_;
  bool invariants_;
  bool free_tip_;
  std::vector<out::CsvCell> cells_;
  RowStats stats_;
};

/// Writes field.csv (--field): at each history row, every node of the beam (db::beam_nodes'
/// "beam": from the root to the tip; a nested beam's moving beam from its left end, whose nested
/// part carries the envelope's nodes) with its distance X from the root (db::node_positions),
/// its deflection y and slope dy/dX (0 where the DOF is constrained). Rows are streamed, as the
/// history's.
class FieldRows {
public:
  FieldRows(const db::Model& model, std::ostream& out)
      : model_(model),
        nodes_(db::beam_nodes(model).front().nodes),
        csv_(out, {"t", "node", "X", "y", "slope"}) {}

  void write(const integ::State& st) {
    const std::vector<double> X = db::node_positions(model_, model_.axial_state(st.t).L);
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const int node = nodes_[i];
      csv_.row({st.t, static_cast<int>(i), X[static_cast<std::size_t>(node)],
                db::nodal_value(model_, st.y, node, 0), db::nodal_value(model_, st.y, node, 1)});
    }
  }

private:
  const db::Model& model_;
  std::vector<int> nodes_;
  out::CsvWriter csv_;
};

/// summary.json of a run (docs/outputs.md).
out::Json summary_json(const scene::Scene& s, const integ::Options& options,
                       const integ::Summary& r, const RowStats& stats) {
  out::Json j;
  j.set("status", status_name(r.status));
  if (r.status != integ::Status::completed) {
    j.set("message", r.message);
  }
  j.set("scene", s.file).set("title", s.title).set("version", version());
  j.set("effects", out::Json::strings(s.effects.names()));
  j.set("elements", s.beam->elements);
  // The method the run used: with method = "auto" the one chosen for the target (R-INT-23).
  j.set("method", std::string(integ::to_string(r.method)));
  if (r.method == integ::Method::generalized_alpha) {
    j.set("rho_inf", options.rho_infinity);
  }
  j.set("step_control", std::string(integ::to_string(r.control)));
  if (r.control == integ::StepControl::error) {
    j.set("tolerance", r.tolerance);
  }
  if (options.error_target > 0.0) {
    j.set("method_requested", "auto").set("error_target", options.error_target);
    j.set("error_scale", r.error_scale).set("target_runs", r.target_runs);
    // NaN (the check run did not complete) is left out.
    if (std::isfinite(r.target_estimate)) {
      j.set("target_estimate", r.target_estimate);
    }
    j.set("target_met", std::isfinite(r.target_estimate) &&
                            r.target_estimate <= integ::kTargetAccept * options.error_target);
  }
  j.set("t_start", options.t_start).set("t_end", options.t_end).set("t_reached", r.t_reached);
  j.set("steps", static_cast<std::int64_t>(r.steps));
  j.set("rejected_steps", static_cast<std::int64_t>(r.rejected));
  j.set("history_rows", static_cast<std::int64_t>(stats.rows));
  j.set("dt_min", r.dt_min).set("dt_max", r.dt_max);
  j.set("dt_min_after_start", r.dt_min_after_start);
  j.set("cpu_seconds", r.cpu_seconds);
  j.set("energy_start", r.observable_start).set("energy_end", r.observable_end);
  // Zienkiewicz–Xie's local estimate (every control computes it; only "error" acts on it).
  j.set("error_estimate", r.error_estimate).set("max_local_error", r.max_local_error);
  // Growth is physics (a run through a divergence instability completes): "growth" is
  // max |tip_y| / |tip_y(t_0)| over the history rows (0 from rest), "state_growth" the
  // integrator's max ‖Y‖∞ / ‖Y(t_0)‖∞ over every step (slopes included, so it need not follow
  // the tip).
  j.set("growth", stats.tip_start != 0.0 ? stats.max_abs_tip / std::abs(stats.tip_start) : 0.0);
  j.set("state_growth", r.growth);
  j.set("tip_start", stats.tip_start).set("tip_max_abs", stats.max_abs_tip);
  if (r.status == integ::Status::interrupted) {
    j.set("signal", StopSignals::signal_number());
  }
  return j;
}

/// The plots of --plot, then the exit status: 1 with a message when the run stopped early.
int finish(const RunOptions& o, const scene::Scene& s, const std::filesystem::path& csv_path,
           const integ::Summary& r) {
  print_written(csv_path);
  if (o.writes_field()) {
    print_written(csv_path.parent_path() / "field.csv");
  }
  print_written(csv_path.parent_path() / "summary.json");
  out::PlotLabels labels;
  labels.title = plot_title(s);
  std::vector<out::PlotJob> plots = plot_jobs(o, csv_path);
  // The animation in its own call: a failure of its GIF writer (no python3-pil) keeps the PNGs.
  std::vector<out::PlotJob> animation;
  if (!plots.empty() && plots.back().kind == out::PlotKind::animation) {
    animation.push_back(plots.back());
    plots.pop_back();
  }
  for (const std::vector<out::PlotJob>* jobs : {&plots, &animation}) {
    if (jobs->empty()) {
      continue;
    }
    const out::PlotResult p = out::plot(*jobs, labels);
    if (!p.ok) {
      std::cerr << "flexb run: no " << (jobs == &animation ? "animation" : "plot") << ": "
                << p.message << "\n";
      continue;
    }
    for (const out::PlotJob& job : *jobs) {
      print_written(job.png);
    }
  }
  if (r.status != integ::Status::completed) {
    std::cerr << "flexb run: " << integ::to_string(r.status) << ": " << r.message
              << "; the history up to t = " << out::format_double(r.t_reached) << " s is in "
              << csv_path.string() << "\n";
    return kAnalysisSaysNo;
  }
  return kSuccess;
}

/// The spatial run's history (beam.model = "spatial"): the planar columns t, L, tip_y, energy,
/// dt, error_estimate, then tip_z (docs/outputs.md). The energy is (4.5) of each plane summed:
/// E = ∫ ½ρA (w_y² + w_z²) + ½EI_z Y_XX² + ½EI_y Z_XX² dX + ½m̂(ẏ_tip² + ż_tip²), w the material's
/// transverse velocities relative to the frame (Y_t + L̇ Y_X, (3.4)): inv::energy of the x–y
/// plane's planar model (EI_z) on the state's y, Θ and of the x–z plane's (EI_y) on z, −Φ
/// (Φ = −z_x, (6.3)). In a rotating frame it is not conserved (the frame's motion does work).
/// NaN with a tip support, as the planar run's.
class SpatialRows {
public:
  SpatialRows(const dyn::SpatialBeamSystem& system, db::Model z_plane, const bool free_tip,
              std::ostream& out)
      : model_(system.model()),
        z_plane_(std::move(z_plane)),
        iy_(system.free_dof(dyn::SpatialBeamSystem::node_dof(model_.tip_node(), 0))),
        iz_(system.free_dof(dyn::SpatialBeamSystem::node_dof(model_.tip_node(), 1))),
        free_tip_(free_tip),
        csv_(out, {"t", "L", "tip_y", "energy", "dt", "error_estimate", "tip_z"}) {
    const auto n = static_cast<std::size_t>(model_.n_dofs());
    to_y_.assign(n, 0);
    to_z_.assign(n, 0);
    z_sign_.assign(n, 1.0);
    for (int node = 0; node < model_.n_nodes(); ++node) {
      for (int dof = 0; dof < 2; ++dof) {
        const la::Index k = model_.free_dof(model_.node_dof(node, dof));
        if (k >= 0) {
          const auto i = static_cast<std::size_t>(k);
          to_y_[i] = system.free_dof(dyn::SpatialBeamSystem::node_dof(node, 2 * dof));
          to_z_[i] = system.free_dof(dyn::SpatialBeamSystem::node_dof(node, 2 * dof + 1));
          z_sign_[i] = dof == 0 ? 1.0 : -1.0;  // (6.3): Φ = −z_x
        }
      }
    }
  }

  /// The tip's deflections (y, z) in the state y (0 where the DOF is constrained).
  [[nodiscard]] std::array<double, 2> tip(const la::Vector& y) const {
    return {iy_ >= 0 ? y(iy_) : 0.0, iz_ >= 0 ? y(iz_) : 0.0};
  }
  /// The energy of both planes at the state x (class comment).
  [[nodiscard]] double energy(const integ::State& x) const {
    if (!free_tip_) {
      return NAN;
    }
    const auto n = static_cast<la::Index>(to_y_.size());
    la::Vector y(n);
    la::Vector v(n);
    la::Vector z(n);
    la::Vector w(n);
    for (la::Index k = 0; k < n; ++k) {
      const auto i = static_cast<std::size_t>(k);
      y(k) = x.y(to_y_[i]);
      v(k) = x.v(to_y_[i]);
      z(k) = z_sign_[i] * x.y(to_z_[i]);
      w(k) = z_sign_[i] * x.v(to_z_[i]);
    }
    return inv::energy(model_, inv::StateView{x.t, y, v, y}) +
           inv::energy(z_plane_, inv::StateView{x.t, z, w, z});
  }
  /// Writes the row of state st, reached by the step dt with the estimate error; returns L(t).
  double write(const integ::State& st, const double dt, const double error) {
    const double L = model_.axial_state(st.t).L;
    const std::array<double, 2> yz = tip(st.y);
    stats_.max_abs_tip = std::max(stats_.max_abs_tip, std::abs(yz[0]));
    max_abs_z_ = std::max(max_abs_z_, std::abs(yz[1]));
    stats_.last_t = st.t;
    ++stats_.rows;
    csv_.row({st.t, L, yz[0], energy(st), dt, error, yz[1]});
    return L;
  }
  [[nodiscard]] RowStats& stats() noexcept { return stats_; }
  [[nodiscard]] double max_abs_z() const noexcept { return max_abs_z_; }

private:
  const db::Model& model_;
  db::Model z_plane_;
  la::Index iy_;
  la::Index iz_;
  bool free_tip_;
  std::vector<la::Index> to_y_;  // planar free DOF → spatial free DOF in the y plane
  std::vector<la::Index> to_z_;  // … in the z plane
  std::vector<double> z_sign_;   // +1 for z, −1 for Φ
  out::CsvWriter csv_;
  RowStats stats_;
  double max_abs_z_ = 0.0;
};

/// write_run of a spatial scene (the refusals of flexb run come first: no --invariants,
/// --field, --plot, --animate).
integ::Summary write_spatial_run(const scene::Scene& s, const integ::Options& scene_options,
                                 const RunWriting& w) {
  const SpatialRun run = spatial_run_of(s);
  integ::Options options = scene_options;
  options.target_dofs = tip_dofs(run.system);
  const std::filesystem::path csv_path = w.dir / "history.csv";
  out::AtomicFile history(csv_path);
  SpatialRows rows(run.system, db::Model(scene::out_of_plane_spec(s)),
                   s.tip.support == scene::Support::free, history.stream());
  const std::array<double, 2> start = rows.tip(run.y0);
  rows.stats().tip_start = start[0];
  out::Progress progress(w.progress, std::cerr);
  progress.set_span(options.t_start, options.t_end);
  const integ::Sink sink = [&](const integ::Sample& x) {
    const double L = rows.write(x.state, x.dt, x.error_estimate);
    progress.update(x.state.t, L, x.dt, x.steps);
  };
  integ::Summary r =
      integ::integrate(run.system, run.y0, la::zeros(run.system.n_dofs()), options, sink,
                       [&rows](const integ::State& x) { return rows.energy(x); });
  progress.finish();
  if (r.status != integ::Status::completed && r.steps > 0 && r.final_state.t > rows.stats().last_t) {
    (void)rows.write(r.final_state, r.last_dt, r.last_error);
  }
  history.commit();
  out::Json j = summary_json(s, options, r, rows.stats());
  j.set("model", "spatial").set("dofs", static_cast<std::int64_t>(run.system.n_dofs()));
  j.set("tip_z_start", start[1]).set("tip_z_max_abs", rows.max_abs_z());
  out::write_file_atomically(w.dir / "summary.json", j.dump() + "\n");
  return r;
}

}  // namespace

integ::Summary write_run(const scene::Scene& s, const integ::Options& scene_options,
                         const RunWriting& w) {
  if (s.is_spatial()) {
    return write_spatial_run(s, scene_options, w);
  }
  const bool free_tip = s.tip.support == scene::Support::free;
  const dyn::BeamSystem system{db::Model(scene::model_spec(s))};
  const db::Model& model = system.model();
  integ::Options options = scene_options;
  options.target_dofs = tip_dofs(model);
  const la::Vector y0 = initial_deflection(s, model);
  const la::Vector v0 = la::zeros(model.n_dofs());
  const std::filesystem::path csv_path = w.dir / "history.csv";
  out::AtomicFile history(csv_path);
  HistoryRows rows(system, history.stream(), w.invariants, free_tip);
  std::optional<out::AtomicFile> field_file;
  std::optional<FieldRows> field;
  if (w.field) {
    field_file.emplace(w.dir / "field.csv");
    field.emplace(model, field_file->stream());
  }
  rows.stats().tip_start = inv::deflection(model, y0, rows.ends().right);
  out::Progress progress(w.progress, std::cerr);
  progress.set_span(options.t_start, options.t_end);
  const integ::Sink sink = [&](const integ::Sample& x) {
    const double L = rows.write(x.state, x.dt, x.error_estimate);
    if (field) {
      field->write(x.state);
    }
    progress.update(x.state.t, L, x.dt, x.steps);
  };
  integ::Summary r = integ::integrate(
      system, y0, v0, options, sink, [&rows](const integ::State& x) { return rows.energy(x); });
  progress.finish();
  if (r.status != integ::Status::completed && r.steps > 0 && r.final_state.t > rows.stats().last_t) {
    // The last accepted state, where the run stopped, with the step that reached it.
    (void)rows.write(r.final_state, r.last_dt, r.last_error);
    if (field) {
      field->write(r.final_state);
    }
  }
  history.commit();  // the history up to where the run stopped, whatever its status
  if (field_file) {
    field_file->commit();
  }
  out::write_file_atomically(w.dir / "summary.json",
                             summary_json(s, options, r, rows.stats()).dump() + "\n");
  return r;
}

namespace {

/// A spatial scene's run writes history.csv and summary.json only: the invariants of Sec. 2.2,
/// field.csv and the plots (snapshots, animation) are those of the planar beam.
void refuse_spatial_options(const RunOptions& o, const scene::Scene& s) {
  if (!s.is_spatial()) {
    return;
  }
  const char* option = o.invariants          ? "--invariants"
                       : o.field             ? "--field"
                       : o.analysis.plot()   ? "--plot"
                       : o.animated()        ? "--animate"
                                             : nullptr;
  if (option != nullptr) {
    throw s.error("beam.model", "\"spatial\"",
                  std::string("\"planar\" with ") + option +
                      " (a spatial run writes history.csv with tip_y and tip_z and summary.json "
                      "only; the invariants, the field and the plots are the planar beam's)");
  }
}

int run_run(const RunOptions& o) {
  const scene::Scene s = o.scene.read();
  for (const out::PlotJob& j : plot_jobs(o, std::filesystem::path(o.out) / "history.csv")) {
    o.scene.refuse_as_output(j.png.string(),
                             j.kind == out::PlotKind::animation ? "--animate" : "--plot");
  }
  scene::require_beam_scene(s, "flexb run", true);
  refuse_spatial_options(o, s);
  const bool free_tip = s.tip.support == scene::Support::free;
  if (o.invariants && !free_tip) {
    throw s.error("tip.support", std::string("\"") + scene::to_string(s.tip.support) + "\"",
                  "\"free\" with --invariants (the balances of Sec. 2.2 hold for a free tip)");
  }
  if (o.invariants && s.effects.has(scene::Effect::rigid_body_rotation)) {
    throw s.error("rotation", "a rotating frame",
                  "no [rotation] with --invariants (the balances of Sec. 2.2 are stated for a "
                  "wall at rest)");
  }
  if (o.invariants && s.envelope) {
    throw s.error("envelope", "a table",
                  "no [envelope] with --invariants (the balances of Sec. 2.2 hold for a beam "
                  "protruding from a rigid wall)");
  }
  const integ::Options options = checked_options(s);
  for (const std::string& w : budget_warnings(s, estimate_run(s, kRunProbeAttempts))) {
    std::cerr << "flexb run: warning: " << w << "\n";
  }
  const std::filesystem::path dir(o.out);
  // A reused directory: what an earlier run wrote there goes first (R-OUT-7).
  (void)out::clear_outputs(dir, kRunFiles);
  const StopSignals signals;  // before the first file exists (tests wait for it)
  const integ::Summary r =
      write_run(s, options, {dir, o.invariants, o.writes_field(), o.analysis.progress()});
  return finish(o, s, dir / "history.csv", r);
}

}  // namespace

Registration register_run(CLI::App& app) {
  return make_registration<RunOptions>(
      app, "run",
      "Integrate a beam scene over [time.start, time.end]: DIR/history.csv (t, L, tip_y, energy, "
      "dt, ...) and DIR/summary.json (status, effects, steps, step sizes, CPU time, energies, "
      "estimated error, growth). Exit status 1 when the run stopped early (nan, step-collapse, "
      "budget-exceeded, time-stalled, growth-bound-exceeded, unresolved-step, interrupted by "
      "SIGINT/SIGTERM); its files say how far it got. A spatial scene (beam.model = \"spatial\", "
      "Ch. 6) adds the column tip_z and takes none of --invariants, --field, --plot, --animate",
      "flexb run scenes/ch4-yuh-young-tc1.toml --out out/tc1 --plot",
      [](CLI::App& cmd, RunOptions& opts) {
        add_scene_argument(cmd, opts.scene);
        cmd.add_option("-o,--out", opts.out, "The output directory (created if needed)")
            ->check(non_empty_path())
            ->required();
        cmd.add_flag("--invariants", opts.invariants,
                     "Add the invariants of Sec. 2.2 to the history: P, dP/dt, EI Y_XXX(0), the "
                     "root reaction (4.7); Q, dQ/dt and its right-hand side (4.6); H_tt, dH_tt/dt "
                     "and its right-hand side (2.42); with [damping] each right-hand side "
                     "includes the damping force's power (docs/outputs.md)");
        cmd.add_flag("--field", opts.field,
                     "Also write DIR/field.csv: every node (root 0 to tip; with an [envelope] "
                     "the moving beam from its left end) at every history row (t, node, X, y, "
                     "slope); --plot and --animate write it too");
        opts.analysis.add_to(
            cmd, "Draw history.png, energy.png (balances.png with --invariants) and "
                 "snapshots.png (the deflected beam at six instants, from field.csv) into "
                 "--out; --plot=FILE: one figure of them all into FILE (relative to --out "
                 "unless absolute)");
        opts.animate =
            cmd.add_option("--animate", opts.animation,
                           "Also draw the deflected beam as an animated GIF (at most 80 frames "
                           "over the run, 10 per second; matplotlib with python3-pil): "
                           "DIR/animation.gif, or --animate=FILE.gif (relative to --out unless "
                           "absolute)")
                ->type_name("[FILE]")
                ->expected(0, 1);
      },
      run_run);
}

}  // namespace flexb::cli
