// flexb sweep SCENE --over table.key=a:b:n [--over ...] [--log table.key] --out DIR
//             --what stability|run|modes [--jobs N] [--resume] [--plot[=FILE]]:
// a map of an analysis over a grid of scene parameters (src/parameter_sweep). Each point is
// the scene with the point's values, validated as the file is; its analysis is the one of
// flexb stability, flexb run or flexb modes (flexb/analyses.hpp), reduced to one CSV row.
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb/analyses.hpp"
#include "flexb/command.hpp"
#include "flexb/mpi_host.hpp"
#include "invariants/invariants.hpp"
#include "output/output.hpp"
#include "parameter_sweep/parameter_sweep.hpp"
#include "problem_definition/model.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace flexb::cli {

namespace {

struct SweepOptions {
  SceneInput scene;
  std::vector<std::string> over;
  std::vector<std::string> log;
  std::string out;
  std::string what;
  int jobs = 0;  // 0: every core
  bool resume = false;
  int events = 4;
  int modes = -1;  // --what stability: modes tracked (−1: flexb stability's default)
  int frequencies = 4;
  AnalysisOptions analysis;
};

/// "Late" in Sec. 4.4's sense ("the final stages" of the run): the last 20 % of [t_start,
/// t_end], the window the verification catalogue uses for Table 4.3.
constexpr double kLateFraction = 0.2;
constexpr double kStabilityStep = 0.25;  // flexb stability's default largest step in U

/// A number cell; a value the analysis did not define (NaN, ±inf) is empty (docs/outputs.md).
std::string cell(const double x) { return std::isfinite(x) ? out::format_double(x) : ""; }

/// A text cell: quoted when it holds a comma (RFC 4180: labels such as U1,2).
std::string text_cell(const std::string& s) {
  return s.find(',') == std::string::npos ? s : "\"" + s + "\"";
}

bool unstable(const stab::PhasePortrait p) {
  return p == stab::PhasePortrait::unstable_focus || p == stab::PhasePortrait::unstable_node ||
         p == stab::PhasePortrait::unstable_inflected_node || p == stab::PhasePortrait::saddle;
}

// ---- --what stability -----------------------------------------------------------------------

std::vector<std::string> stability_columns(const int events) {
  std::vector<std::string> c{"first_unstable_U", "first_unstable_type", "first_unstable_label",
                             "events"};
  for (int k = 1; k <= events; ++k) {
    for (const char* name : {"U_", "type_", "label_"}) {
      c.push_back(name + std::to_string(k));
    }
  }
  return c;
}

sweep::PointResult stability_point(const scene::Scene& s, const int events, const int modes) {
  scene::require_planar_scene(s, "flexb sweep");  // study_of takes a spatial scene; a sweep not
  const Study st = study_of(s, modes, kStabilityStep);
  const stab::StabilityResult r = stab::analyse(st.family, st.sweep);
  sweep::PointResult p;
  if (r.status != la::Status::success) {
    p.status = "stability: " + r.message;
    return p;
  }
  const auto first = std::find_if(r.critical.begin(), r.critical.end(),
                                  [](const stab::CriticalValue& e) { return unstable(e.after); });
  if (first == r.critical.end()) {
    p.cells = {"nan", "none", "none"};
  } else {
    p.cells = {cell(first->U), stab::to_string(first->type), text_cell(first->label)};
  }
  p.cells.push_back(std::to_string(r.critical.size()));
  for (std::size_t k = 0; k < static_cast<std::size_t>(events); ++k) {
    if (k < r.critical.size()) {
      const stab::CriticalValue& e = r.critical[k];
      p.cells.insert(p.cells.end(), {cell(e.U), stab::to_string(e.type), text_cell(e.label)});
    } else {
      p.cells.insert(p.cells.end(), {"nan", "none", "none"});
    }
  }
  return p;
}

// ---- --what run -----------------------------------------------------------------------------

struct RunNumbers {
  integ::Summary summary;
  double tip_start = 0.0;
  double max_abs_tip = 0.0;
  double late_amplitude = 0.0;
};

RunNumbers run_numbers(const scene::Scene& s) {
  if (s.is_pipe() || !s.time) {
    throw s.error("time", "(missing)", "a beam scene with a [time] table for --what run");
  }
  scene::require_planar_scene(s, "flexb sweep");
  const dyn::BeamSystem system{db::Model(scene::model_spec(s))};
  const db::Model& model = system.model();
  const la::Vector y0 = initial_deflection(s, model);
  const integ::Options options = integration_options(*s.time);
  const double late = options.t_end - kLateFraction * (options.t_end - options.t_start);
  RunNumbers n;
  n.tip_start = inv::tip_deflection(model, y0);
  const integ::Sink sink = [&](const integ::Sample& x) {
    const double tip = std::abs(inv::tip_deflection(model, x.state.y));
    n.max_abs_tip = std::max(n.max_abs_tip, tip);
    if (x.state.t >= late) {
      n.late_amplitude = std::max(n.late_amplitude, tip);
    }
  };
  n.summary = integ::integrate(system, y0, la::zeros(model.n_dofs()), options, sink);
  return n;
}

std::vector<std::string> run_columns() {
  return {"t_reached", "max_abs_tip", "late_amplitude", "late_ratio", "growth", "steps"};
}

/// The late amplitude of the unperturbed scenes (ε = 0), computed once per distinct scene:
/// the denominator of late_ratio on a map over ε and ω.
class Unperturbed {
public:
  double late_amplitude(scene::Scene s) {
    s.axial->epsilon = 0.0;
    s.axial->omega = 1.0;  // irrelevant at ε = 0: one key for every ω
    const std::string key = scene::resolved_toml(s);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (const auto it = known_.find(key); it != known_.end()) {
        return it->second;
      }
    }
    const double a = run_numbers(s).late_amplitude;  // the same value whichever thread wins
    const std::lock_guard<std::mutex> lock(mutex_);
    known_.emplace(key, a);
    return a;
  }

private:
  std::mutex mutex_;
  std::map<std::string, double, std::less<>> known_;
};

sweep::PointResult run_point(const scene::Scene& s, Unperturbed& reference) {
  const RunNumbers n = run_numbers(s);
  sweep::PointResult p;
  if (n.summary.status != integ::Status::completed) {
    p.status = std::string(integ::to_string(n.summary.status));
  }
  double ratio = NAN;  // defined for the perturbed profile (4.16) only
  if (s.axial->profile == scene::Profile::perturbed) {
    ratio = n.late_amplitude / reference.late_amplitude(s);
  }
  p.cells = {cell(n.summary.t_reached),
             cell(n.max_abs_tip),
             cell(n.late_amplitude),
             cell(ratio),
             cell(n.tip_start != 0.0 ? n.max_abs_tip / std::abs(n.tip_start) : 0.0),
             std::to_string(n.summary.steps)};
  return p;
}

// ---- --what modes ---------------------------------------------------------------------------

std::vector<std::string> modes_columns(const int count) {
  std::vector<std::string> c;
  for (int k = 1; k <= count; ++k) {
    c.push_back("omega_" + std::to_string(k));
  }
  return c;
}

sweep::PointResult modes_point(const scene::Scene& s, const int count) {
  if (s.is_pipe()) {
    throw s.error("pipe", "a table", "a beam scene for --what modes");
  }
  scene::require_planar_scene(s, "flexb sweep");
  const dyn::ModalResult modal =
      dyn::natural_frequencies(db::Model(scene::model_spec(s)), s.derived.L);
  sweep::PointResult p;
  if (modal.status != la::Status::success) {
    p.status = "modes: the eigen-solve failed";
    return p;
  }
  for (la::Index k = 0; k < count; ++k) {
    p.cells.push_back(k < modal.omega.size() ? cell(modal.omega(k)) : "nan");
  }
  return p;
}

// ---- the command ----------------------------------------------------------------------------

struct Analysis {
  std::vector<std::string> columns;
  std::vector<std::string> quantities;  ///< the columns the map draws
  std::vector<std::string> units;       ///< their units (SI; "–" for a dimensionless one)
  sweep::Evaluate evaluate;
};

Analysis analysis_of(const SweepOptions& o) {
  if (o.what == "stability") {
    const int events = o.events;
    const int modes = o.modes;
    return {stability_columns(events), {"first_unstable_U", "U_1", "U_2"}, {"–", "–", "–"},
            [events, modes](const scene::Scene& s) { return stability_point(s, events, modes); }};
  }
  if (o.what == "run") {
    auto reference = std::make_shared<Unperturbed>();
    return {run_columns(), {"late_amplitude", "late_ratio", "max_abs_tip"}, {"m", "–", "m"},
            [reference](const scene::Scene& s) { return run_point(s, *reference); }};
  }
  const int count = o.frequencies;
  return {modes_columns(count), modes_columns(std::min(count, 3)),
          std::vector<std::string>(static_cast<std::size_t>(std::min(count, 3)), "rad/s"),
          [count](const scene::Scene& s) { return modes_point(s, count); }};
}

int run_sweep(const SweepOptions& o) {
  if (sweep::under_mpi_launcher()) {  // the sweep runs in flexb-mpi (mpi_host.hpp)
    if (const std::optional<std::string> error = run_in_mpi_host()) {
      std::cerr << "flexb sweep: " << *error << "\n";
      return kBadInput;
    }
  }
  std::vector<sweep::Axis> axes;
  for (const std::string& text : o.over) {
    axes.push_back(sweep::parse_axis(text));
  }
  for (const std::string& key : o.log) {
    sweep::set_logarithmic(axes, key);
  }
  const sweep::Grid grid(std::move(axes));
  const sweep::BaseScene base = sweep::read_base(o.scene.path, o.scene.sets);
  const Analysis a = analysis_of(o);
  sweep::Options so;
  so.dir = o.out;
  so.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  so.resume = o.resume;
  so.what = o.what;
  so.scene_file = base.document.file();
  auto progress = std::make_shared<out::Progress>(o.analysis.progress(), std::cerr);
  so.on_row = [progress](const std::int64_t done, const std::int64_t n) {
    progress->update("point " + std::to_string(done) + " of " + std::to_string(n));
  };
  sweep::Totals t;
  try {
    t = sweep::run(grid, base, a.columns, a.evaluate, so);
  } catch (const sweep::EngineUnavailable& e) {
    std::cerr << "flexb sweep: " << e.what() << "\n";
    return kBadInput;
  }
  progress->finish();
  if (!t.writer) {
    return kSuccess;
  }
  std::cout << "flexb sweep: " << t.points << " points (" << t.computed << " computed, "
            << t.resumed << " kept from " << t.csv.string() << ", " << t.failed << " failed) in "
            << out::format_double(t.wall_seconds) << " s on "
            << (t.ranks > 1 ? std::to_string(t.ranks) + " MPI ranks"
                            : std::to_string(t.jobs) + " threads")
            << "\nwrote " << t.csv.string() << "\nwrote " << t.json.string() << "\n";
  if (o.analysis.plot()) {
    const std::filesystem::path png = o.analysis.plot_target(o.out, "sweep.png");
    const sweep::MapResult m =
        sweep::plot_map(grid, t.csv, a.quantities, png, plot_title(o.scene.read()), a.units);
    if (m.ok) {
      print_written(png);
    } else {
      std::cerr << "flexb sweep: no map: " << m.message << "\n";
    }
  }
  return t.failed > 0 ? kAnalysisSaysNo : kSuccess;
}

}  // namespace

Registration register_sweep(CLI::App& app) {
  return make_registration<SweepOptions>(
      app, "sweep",
      "A map of an analysis over a grid of scene parameters: DIR/sweep.csv (one row per point, "
      "streamed, the swept values first), DIR/sweep.json (grid, totals, failures), a map with "
      "--plot. On every core (--jobs) or, under mpirun/srun, on every MPI rank. Exit status 1 "
      "when a point failed (its row says why)",
      "flexb sweep scenes/ch5-table5.4-tip10.toml --over tip.mass_ratio=0:0.5:11 --what "
      "stability --out out/tip --plot",
      [](CLI::App& cmd, SweepOptions& opts) {
        add_scene_argument(cmd, opts.scene);
        cmd.add_option("--over", opts.over,
                       "A swept key and its grid: table.key=a:b:n (n values from a to b, ends "
                       "included; keys tied to one axis joined by +, array elements as key[i]); "
                       "repeat for a grid of several keys")
            ->required();
        cmd.add_option("--log", opts.log,
                       "Space the values of this --over key equally in their logarithm");
        cmd.add_option("-o,--out", opts.out, "The output directory (created if needed)")
            ->required();
        cmd.add_option("--what", opts.what,
                       "The analysis of each point: stability (the first instability and the "
                       "first critical values), run (status, max |tip|, late amplitude and its "
                       "ratio to the unperturbed run, growth, steps), modes (the first "
                       "frequencies)")
            ->required()
            ->check(CLI::IsMember({"stability", "run", "modes"}));
        cmd.add_option("-j,--jobs", opts.jobs, "Threads (default: every core)")
            ->check(CLI::Range(1, 4096));
        cmd.add_flag("--resume", opts.resume,
                     "Keep the rows already in DIR/sweep.csv and compute only the other points");
        cmd.add_option("--events", opts.events,
                       "--what stability: critical values listed per point (U_k, type_k, label_k)")
            ->check(CLI::Range(1, 100));
        cmd.add_option("--modes", opts.modes,
                       "--what stability: lowest modes whose branches are followed (0: every "
                       "mode; default as flexb stability: 3 for a beam, 2 for a pipe)")
            ->check(CLI::Range(0, 1000));
        cmd.add_option("--frequencies", opts.frequencies,
                       "--what modes: frequencies per point (omega_k, rad/s)")
            ->check(CLI::Range(1, 100));
        opts.analysis.add_to(
            cmd, "Draw the map into --out/sweep.png; --plot=FILE: into FILE (relative to --out "
                 "unless absolute)");
      },
      run_sweep);
}

}  // namespace flexb::cli
