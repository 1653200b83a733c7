// Module: work precision (behaviour-hiding module beyond the thesis's thirteen; see
// module-guide/MG.md and interfaces/work_precision.md).
// Secret: how the accuracy of a run is measured — how the converged reference solution is
// obtained (Richardson extrapolation of two constant-step Newmark runs in Δt on each mesh, then
// of the two finest meshes in the element count with the order p estimated from the three
// finest), how histories of different step sequences are compared (cubic Hermite
// interpolation from Y and Ẏ to a common output grid), and how the total error is separated
// into its time-discretisation and mesh parts.
//
// A study runs every chosen integrator/step control of the time integration module at a
// sequence of tolerances on each element count and reports, per run, the steps, the CPU
// seconds and the maximum tip-deflection error over the run:
//   time_error  = max_k |y_run(t_k) − R_n(t_k)|     (R_n: the time-converged reference, n elements)
//   mesh_error  = max_k |R_n(t_k) − R_∞(t_k)|       (R_∞: extrapolated in the element count)
//   error       = max_k |y_run(t_k) − R_∞(t_k)|     (total; ≤ time_error + mesh_error)
// The measured DOF is the tip deflection of the planar beam, or those a SystemFactory names (the
// spatial beam's tip y and z, R-SPAT-7): the maxima above are then over them all.
// Beside flexb's integrators a study can run the peer solvers (peer_solvers: SUNDIALS CVODE and
// IDA) on the same beam systems, the same initial states and the same output grid, their CPU
// time measured the same way (processor time of the run, no output written).
#pragma once

#include "data_base/data_base.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "peer_solvers/peer_solvers.hpp"
#include "time_integration/time_integration.hpp"

#include <cmath>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flexb::wp {

/// The integrator/step-control pairs a study can compare (stable names: to_string).
enum class Method {
  newmark_constant,  ///< "newmark-constant": Newmark (1/4, 1/2), constant Δt; tolerance = Δt (s)
  newmark_jerk,      ///< "newmark-jerk": the thesis's jerk rule (App. C II); tolerance = J_cr (m)
  newmark_error,     ///< "newmark-error": Zienkiewicz–Xie local error control; relative tolerance
  galpha_constant,   ///< "galpha-constant": generalised-α (ρ∞), constant Δt; tolerance = Δt (s)
  galpha_error,      ///< "galpha-error": generalised-α with the error control; relative tolerance
  radau_constant,    ///< "radau-constant": Radau IIA (order 5), constant Δt; tolerance = Δt (s)
  radau_error,       ///< "radau-error": Radau IIA with its error estimate; relative tolerance
  /// "auto": method "auto" (integ::Options::error_target, R-INT-23); tolerance = the
  /// error target, m. Not in the default study: run when asked for (flexb accuracy --methods).
  automatic,
  cvode_bdf,         ///< "cvode-bdf": the peer SUNDIALS CVODE (BDF); relative tolerance
  ida,               ///< "ida": the peer SUNDIALS IDA (BDF); relative tolerance
};

[[nodiscard]] std::string_view to_string(Method method);
/// The method of a stable name; empty when the name is unknown.
[[nodiscard]] std::optional<Method> method_from_string(std::string_view name);
/// flexb's own methods (newmark-constant … radau-error), in the order above: the default study.
[[nodiscard]] std::span<const Method> all_methods();
/// The peer solvers' methods (cvode-bdf, ida): run only when asked for (flexb accuracy --peers)
/// and only when peer::available().
[[nodiscard]] std::span<const Method> peer_methods();
/// Whether a method is a peer solver's.
[[nodiscard]] bool is_peer(Method method);
/// What the tolerance of a method is: "dt" (s), "J_cr" (m), "target" (m: "auto") or "relative".
[[nodiscard]] std::string_view tolerance_kind(Method method);

/// Y(t_start) of the model of a given element count (Ẏ(t_start) = 0).
using InitialShape = std::function<la::Vector(const db::Model&)>;

/// The system a study integrates on the model of one element count, its Y(t_start) (Ẏ = 0)
/// and the free DOFs it measures (StudySpec::measured names them, in this order).
struct MeshSystem {
  std::unique_ptr<dyn::SecondOrderSystem> system;
  la::Vector initial;
  std::vector<la::Index> measured;
};
/// The MeshSystem of the model of a given element count (the spatial beam of a spatial scene).
using SystemFactory = std::function<MeshSystem(const db::Model&)>;

/// What a study is asked to do. Times in s.
struct StudySpec {
  /// The scene's model: one protruding region (root clamped, no extra constraints, no
  /// explicit nodes), free tip, with a motion. Its element count is replaced by each of
  /// `elements`.
  db::ModelSpec model;
  InitialShape initial;              ///< Y(t_start) for each mesh; not identically zero at the tip
  /// The system of each mesh; empty: the planar dyn::BeamSystem of the model, Y(t_start) =
  /// initial(model), measuring the tip deflection (then `initial` is required).
  SystemFactory system;
  /// The names of the measured DOFs, one per MeshSystem::measured (e.g. tip_y, tip_z); the
  /// planar system measures {"tip_y"}. With several, a run's error is the largest over them.
  std::vector<std::string> measured{"tip_y"};
  /// Further planar models whose first natural period also bounds the time scale T (a spatial
  /// beam's x–z plane, EI_y); the element count replaced as for `model`.
  std::vector<db::ModelSpec> other_planes;
  /// The time scale T that scales the steps, s; 0: computed, min(T_1, L/|L̇|) (time_scale).
  /// ≥ 0 (given: studies of two scenes on the same Δt sequences).
  double time_scale = 0.0;
  double t_start = 0.0;
  double t_end = 1.0;                ///< > t_start
  std::vector<int> elements{2, 4, 8, 16};  ///< ascending, ≥ 1 each, at least one
  /// flexb's methods and, when peer::available(), peer methods (each at most once)
  std::vector<Method> methods{all_methods().begin(), all_methods().end()};
  double rho_infinity = 0.8;         ///< ρ∞ of the generalised-α methods, [0, 1]
  double initial_dt = 1e-6;          ///< first step of the adaptive controls, > 0
  double jerk_critical = 1e-5;       ///< J_cr at the centre of the jerk sequence (the scene's), > 0
  int tolerances = 6;                ///< tolerances per method, ≥ 5 (R-ACC-1); a peer runs 2 more
  /// First index k0 of the tolerance sequences (see tolerances()): negative starts coarser,
  /// positive finer; |k0| ≤ 10.
  int tolerance_offset = 0;
  int output_intervals = 1000;       ///< common output grid: this many equal intervals, ≥ 10
  /// Constant steps of the time reference's finest run per time scale T = min(T_1, L/|L̇|)
  /// over the run (T_1 the first natural period); ≥ 64. The two coarser runs take 1/2 and 1/4 as many.
  int reference_steps_per_period = 4096;
  /// Mesh order p for the extrapolation in the element count; 0: estimated from the three
  /// finest meshes (needs ≥ 3 meshes with a common ratio; else the finest mesh is the
  /// reference). ≥ 0.
  double mesh_order = 0.0;
  /// Each run is repeated until its total CPU time reaches this (s); cpu_seconds is the mean.
  /// ≥ 0 (0: one run).
  double min_cpu_seconds = 0.0;
};

/// One run of the study.
struct Row {
  Method method = Method::newmark_constant;
  int elements = 0;
  double tolerance = 0.0;      ///< Δt (s), J_cr (m) or relative (see tolerance_kind)
  long steps = 0;              ///< accepted steps
  long rejected = 0;           ///< rejected attempts (error control)
  double cpu_seconds = 0.0;    ///< processor time of one run (mean over `repeats`)
  int repeats = 1;
  double error = 0.0;          ///< max tip error against R_∞, m (total)
  double time_error = 0.0;     ///< max tip error against R_n, m (time discretisation)
  double mesh_error = 0.0;     ///< max |R_n − R_∞|, m (the mesh's part, same for every row of n)
  double dt_min = 0.0;         ///< s
  double dt_max = 0.0;         ///< s
  /// Per measured DOF (StudySpec::measured): max error against R_∞ and against R_n, m;
  /// error and time_error are their largest.
  std::vector<double> dof_errors{};
  std::vector<double> dof_time_errors{};
  double estimated_error = 0.0;  ///< the integrator's own accumulated estimate (relative; NaN
                                 ///< for a peer, whose estimate is not reported)
  /// completed, or why not. A peer's status maps completed → completed, budget-exceeded →
  /// budget_exceeded, any other → system_failure; its own is peer_status.
  integ::Status status = integ::Status::completed;
  peer::Status peer_status = peer::Status::completed;  ///< a peer row's own status
};

/// The time-converged reference of one mesh.
struct MeshReference {
  int elements = 0;
  long steps = 0;              ///< of the finest constant-step run (the others have 1/2, 1/4)
  double dt = 0.0;             ///< the finest run's step, s
  /// max_k |R(2N, 4N) − R(N, 2N)|: the estimated error of the coarser extrapolation, an upper
  /// estimate of the reference's own error, m.
  double uncertainty = 0.0;
  double mesh_error = 0.0;     ///< max |R_n − R_∞|, m
  /// R_n on the output grid, m; with several measured DOFs their histories one after the
  /// other (grid.size() values each, in StudySpec::measured's order).
  std::vector<double> tip;
};

/// What a study found.
struct StudyResult {
  std::vector<double> grid;                ///< output times t_k, s
  std::vector<MeshReference> references;   ///< one per element count, ascending
  std::vector<std::string> measured;       ///< the measured DOFs' names (StudySpec::measured)
  std::vector<double> reference_tip;       ///< R_∞ on the grid, m (laid out as MeshReference::tip)
  bool extrapolated = false;               ///< R_∞ is the Richardson value (else the finest R_n)
  double mesh_order = 0.0;                 ///< p used (estimated or given; 0 when not extrapolated)
  bool mesh_order_estimated = false;
  double time_scale = 0.0;                 ///< T = min(T_1, L/|L̇|) that scales the steps, s
  std::vector<Row> rows;                   ///< in the order method, elements, tolerance (coarse first)
  bool reference_failed = false;           ///< a reference run did not complete (no rows then)
  std::string message;                     ///< why, when reference_failed
};

/// Progress of a study: called before each mesh's time reference and before each study run.
/// index (from 0) and total count the items of one kind: the references (one per mesh) or the
/// study runs (one per method, mesh and tolerance: the result's rows).
struct StudyProgress {
  int index = 0;
  int total = 0;
  std::string_view what;   ///< e.g. "8 elements" or "newmark-error, 4 elements, tolerance 1e-06"
  bool reference = false;  ///< a mesh's time reference (else a study run)
};
using ProgressSink = std::function<void(const StudyProgress&)>;

/// Pre-conditions of a spec (InvalidArgument naming the field, its value and the range).
void check_spec(const StudySpec& spec);

/// The spec's model with n elements in every region (db::with_elements_per_region: one
/// protruding region, or the regions of a nested beam, Sec. 4.3). Pre: n ≥ 1; explicit node
/// lists shared with an earlier region; the root, tip, constraint and load nodes nodes of both
/// meshes (InvalidArgument).
[[nodiscard]] db::ModelSpec with_elements(const db::ModelSpec& spec, int n);

/// The tolerances of a method in a study (descending accuracy cost: coarse first).
/// constant: Δt = T / (16·2^k); jerk: J_cr·10^(2−k); error control and peers: 10^(−3−k);
/// "auto": the targets 10^(−4−k) m; k = k0 … k0 + tolerances − 1 (k0 = tolerance_offset),
/// for a peer two decades further, k = k0 … k0 + tolerances + 1 (a BDF code's error per unit
/// of tolerance is about ten times Radau IIA's: its ladder brackets the errors flexb reaches).
[[nodiscard]] std::vector<double> tolerances(const StudySpec& spec, Method method,
                                             double time_scale);

/// The integrator options of one run of the study (a peer method gets error-control options,
/// which the study does not use: see peer_options).
[[nodiscard]] integ::Options run_options(const StudySpec& spec, Method method, double tolerance);

/// The options of a peer run: the solver of the method, rtol = tolerance, the absolute
/// tolerances atol_Y = tol·S (S = ‖Y(t_start)‖∞, the scale of flexb's error rule at the start)
/// and atol_Ẏ = tol·S·2π/T (T the study's time scale), so that the peer's error test
/// (|e_i| ≤ rtol |x_i| + atol_i) matches flexb's ‖e‖∞ ≤ tol·S. Pre: a peer method, S > 0,
/// T > 0 (InvalidArgument).
[[nodiscard]] peer::Options peer_options(const StudySpec& spec, Method method, double tolerance,
                                         double scale, double time_scale);

/// Runs the study. Pre: check_spec. A failing study run is a row with its status (error NaN);
/// a failing reference run ends the study with reference_failed.
[[nodiscard]] StudyResult run_study(const StudySpec& spec, const ProgressSink& progress = {});

/// Samples a tip history onto a grid by cubic Hermite interpolation from (t, y, ẏ) at the
/// accepted steps: feed every accepted state in time order, read the samples at the end.
class HermiteSampler {
public:
  /// Pre: grid ascending, not empty.
  explicit HermiteSampler(std::vector<double> grid);
  /// The state (t, y, ẏ) after an accepted step (or the initial state).
  void add(double t, double y, double v);
  /// The samples so far (NaN where the history did not reach the grid time).
  [[nodiscard]] const std::vector<double>& samples() const noexcept { return samples_; }

private:
  std::vector<double> grid_;
  std::vector<double> samples_;
  std::size_t next_ = 0;
  bool started_ = false;
  double t0_ = 0.0;
  double y0_ = 0.0;
  double v0_ = 0.0;
};

/// max_k |a_k − b_k| (NaN if any term is NaN). Pre: equal sizes.
[[nodiscard]] double max_difference(std::span<const double> a, std::span<const double> b);

/// The observed order p from three solutions on meshes with ratio r:
/// p = log(‖R_1 − R_2‖ / ‖R_2 − R_3‖) / log r (max norms). NaN when ‖R_2 − R_3‖ = 0.
[[nodiscard]] double observed_order(std::span<const double> coarse, std::span<const double> mid,
                                    std::span<const double> fine, double ratio);

/// At equal time error: the steps of method `faster` interpolated (log–log in steps against
/// time_error along its tolerance sequence) at the time error of the `baseline` row with the
/// given tolerance, on n elements, divided by that row's steps. NaN when the baseline row
/// is missing or its error lies outside the other method's range.
[[nodiscard]] double equal_accuracy_step_ratio(const StudyResult& result, int elements,
                                               Method faster, Method baseline,
                                               double baseline_tolerance);

/// The CPU time (s) the cheapest constant-step method of the study (newmark-constant,
/// galpha-constant, radau-constant) needs for a given time error (m) on n elements: along each
/// such method's completed runs (tolerance order), cpu_seconds interpolated log–log in
/// time_error between the two runs that bracket it; the least over those methods. NaN when
/// none brackets it (the error is outside every constant step's range).
[[nodiscard]] double constant_step_cpu_at(const StudyResult& result, int elements,
                                          double time_error);

/// The least CPU time (s) any of `methods` needs for a given time error (m) on n elements, and
/// which method: along each method's completed runs (tolerance order) with time_error > 0 and
/// cpu_seconds > 0, cpu_seconds interpolated log–log in time_error between two consecutive
/// runs that bracket it; the least over such pairs and methods. cpu NaN when none brackets it.
struct CpuAt {
  double cpu_seconds = NAN;
  Method method = Method::newmark_constant;
};
[[nodiscard]] CpuAt least_cpu_at(const StudyResult& result, int elements, double time_error,
                                 std::span<const Method> methods);

/// flexb against a peer at equal accuracy: at each time error 10^−d m (d = 3 … 12) that the
/// peer's runs on n elements bracket, the least CPU of flexb's methods (all_methods, among
/// the study's rows) over the peer's CPU (both interpolated by least_cpu_at). Only the
/// accuracies where both are bracketed.
struct PeerRatio {
  double time_error = 0.0;     ///< m
  CpuAt flexb;                 ///< the cheapest of flexb's methods there
  double peer_cpu_seconds = 0.0;
  double ratio = 0.0;          ///< flexb.cpu_seconds / peer_cpu_seconds
};
[[nodiscard]] std::vector<PeerRatio> peer_ratios(const StudyResult& result, int elements,
                                                 Method peer);

/// A run's CPU time against the cheapest constant step of equal time error: row.cpu_seconds /
/// constant_step_cpu_at(result, row.elements, row.time_error). NaN for a constant-step row, a
/// run that did not complete, or an error outside the constant steps' range.
[[nodiscard]] double cpu_versus_constant(const StudyResult& result, const Row& row);

/// The CSV columns: the contract's (method, elements, tolerance, steps, cpu_seconds, error)
/// first, then time_error, mesh_error, reference, mesh_order, tolerance_kind, rejected,
/// repeats, dt_min, dt_max, estimated_error, reference_uncertainty, status, cpu_vs_constant
/// (cpu_versus_constant; empty where NaN). With several measured DOFs (names m) the columns
/// error_<m> and time_error_<m> follow, for each m.
[[nodiscard]] std::vector<std::string> csv_columns(std::span<const std::string> measured = {});

/// Writes the rows as CSV (csv_columns(result.measured)) (output module's CsvWriter) to out.
void write_csv(const StudyResult& result, std::ostream& out);

}  // namespace flexb::wp
