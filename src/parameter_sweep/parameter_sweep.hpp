// Module: parameter sweep (behaviour-hiding module beyond the thesis's thirteen; MG M23).
// Secret: how a grid of scene parameters is enumerated, distributed over threads and processes
// (MPI, loaded at run time as a plugin only under an MPI launcher) and collected into one
// streamed, resumable table. MPI appears neither in this header nor in the module's library. Interface specification: interfaces/parameter_sweep.md.
#pragma once

#include "problem_definition/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace flexb::sweep {

enum class Spacing { linear, logarithmic };

/// One swept parameter: the values first, …, last (n of them, ends included), equally spaced in
/// the value (linear) or in its logarithm (logarithmic). Several keys may share one axis (they
/// take the same value at every point: "damping.modal_ratios[0],damping.modal_ratios[1]").
struct Axis {
  std::vector<std::string> keys;  ///< "table.key" or "table.key[i]"
  double first = 0.0;
  double last = 0.0;
  int n = 1;
  Spacing spacing = Spacing::linear;

  /// The i-th value (0 ≤ i < n): exactly first at 0 and last at n − 1. Pre: 0 ≤ i < n.
  [[nodiscard]] double value(int i) const;
  /// The column name: the keys joined by "," (the text before "=" of --over).
  [[nodiscard]] std::string name() const;
};

/// Reads "table.key=a:b:n" (n ≥ 1; n = 1 needs a = b). Throws InvalidArgument naming --over.
[[nodiscard]] Axis parse_axis(std::string_view text);
/// Makes the axis named key (its name()) logarithmic. Pre: such an axis exists and its ends are
/// both > 0 (InvalidArgument naming --log).
void set_logarithmic(std::vector<Axis>& axes, std::string_view key);

/// The grid: the Cartesian product of the axes, points numbered 0 … n_points() − 1 with the last
/// axis varying fastest.
class Grid {
public:
  /// Pre: at least one axis, no key twice, at most kMaxPoints points (InvalidArgument).
  explicit Grid(std::vector<Axis> axes);
  [[nodiscard]] std::int64_t n_points() const noexcept { return n_points_; }
  [[nodiscard]] const std::vector<Axis>& axes() const noexcept { return axes_; }
  /// The value of every axis at point p. Pre: 0 ≤ p < n_points().
  [[nodiscard]] std::vector<double> values(std::int64_t p) const;

private:
  std::vector<Axis> axes_;
  std::int64_t n_points_ = 0;
};

/// Largest grid: 10⁸ points (a map of 10⁴–10⁶ points is the intended use).
inline constexpr std::int64_t kMaxPoints = 100'000'000;

/// The scene file parsed once, and the overrides (--set) applied before each point's.
struct BaseScene {
  scene::SceneDocument document;
  std::vector<scene::Override> fixed;
};
/// Reads the file and checks it with the fixed overrides ("table.key=value" texts, as --set
/// gives them). Throws SceneError.
[[nodiscard]] BaseScene read_base(const std::filesystem::path& path,
                                  const std::vector<std::string>& sets = {});

/// The overrides of point p: one key=value per key (the elements of one array key given as
/// key[0], key[1], … become one array value).
[[nodiscard]] std::vector<scene::Override> overrides_at(const Grid& grid, std::int64_t p);
/// The scene at point p: the base with the fixed and point p's overrides, read by the problem
/// definition's override API (validated as a scene file is); the errors name the point. Throws
/// SceneError.
[[nodiscard]] scene::Scene scene_at(const BaseScene& base, const Grid& grid, std::int64_t p);
/// The same from `parsed`, base.document parsed once by the calling thread (its overrides are
/// applied in place and taken back: no parse of the text per point, NFR-SWEEP-1).
[[nodiscard]] scene::Scene scene_at(const BaseScene& base, scene::ParsedScene& parsed,
                                    const Grid& grid, std::int64_t p);
/// Builds every point's scene once, before anything runs: the first bad point's SceneError.
void validate_all(const BaseScene& base, const Grid& grid);

/// What one point gives: "ok" or why not (a short text, no comma, quote or line break), and
/// the result cells as CSV text (the same count for every point; empty or "nan" when failed).
struct PointResult {
  std::string status = "ok";
  std::vector<std::string> cells;
};
/// Computes one point. Called concurrently from several threads: it must not share mutable
/// state. An exception it throws becomes the point's status ("error: what()").
using Evaluate = std::function<PointResult(const scene::Scene&)>;

/// How the points are distributed.
struct Options {
  std::filesystem::path dir;  ///< DIR: sweep.csv and sweep.json
  int jobs = 1;               ///< threads of this process (≥ 1)
  bool resume = false;        ///< keep the rows in DIR/sweep.csv, compute only the others
  std::string what;           ///< recorded in sweep.json ("stability", "run", "modes")
  std::string scene_file;     ///< recorded in sweep.json
  /// Called after each row written (rank 0 only): rows done so far, n_points.
  std::function<void(std::int64_t, std::int64_t)> on_row;
};

/// The outcome of a sweep (meaningful on the writing process only).
struct Totals {
  bool writer = true;          ///< this process wrote the files (false on MPI ranks > 0)
  std::int64_t points = 0;
  std::int64_t computed = 0;   ///< points computed in this invocation
  std::int64_t resumed = 0;    ///< rows kept from an earlier invocation (--resume)
  std::int64_t failed = 0;     ///< rows whose status is not "ok" (kept ones included)
  int ranks = 1;               ///< MPI processes (1 without a launcher)
  int jobs = 1;
  double cpu_seconds = 0.0;    ///< CPU time of the points computed now (all processes)
  double wall_seconds = 0.0;
  std::filesystem::path csv;
  std::filesystem::path json;
};

/// True when the process was started by an MPI launcher (mpirun, srun): the environment of Open
/// MPI, PMI or PMIx names a rank.
[[nodiscard]] bool under_mpi_launcher();

/// Thrown by run under an MPI launcher when the MPI engine (the plugin flexb_sweep_mpi) cannot
/// be loaded: what() names every path tried (mpi_engine_paths) and dlerror()'s reason for each.
class EngineUnavailable : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Where run looks for the MPI engine, in this order: lib/flexb/ beside the bin/ of the running
/// program (/proc/self/exe: an installed flexb, `cmake --install`), then the build tree's plugin.
[[nodiscard]] std::vector<std::filesystem::path> mpi_engine_paths();

/// Runs the sweep: validates every point (validate_all), then computes each point not yet in
/// DIR/sweep.csv with evaluate — on options.jobs threads, or, under an MPI launcher, on the ranks
/// 1 … N−1 fed one point at a time by rank 0 (dynamic load balancing) — and streams one row per
/// point as it finishes: the swept values, "point", "status", then columns. Writes
/// DIR/sweep.json at the end. Pre: columns not empty; jobs ≥ 1 (InvalidArgument). Throws
/// SceneError for a bad point, InvalidArgument when --resume finds a CSV of another sweep,
/// out::OutputError when a file cannot be written, EngineUnavailable under an MPI launcher
/// without a loadable MPI engine.
[[nodiscard]] Totals run(const Grid& grid, const BaseScene& base,
                         const std::vector<std::string>& columns, const Evaluate& evaluate,
                         const Options& options);

/// The map of one or two swept keys: curves of the numeric columns against the key (one key),
/// a heat map of each (two keys), drawn from DIR/sweep.csv into png with tools/plot.py, title
/// (the scene's) above it; each axis is labelled with its unit: a key's from scene::unit_of, a
/// quantity's from units (parallel to quantities; none when empty). Returns false with a message
/// when the plot could not be drawn (never throws for that).
struct MapResult {
  bool ok = false;
  std::string message;
};
[[nodiscard]] MapResult plot_map(const Grid& grid, const std::filesystem::path& csv,
                                 const std::vector<std::string>& quantities,
                                 const std::filesystem::path& png,
                                 const std::string& title = {},
                                 const std::vector<std::string>& units = {});

}  // namespace flexb::sweep
