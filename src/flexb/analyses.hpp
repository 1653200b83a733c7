// The flexb command: the analyses of the stability and run commands as functions, for the
// commands that compute many of them (flexb sweep). Defined in cmd_stability.cpp and
// cmd_run.cpp beside the commands they come from.
#pragma once

#include "data_base/data_base.hpp"
#include "dynamic_equations/spatial_system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "output/output.hpp"
#include "problem_definition/scene.hpp"
#include "stability_analysis/families.hpp"
#include "stability_analysis/frozen_modes.hpp"
#include "stability_analysis/stability_analysis.hpp"
#include "time_integration/time_integration.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace flexb::cli {

/// The frozen family and sweep settings of flexb stability for a scene.
struct Study {
  stab::FrozenFamily family;
  stab::SweepOptions sweep;
  std::string family_name;
  int elements = 0;
  double speed_per_U = 0.0;  ///< |L̇| per unit U at the frozen length, m/s (0: a pipe, no units)
  double scene_U = 0.0;      ///< the scene's own U = L L̇ √(ρA/EI) at t_start (beam)
  bool spatial = false;      ///< a spatial scene (beam.model = "spatial"): U of EI_z
  /// A spatial scene whose planes decouple over the sweep (no rotation, or about Z alone):
  /// each plane's family (stab::restricted_family of family), swept apart; empty otherwise.
  std::vector<std::pair<stab::ModePlane, stab::FrozenFamily>> planes;
};

/// The study of flexb stability: modes < 0 for the default (3 for beams, 2 for pipes), step the
/// largest sweep step in U. Every beam profile is frozen at stability.frozen_L (option (a), or
/// the parabolic family); a spatial scene's at frozen_L with the frame's ω, ω̇ of time.start
/// held (option (a) only). Throws SceneError when the scene has no [stability] table, or a
/// spatial scene a parabolic profile.
[[nodiscard]] Study study_of(const scene::Scene& s, int modes, double step);

/// The integration options of a scene's [time] table (no stop request).
[[nodiscard]] integ::Options integration_options(const scene::Time& tm);

/// Where write_run writes, what besides history.csv and summary.json, and its progress line.
struct RunWriting {
  std::filesystem::path dir;  ///< the output directory (created if needed)
  bool invariants = false;    ///< the invariants' columns of --invariants in the history
  bool field = false;         ///< also dir/field.csv
  out::ProgressMode progress = out::ProgressMode::off;
};

/// The run of flexb run without its messages and plots: integrates the beam scene s (with
/// [time]) under options and writes dir/history.csv (streamed; its last row the state where an
/// early stop left it), dir/field.csv with w.field, then dir/summary.json — whatever the run's
/// status. Prints nothing (the progress line only in w.progress's mode). The caller clears dir
/// of earlier outputs and installs StopSignals (options.stop_requested reads them); flexb run
/// and the hard case hard/outputs-clean of flexb verify call it. Throws SceneError for an
/// initial shape the supports do not allow, out::OutputError when a file cannot be written.
[[nodiscard]] integ::Summary write_run(const scene::Scene& s, const integ::Options& options,
                                       const RunWriting& w);

/// Y(t_start) of a beam scene: the static tip-load shape scaled to initial.tip_deflection, the
/// first similarity mode, or rest. Throws SceneError for a shape the supports do not allow.
[[nodiscard]] la::Vector initial_deflection(const scene::Scene& s, const db::Model& model);

/// A spatial scene's system (beam.model = "spatial", Ch. 6): dyn::SpatialBeamSystem of the
/// scene's model (scene::model_spec, its x–y plane) with EI_y and the rotation of
/// scene::spatial_spec, and Y(t_start): the static tip-load shape with the tip at
/// (initial.tip_deflection, initial.tip_deflection_z) (Sec. 6.7.3), or rest. Throws SceneError
/// when that shape is singular. Pre: s.is_spatial().
struct SpatialRun {
  dyn::SpatialBeamSystem system;
  la::Vector y0;
};
[[nodiscard]] SpatialRun spatial_run_of(const scene::Scene& s);

/// The DOFs a tip-error target (time.method = "auto", integ::Options::target_dofs) measures:
/// the deflections of the planar model's free ends (tip_y; left_tip_y of a nested beam in a
/// simply-supported envelope), or the spatial tip's y and z.
[[nodiscard]] std::vector<la::Index> tip_dofs(const db::Model& model);
[[nodiscard]] std::vector<la::Index> tip_dofs(const dyn::SpatialBeamSystem& system);

/// What a run of a beam scene will cost, before it runs (run_estimate.cpp, docs/outputs.md): a
/// constant step's count is exact; an adaptive rule is probed — the scene integrated for at most
/// probe_attempts step attempts (and 0.2 s) — and the probe's count extrapolated to time.end by
/// ∫ L(t)⁻² dt (ω1 ∝ 1/L²), or taken as it is when the probe reached time.end.
struct RunEstimate {
  bool exact = false;      ///< a constant step, or a probe that reached time.end
  double steps = 0.0;      ///< step attempts of the run (0: unknown, the probe stopped early)
  double cpu_seconds = 0.0;  ///< CPU time of the integration (the probe's per attempt × steps)
  long probe_attempts = 0;   ///< step attempts the probe made
  double probe_t = 0.0;      ///< s, the time the probe reached
  integ::Status probe_status = integ::Status::completed;
  /// The method and relative tolerance the probe ran (time.method = "auto": the choice for the
  /// target, R-INT-23) and the error scale S of that choice (0 without a target).
  integ::Method method = integ::Method::newmark;
  double tolerance = 0.0;
  double error_scale = 0.0;
};
/// Pre: a beam scene with [time]; probe_attempts ≥ 1.
[[nodiscard]] RunEstimate estimate_run(const scene::Scene& s, long probe_attempts);
/// One warning per budget the estimate exceeds: time.max_steps, time.max_wall_seconds (with
/// the CPU estimate). Empty when both are met.
[[nodiscard]] std::vector<std::string> budget_warnings(const scene::Scene& s,
                                                       const RunEstimate& e);

/// The natural frequencies of a beam scene's stationary model at length L and, with physical
/// damping, the damping ratio of every mode (defined in cmd_modes.cpp; flexb modes and
/// scene-check print it).
struct ModalTable {
  bool ok = false;            ///< false: the eigen-solve failed
  std::vector<double> omega;  ///< rad/s, ascending
  std::vector<double> hz;     ///< ω/2π
  std::vector<double> xi;     ///< ξ_i = φ_iᵀ C_p φ_i / (2 ω_i); empty without damping
};
[[nodiscard]] ModalTable modal_table(const scene::Scene& s, const db::Model& model, double L);

/// The table as text, each line preceded by prefix ("#   " in scene-check's resolved TOML).
[[nodiscard]] std::string modal_table_text(const ModalTable& t, const std::string& prefix);

/// What the ratios of [damping] modal_ratios mean, under a table of ξ.
inline constexpr const char* kRayleighNote =
    "damping: C_p = alpha_c M + beta_c K fitted to the ratios of modes 1 and 2 (Eq. 4.2); "
    "higher modes get more damping (xi = alpha_c/(2 omega) + beta_c omega/2)";

}  // namespace flexb::cli
