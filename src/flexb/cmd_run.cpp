// flexb run SCENE --out DIR [--invariants] [--quiet] [--plot[=FILE]]: the time history of a
// beam scene (SCENES.md "flexb run"; issues 5 and 6).
//
// Writes DIR/history.csv (streamed: one row per output interval, at t_start and at the end; the
// file appears under its final name only when the run stops) and then DIR/summary.json (status,
// effects, steps, step sizes, CPU time, energy at both ends, the estimated local error, the
// growth). A run that stops early (NaN, step collapse, SIGINT/SIGTERM) still commits both files,
// the summary saying why it stopped; its exit status is 1. Everything it needs from the physics
// comes from the modules: the model from the scene's effect set (problem definition, data base),
// the initial shape (verification catalogue), the integration (time integration), the
// invariants (invariants), the files (output).
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb/command.hpp"
#include "invariants/invariants.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "output/output.hpp"
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"
#include "time_integration/time_integration.hpp"
#include "verification_catalogue/beam_runs.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>  // also POSIX sigaction (glibc's <signal.h>)
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace flexb::cli {

namespace {

// ---- interruption -------------------------------------------------------------------------
// The one piece of global mutable state in flexb, and why it must be one: a POSIX signal
// handler may do nothing but set a `volatile std::sig_atomic_t` ([support.signal]); it cannot
// reach an object of the run. The integration loop reads it through
// integ::Options::stop_requested, so no module sees it (interfaces/time_integration.md,
// src/flexb/README.md).
volatile std::sig_atomic_t g_stop_signal = 0;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables): see above

extern "C" void on_stop_signal(const int signal_number) { g_stop_signal = signal_number; }

/// Installs on_stop_signal for SIGINT and SIGTERM for the lifetime of the object and restores
/// the previous handlers afterwards.
class StopSignals {
public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;
    (void)sigaction(SIGINT, &action, &previous_int_);
    (void)sigaction(SIGTERM, &action, &previous_term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  StopSignals(StopSignals&&) = delete;
  StopSignals& operator=(StopSignals&&) = delete;
  ~StopSignals() {
    (void)sigaction(SIGINT, &previous_int_, nullptr);
    (void)sigaction(SIGTERM, &previous_term_, nullptr);
  }
  [[nodiscard]] static bool requested() noexcept { return g_stop_signal != 0; }
  [[nodiscard]] static int signal_number() noexcept { return g_stop_signal; }

private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

// ---- the run ------------------------------------------------------------------------------

struct RunOptions {
  std::string scene;
  std::string out;
  bool invariants = false;
  AnalysisOptions analysis;
};

/// summary.json's "status": "completed" or why not.
const char* status_name(const integ::Status s) {
  switch (s) {
    case integ::Status::completed: return "completed";
    case integ::Status::non_finite: return "nan";
    case integ::Status::step_collapse: return "step-collapse";
    case integ::Status::singular_system: return "singular-system";
    case integ::Status::interrupted: return "interrupted";
  }
  return "unknown";
}

integ::Options integration_options(const scene::Time& tm) {
  integ::Options o;
  o.method = tm.method == scene::Method::newmark ? integ::Method::newmark
                                                 : integ::Method::generalized_alpha;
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
  o.tolerance = tm.tolerance;
  o.dt_floor = tm.dt_floor;
  o.output_interval = tm.output_interval;
  o.stop_requested = [] { return StopSignals::requested(); };
  return o;
}

/// Y(t_start) of the scene: the static tip-load shape scaled to initial.tip_deflection, the
/// first similarity mode S_1 (largest nodal component 1), or rest.
la::Vector initial_deflection(const scene::Scene& s, const db::Model& model) {
  if (s.initial.shape == scene::InitialShape::similarity_1) {
    la::Vector S = verify::first_similarity_pair(s.beam->elements, s.beam->rho_A, s.beam->EI).S;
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
  return verify::tip_load_shape(model, s.derived.L, s.initial.tip_deflection);
}

/// The history's columns: always t, L, tip_y, energy, dt, error_estimate; with --invariants the
/// invariants of Sec. 2.2 (inv::): P, dP/dt and its right-hand sides (4.7); Q, dQ/dt, (4.6); H_tt,
/// dH_tt/dt, (2.42).
std::vector<std::string> history_columns(const bool invariants) {
  std::vector<std::string> c{"t", "L", "tip_y", "energy", "dt", "error_estimate"};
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

std::vector<out::PlotJob> plot_jobs(const RunOptions& o, const std::filesystem::path& csv) {
  const std::filesystem::path dir = csv.parent_path();
  if (!o.analysis.plot_file().empty()) {
    return {{out::PlotKind::run, csv, o.analysis.plot_file()}};
  }
  std::vector<out::PlotJob> jobs{{out::PlotKind::history, csv, dir / "history.png"},
                                 {out::PlotKind::energy, csv, dir / "energy.png"}};
  if (o.invariants) {
    jobs.push_back({out::PlotKind::balances, csv, dir / "balances.png"});
  }
  return jobs;
}

int run_run(const RunOptions& o) {
  const scene::Scene s = scene::read_scene_file(o.scene);
  if (s.is_pipe()) {
    throw s.error("pipe", "a table",
                  "a beam scene ([beam], [axial] and [time]): flexb run does not treat pipes");
  }
  if (!s.time) {
    throw s.error("time", "(missing)",
                  "a [time] table with at least time.end: flexb run integrates over "
                  "[time.start, time.end]");
  }
  const bool free_tip = s.tip.support == scene::Support::free;
  if (o.invariants && !free_tip) {
    throw s.error("tip.support", std::string("\"") + scene::to_string(s.tip.support) + "\"",
                  "\"free\" with --invariants (the balances of Sec. 2.2 hold for a free tip)");
  }
  const dyn::BeamSystem system{db::Model(scene::model_spec(s))};
  const db::Model& model = system.model();
  const la::Vector y0 = initial_deflection(s, model);
  const la::Vector v0 = la::zeros(model.n_dofs());

  const std::filesystem::path dir(o.out);
  const std::filesystem::path csv_path = dir / "history.csv";
  const StopSignals signals;  // before the first file exists (tests wait for it)
  out::AtomicFile history(csv_path);
  out::CsvWriter csv(history.stream(), history_columns(o.invariants));
  out::Progress progress(o.analysis.progress(), std::cerr);

  // The energy (4.5) is stated for a free tip (boundary conditions (2.34)); with a tip support
  // the column is NaN and summary.json's energies are null.
  const auto energy = [&](const integ::State& x) {
    return free_tip ? inv::energy(model, inv::StateView{x.t, x.y, x.v, x.a}) : NAN;
  };
  RowStats stats;
  stats.tip_start = inv::tip_deflection(model, y0);
  std::vector<out::CsvCell> cells;
  cells.reserve(csv.columns());
  const auto write_row = [&](const integ::State& st, const double dt, const double error) {
    const double L = model.axial_state(st.t).L;
    const double tip = inv::tip_deflection(model, st.y);
    stats.max_abs_tip = std::max(stats.max_abs_tip, std::abs(tip));
    stats.last_t = st.t;
    ++stats.rows;
    cells.clear();
    for (const double c : {st.t, L, tip, energy(st), dt, error}) {
      cells.emplace_back(c);
    }
    if (o.invariants) {
      const inv::StateView view{st.t, st.y, st.v, st.a};
      const inv::Balance P = inv::transverse_momentum(model, view);
      const inv::Balance Q = inv::tangential_momentum(model, view);
      const inv::Balance H = inv::hamiltonian_tt(model, view);
      for (const double c : {P.integral, P.lhs, P.rhs, inv::root_reaction(model, view),
                             Q.integral, Q.lhs, Q.rhs, H.integral, H.lhs, H.rhs}) {
        cells.emplace_back(c);
      }
    }
    csv.row(cells);
    return L;
  };
  const integ::Sink sink = [&](const integ::Sample& x) {
    const double L = write_row(x.state, x.dt, x.error_estimate);
    progress.update(x.state.t, L, x.dt, x.steps);
  };

  const integ::Options options = integration_options(*s.time);
  const integ::Summary r = integ::integrate(system, y0, v0, options, sink, energy);
  progress.finish();
  if (r.status != integ::Status::completed && r.steps > 0 && r.final_state.t > stats.last_t) {
    // The last accepted state, where the run stopped (its step and estimate are not reported
    // by the integrator: nan).
    (void)write_row(r.final_state, NAN, NAN);
  }
  history.commit();  // the history up to where the run stopped, whatever its status

  out::Json j;
  j.set("status", status_name(r.status));
  if (r.status != integ::Status::completed) {
    j.set("message", r.message);
  }
  j.set("scene", s.file).set("title", s.title).set("version", version());
  j.set("effects", out::Json::strings(s.effects.names()));
  j.set("elements", s.beam->elements);
  j.set("method", std::string(integ::to_string(options.method)));
  if (options.method == integ::Method::generalized_alpha) {
    j.set("rho_inf", options.rho_infinity);
  }
  j.set("step_control", std::string(integ::to_string(options.control)));
  if (options.control == integ::StepControl::error) {
    j.set("tolerance", options.tolerance);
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
  out::write_file_atomically(dir / "summary.json", j.dump() + "\n");

  if (o.analysis.plot()) {
    const std::vector<out::PlotJob> jobs = plot_jobs(o, csv_path);
    const out::PlotResult p = out::plot(jobs);
    if (!p.ok) {
      std::cerr << "flexb run: no plot: " << p.message << "\n";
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

}  // namespace

Registration register_run(CLI::App& app) {
  return make_registration<RunOptions>(
      app, "run",
      "Integrate a beam scene over [time.start, time.end]: DIR/history.csv (t, L, tip_y, energy, "
      "dt, ...) and DIR/summary.json (status, effects, steps, step sizes, CPU time, energies, "
      "estimated error, growth). Exit status 1 when the run stopped early (nan, step-collapse, "
      "interrupted by SIGINT/SIGTERM); its files say how far it got",
      "flexb run scenes/ch4-yuh-young-tc1.toml --out out/tc1 --plot",
      [](CLI::App& cmd, RunOptions& opts) {
        add_scene_argument(cmd, opts.scene);
        cmd.add_option("-o,--out", opts.out, "The output directory (created if needed)")
            ->required();
        cmd.add_flag("--invariants", opts.invariants,
                     "Add the invariants of Sec. 2.2 to the history: P, dP/dt, EI Y_XXX(0), the "
                     "root reaction (4.7); Q, dQ/dt and its right-hand side (4.6); H_tt, dH_tt/dt "
                     "and its right-hand side (2.42)");
        opts.analysis.add_to(cmd);
      },
      run_run);
}

}  // namespace flexb::cli
