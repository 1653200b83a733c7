// Work precision: the study, its references and the separation of the errors.
// See work_precision.hpp and interfaces/work_precision.md.
#include "work_precision/work_precision.hpp"

#include "contracts/contracts.hpp"
#include "data_base/nested.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "output/output.hpp"
#include "peer_solvers/peer_solvers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace flexb::wp {

namespace {

constexpr std::array<Method, 7> kMethods{Method::newmark_constant, Method::newmark_jerk,
                                         Method::newmark_error,    Method::galpha_constant,
                                         Method::galpha_error,     Method::radau_constant,
                                         Method::radau_error};
constexpr std::array<Method, 2> kPeers{Method::cvode_bdf, Method::ida};

/// The peers' tolerance ladder runs this many decades beyond flexb's (tolerances()).
constexpr int kPeerExtra = 2;

bool is_constant(const Method m) {
  return m == Method::newmark_constant || m == Method::galpha_constant ||
         m == Method::radau_constant;
}

/// The time integration module's method of a study method.
integ::Method integrator_of(const Method m) {
  switch (m) {
    case Method::galpha_constant:
    case Method::galpha_error: return integ::Method::generalized_alpha;
    case Method::radau_constant:
    case Method::radau_error:
    case Method::automatic: return integ::Method::radau_iia;
    case Method::newmark_constant:
    case Method::newmark_jerk:
    case Method::newmark_error:
    case Method::cvode_bdf:
    case Method::ida: return integ::Method::newmark;  // a peer: not used (peer_options)
  }
  return integ::Method::newmark;
}

/// The tip deflection's index among the free DOFs.
la::Index tip_index(const db::Model& model) {
  return model.free_dof(model.node_dof(model.tip_node(), 0));
}

std::string short_number(const double x) {
  std::array<char, 32> b{};
  (void)std::snprintf(b.data(), b.size(), "%.3g", x);
  return b.data();
}

/// The time scale of the run, T = min(T_1, L/|L̇|) over 65 equally spaced instants: T_1 =
/// 2π/ω_1(L(t)) the first natural period of the stationary beam (finest mesh), L/|L̇| the time
/// in which the length changes by itself (short at the start of a parabolic extrusion). It only
/// scales the step sequences and the reference's step.
/// With other_planes: T_1 is the least over the planes (the largest ω_1). A given
/// spec.time_scale is taken as it is.
double time_scale(const StudySpec& spec) {
  if (spec.time_scale > 0.0) {
    return spec.time_scale;
  }
  std::vector<db::Model> planes{db::Model(with_elements(spec.model, spec.elements.back()))};
  for (const db::ModelSpec& p : spec.other_planes) {
    planes.emplace_back(with_elements(p, spec.elements.back()));
  }
  double omega = 0.0;
  double scale = HUGE_VAL;
  constexpr int kSamples = 64;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = spec.t_start + (spec.t_end - spec.t_start) * i / kSamples;
    const db::AxialState a = planes.front().axial_state(t);
    for (const db::Model& model : planes) {
      const dyn::ModalResult m = dyn::natural_frequencies(model, a.L);
      if (m.status == la::Status::success && m.omega.size() > 0) {
        omega = std::max(omega, m.omega(0));
      }
    }
    if (a.L_dot != 0.0) {
      scale = std::min(scale, a.L / std::abs(a.L_dot));
    }
  }
  require(omega > 0.0, "wp::run_study", "first natural frequency", omega,
          "a stationary beam with a positive first natural frequency somewhere in the run");
  return std::min(2.0 * std::numbers::pi / omega, scale);
}

/// One integration sampled at the grid; summary of the (last) run.
struct Sampled {
  integ::Summary summary;
  std::vector<double> tip;
  double cpu_seconds = 0.0;
  int repeats = 0;
};

/// Repeats once(tip) — one run: it sets out.summary, fills the tip on the grid and returns
/// whether the run completed — until the CPU time sums to min_cpu_seconds (at most 1000 times);
/// out.tip is the first run's, out.cpu_seconds the mean.
template <class Result, class Once>
void repeat_for_cpu(Result& out, const double min_cpu_seconds, Once&& once) {
  constexpr int kMaxRepeats = 1000;
  bool completed = true;
  do {
    std::vector<double> tip;
    completed = once(tip);
    out.cpu_seconds += out.summary.cpu_seconds;
    ++out.repeats;
    if (out.repeats == 1) {
      out.tip = std::move(tip);
    }
  } while (completed && out.cpu_seconds < min_cpu_seconds && out.repeats < kMaxRepeats);
  out.cpu_seconds /= out.repeats;
}

/// The integration of one mesh: its system, Y(t_start) and measured DOFs (MeshSystem).
Sampled run_sampled(const MeshSystem& mesh, const std::vector<double>& grid,
                    const integ::Options& options, const double min_cpu_seconds) {
  const la::Vector v0 = la::zeros(mesh.system->n_dofs());
  Sampled out;
  repeat_for_cpu(out, min_cpu_seconds, [&](std::vector<double>& samples) {
    std::vector<HermiteSampler> samplers(mesh.measured.size(), HermiteSampler(grid));
    out.summary =
        integ::integrate(*mesh.system, mesh.initial, v0, options, [&](const integ::Sample& s) {
          for (std::size_t d = 0; d < samplers.size(); ++d) {
            samplers[d].add(s.state.t, s.state.y(mesh.measured[d]), s.state.v(mesh.measured[d]));
          }
        });
    samples.clear();
    for (const HermiteSampler& h : samplers) {
      samples.insert(samples.end(), h.samples().begin(), h.samples().end());
    }
    return out.summary.status == integ::Status::completed;
  });
  return out;
}

/// Pointwise Richardson extrapolation fine + (fine − coarse)/(r^p − 1).
std::vector<double> richardson(const std::vector<double>& coarse, const std::vector<double>& fine,
                               const double ratio, const double p) {
  const double d = std::pow(ratio, p) - 1.0;
  std::vector<double> r(fine.size());
  for (std::size_t k = 0; k < fine.size(); ++k) {
    r[k] = fine[k] + (fine[k] - coarse[k]) / d;
  }
  return r;
}

}  // namespace

std::string_view to_string(const Method method) {
  switch (method) {
    case Method::newmark_constant: return "newmark-constant";
    case Method::newmark_jerk: return "newmark-jerk";
    case Method::newmark_error: return "newmark-error";
    case Method::galpha_constant: return "galpha-constant";
    case Method::galpha_error: return "galpha-error";
    case Method::radau_constant: return "radau-constant";
    case Method::radau_error: return "radau-error";
    case Method::automatic: return "auto";
    case Method::cvode_bdf: return "cvode-bdf";
    case Method::ida: return "ida";
  }
  return "?";
}

std::optional<Method> method_from_string(const std::string_view name) {
  constexpr std::array<Method, 1> kOptIn{Method::automatic};
  for (const auto& list : {std::span<const Method>(kMethods), std::span<const Method>(kPeers),
                           std::span<const Method>(kOptIn)}) {
    for (const Method m : list) {
      if (to_string(m) == name) {
        return m;
      }
    }
  }
  return std::nullopt;
}

std::span<const Method> all_methods() { return kMethods; }

std::span<const Method> peer_methods() { return kPeers; }

bool is_peer(const Method method) {
  return method == Method::cvode_bdf || method == Method::ida;
}

std::string_view tolerance_kind(const Method method) {
  if (is_constant(method)) {
    return "dt";
  }
  if (method == Method::automatic) {
    return "target";
  }
  return method == Method::newmark_jerk ? "J_cr" : "relative";
}

void check_spec(const StudySpec& spec) {
  constexpr const char* where = "wp::StudySpec";
  require(static_cast<bool>(spec.initial) || static_cast<bool>(spec.system), where, "initial", 0.0,
          "an initial-shape function (or a system factory)");
  require(!spec.measured.empty(), where, "measured.size()", 0.0, "at least one measured DOF");
  require(std::isfinite(spec.time_scale) && spec.time_scale >= 0.0, where, "time_scale",
          spec.time_scale, "0 (computed) or a time scale > 0 s");
  require(std::isfinite(spec.t_start), where, "t_start", spec.t_start, "a finite time in s");
  require(std::isfinite(spec.t_end) && spec.t_end > spec.t_start, where, "t_end", spec.t_end,
          "a finite time > t_start = " + format_value(spec.t_start) + " s");
  require(!spec.elements.empty(), where, "elements.size()", 0.0, "at least one element count");
  for (std::size_t i = 0; i < spec.elements.size(); ++i) {
    require(spec.elements[i] >= 1 && (i == 0 || spec.elements[i] > spec.elements[i - 1]), where,
            "elements[" + std::to_string(i) + "]", spec.elements[i],
            "ascending element counts >= 1");
  }
  require(!spec.methods.empty(), where, "methods.size()", 0.0, "at least one method");
  for (std::size_t i = 0; i < spec.methods.size(); ++i) {
    if (is_peer(spec.methods[i]) && !peer::available()) {
      throw InvalidArgument(where, "methods[" + std::to_string(i) + "]",
                            std::string(to_string(spec.methods[i])),
                            "a method of this build: " + peer::description());
    }
  }
  require(spec.rho_infinity >= 0.0 && spec.rho_infinity <= 1.0, where, "rho_infinity",
          spec.rho_infinity, "a value in [0, 1]");
  require(std::isfinite(spec.initial_dt) && spec.initial_dt > 0.0, where, "initial_dt",
          spec.initial_dt, "a finite step > 0 s");
  require(std::isfinite(spec.jerk_critical) && spec.jerk_critical > 0.0, where, "jerk_critical",
          spec.jerk_critical, "a finite J_cr > 0 m");
  require(spec.tolerances >= 5, where, "tolerances", spec.tolerances,
          "at least 5 tolerances per method (R-ACC-1)");
  require(std::abs(spec.tolerance_offset) <= 10, where, "tolerance_offset", spec.tolerance_offset,
          "an integer in [-10, 10]");
  require(spec.output_intervals >= 10, where, "output_intervals", spec.output_intervals,
          "at least 10 output intervals");
  require(spec.reference_steps_per_period >= 64, where, "reference_steps_per_period",
          spec.reference_steps_per_period, "at least 64 reference steps per period");
  require(std::isfinite(spec.mesh_order) && spec.mesh_order >= 0.0, where, "mesh_order",
          spec.mesh_order, "0 (estimate) or an order > 0");
  require(std::isfinite(spec.min_cpu_seconds) && spec.min_cpu_seconds >= 0.0, where,
          "min_cpu_seconds", spec.min_cpu_seconds, "a time >= 0 s");
  require(spec.model.profile.has_value(), where, "model.profile", 0.0, "a model with a motion L(t)");
  require(spec.model.tip == db::TipSupport::free, where, "model.tip",
          static_cast<double>(spec.model.tip), "a free tip (the study measures its deflection)");
  (void)with_elements(spec.model, 1);  // the mesh-refinement pre-conditions
}

db::ModelSpec with_elements(const db::ModelSpec& spec, const int n) {
  // n elements in every region: one protruding region, or the regions of a nested beam.
  return db::with_elements_per_region(spec, n);
}

std::vector<double> tolerances(const StudySpec& spec, const Method method,
                               const double time_scale_s) {
  std::vector<double> t;
  // A peer's error per unit of tolerance is about ten times Radau IIA's (measured on test
  // case 1: CVODE 1.1e-8 m, Radau IIA 1.6e-9 m at 1e-8), so its ladder runs kPeerExtra decades
  // further, to bracket the time errors flexb's error controls reach.
  const int last = spec.tolerance_offset + spec.tolerances + (is_peer(method) ? kPeerExtra : 0);
  for (int k = spec.tolerance_offset; k < last; ++k) {
    if (is_constant(method)) {
      t.push_back(time_scale_s / (16.0 * std::pow(2.0, k)));
    } else if (method == Method::newmark_jerk) {
      t.push_back(spec.jerk_critical * std::pow(10.0, 2 - k));
    } else if (method == Method::automatic) {
      t.push_back(std::pow(10.0, -4 - k));
    } else {
      t.push_back(std::pow(10.0, -3 - k));
    }
  }
  return t;
}

integ::Options run_options(const StudySpec& spec, const Method method, const double tolerance) {
  integ::Options o;
  o.t_start = spec.t_start;
  o.t_end = spec.t_end;
  o.rho_infinity = spec.rho_infinity;
  o.method = integrator_of(method);
  o.dt = spec.initial_dt;
  switch (method) {
    case Method::newmark_constant:
    case Method::galpha_constant:
    case Method::radau_constant:
      o.control = integ::StepControl::constant;
      o.dt = tolerance;
      break;
    case Method::newmark_jerk:
      o.control = integ::StepControl::jerk;
      o.jerk_critical = tolerance;
      break;
    case Method::newmark_error:
    case Method::galpha_error:
    case Method::radau_error:
    case Method::cvode_bdf:
    case Method::ida:
      o.control = integ::StepControl::error;
      o.tolerance = tolerance;
      break;
    case Method::automatic:
      o.control = integ::StepControl::error;
      o.error_target = tolerance;
      break;
  }
  return o;
}

peer::Options peer_options(const StudySpec& spec, const Method method, const double tolerance,
                           const double scale, const double time_scale_s) {
  require(is_peer(method), "wp::peer_options", "method", static_cast<double>(method),
          "a peer method (cvode-bdf, ida)");
  require(std::isfinite(scale) && scale > 0.0, "wp::peer_options", "scale", scale,
          "the largest initial DOF ||Y(t_start)|| > 0");
  require(std::isfinite(time_scale_s) && time_scale_s > 0.0, "wp::peer_options", "time_scale",
          time_scale_s, "a time scale T > 0 s");
  peer::Options o;
  o.solver = method == Method::cvode_bdf ? peer::Solver::cvode_bdf : peer::Solver::ida;
  o.t_start = spec.t_start;
  o.t_end = spec.t_end;
  o.relative_tolerance = tolerance;
  o.absolute_tolerance_y = tolerance * scale;
  o.absolute_tolerance_v = tolerance * scale * 2.0 * std::numbers::pi / time_scale_s;
  return o;
}

HermiteSampler::HermiteSampler(std::vector<double> grid) : grid_(std::move(grid)) {
  require(!grid_.empty(), "wp::HermiteSampler", "grid.size()", 0.0, "at least one time");
  for (std::size_t k = 1; k < grid_.size(); ++k) {
    require(grid_[k] > grid_[k - 1], "wp::HermiteSampler", "grid[" + std::to_string(k) + "]",
            grid_[k], "ascending times");
  }
  samples_.assign(grid_.size(), NAN);
}

void HermiteSampler::add(const double t, const double y, const double v) {
  // A grid time within round-off of the time sum (1e-12 of the span) counts as reached.
  const double eps = 1e-12 * std::max(1.0, std::abs(grid_.back() - grid_.front()));
  if (!started_) {
    while (next_ < grid_.size() && grid_[next_] <= t + eps) {
      samples_[next_++] = y;  // grid times at (or before) the first state
    }
  } else {
    const double h = t - t0_;
    while (next_ < grid_.size() && grid_[next_] <= t + eps) {
      const double u = h > 0.0 ? std::clamp((grid_[next_] - t0_) / h, 0.0, 1.0) : 1.0;
      const integ::HermiteBasis b = integ::hermite_basis(u);
      samples_[next_++] = b.h00 * y0_ + b.h10 * h * v0_ + b.h01 * y + b.h11 * h * v;
    }
  }
  started_ = true;
  t0_ = t;
  y0_ = y;
  v0_ = v;
}

double max_difference(const std::span<const double> a, const std::span<const double> b) {
  require(a.size() == b.size(), "wp::max_difference", "a.size()", static_cast<double>(a.size()),
          "b.size() = " + std::to_string(b.size()));
  double e = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = std::abs(a[k] - b[k]);
    if (std::isnan(d)) {
      return NAN;
    }
    e = std::max(e, d);
  }
  return e;
}

double observed_order(const std::span<const double> coarse, const std::span<const double> mid,
                      const std::span<const double> fine, const double ratio) {
  require(ratio > 1.0, "wp::observed_order", "ratio", ratio, "a refinement ratio > 1");
  const double d1 = max_difference(coarse, mid);
  const double d2 = max_difference(mid, fine);
  if (!(d2 > 0.0) || !(d1 > 0.0)) {
    return NAN;
  }
  return std::log(d1 / d2) / std::log(ratio);
}

namespace {

/// The study's progress, reported before each item: reference `index` of `references` (one per
/// mesh), then run `index` of `runs` (one per method, mesh and tolerance: the rows).
struct StudyReporter {
  const ProgressSink& sink;
  int references = 0;
  int runs = 0;
  int index = 0;
  bool in_references = true;  ///< the kind of the last item reported
  void reference(const std::string& what) { report(what, true); }
  void run(const std::string& what) { report(what, false); }
  void report(const std::string& what, const bool is_reference) {
    if (is_reference != in_references) {
      in_references = is_reference;
      index = 0;
    }
    if (sink) {
      sink(StudyProgress{index, is_reference ? references : runs, what, is_reference});
    }
    ++index;
  }
};

/// The output grid: output_intervals + 1 times from t_start to t_end (the last exactly t_end).
std::vector<double> output_grid(const StudySpec& spec) {
  const double span = spec.t_end - spec.t_start;
  std::vector<double> grid;
  for (int k = 0; k <= spec.output_intervals; ++k) {
    grid.push_back(k == spec.output_intervals ? spec.t_end
                                              : spec.t_start + span * k / spec.output_intervals);
  }
  return grid;
}

/// The system of each mesh (MeshSystem), in the order of spec.elements.
using Meshes = std::vector<MeshSystem>;

/// The mesh's system: spec.system's, or the planar BeamSystem measuring the tip deflection.
/// Pre (InvalidArgument): Y(t_start) of the system's size; measured DOFs inside it, as many
/// as spec.measured names.
MeshSystem mesh_system(const StudySpec& spec, const db::Model& model) {
  MeshSystem m;
  if (spec.system) {
    m = spec.system(model);
  } else {
    m.system = std::make_unique<dyn::BeamSystem>(model);
    m.initial = spec.initial(model);
    m.measured = {tip_index(model)};
  }
  require(m.system != nullptr, "wp::StudySpec", "system(model)", 0.0, "a system");
  require(m.initial.size() == m.system->n_dofs(), "wp::StudySpec", "initial(model).size()",
          static_cast<double>(m.initial.size()), "the model's number of DOFs");
  require(m.measured.size() == spec.measured.size(), "wp::StudySpec", "measured DOFs",
          static_cast<double>(m.measured.size()),
          "one per name of measured (" + std::to_string(spec.measured.size()) + ")");
  for (const la::Index i : m.measured) {
    require(i >= 0 && i < m.system->n_dofs(), "wp::StudySpec", "measured DOF",
            static_cast<double>(i), "a free DOF of the system");
  }
  return m;
}

/// 1. The time reference of each mesh: Newmark (1/4, 1/2) at constant Δt = span/N, span/2N and
///    span/4N; R_n = Richardson of the two finer runs with the method's order 2; its
///    uncertainty = max |R(2N, 4N) − R(N, 2N)|, the estimated error of the coarser extrapolation
///    (an upper estimate of the finer one's, whose error is O(Δt³)). False (with the result's
///    reference_failed and message set) when a reference run does not complete.
bool mesh_references(const StudySpec& spec, Meshes& meshes, StudyResult& result,
                     StudyReporter& report) {
  const double span = spec.t_end - spec.t_start;
  const double steps_per_second = spec.reference_steps_per_period / result.time_scale;
  const long n_base = std::max(16L, static_cast<long>(std::ceil(0.25 * steps_per_second * span)));
  for (const int n : spec.elements) {
    report.reference(std::to_string(n) + " elements");
    meshes.push_back(mesh_system(spec, db::Model(with_elements(spec.model, n))));
    std::array<Sampled, 3> runs;
    integ::Options o = run_options(spec, Method::newmark_constant, 1.0);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      o.dt = span / static_cast<double>(n_base << i);
      runs[i] = run_sampled(meshes.back(), result.grid, o, 0.0);
      if (runs[i].summary.status != integ::Status::completed) {
        result.reference_failed = true;
        result.message = "the time reference of " + std::to_string(n) +
                         " elements (Newmark, constant dt = " + format_value(o.dt) +
                         " s) did not complete: " +
                         std::string(integ::to_string(runs[i].summary.status)) + ": " +
                         runs[i].summary.message;
        return false;
      }
    }
    MeshReference ref;
    ref.elements = n;
    ref.steps = runs[2].summary.steps;
    ref.dt = o.dt;
    ref.tip = richardson(runs[1].tip, runs[2].tip, 2.0, 2.0);
    ref.uncertainty = max_difference(ref.tip, richardson(runs[0].tip, runs[1].tip, 2.0, 2.0));
    result.references.push_back(std::move(ref));
  }
  return true;
}

/// 2. The mesh-converged reference R_∞: Richardson in the element count from the two finest
///    meshes, with p given or observed on the three finest (equal ratios needed); then each
///    mesh's error against it.
void converged_reference(const StudySpec& spec, StudyResult& result) {
  const auto& refs = result.references;
  const auto n_meshes = static_cast<int>(spec.elements.size());
  result.reference_tip = refs.back().tip;
  if (n_meshes >= 2) {
    const int n_fine = spec.elements[static_cast<std::size_t>(n_meshes - 1)];
    const int n_mid = spec.elements[static_cast<std::size_t>(n_meshes - 2)];
    const double ratio = static_cast<double>(n_fine) / n_mid;
    double p = spec.mesh_order;
    if (p == 0.0 && n_meshes >= 3) {
      const int n_coarse_mesh = spec.elements[static_cast<std::size_t>(n_meshes - 3)];
      const double ratio2 = static_cast<double>(n_mid) / n_coarse_mesh;
      if (std::abs(ratio2 - ratio) <= 1e-12 * ratio) {
        p = observed_order(refs[refs.size() - 3].tip, refs[refs.size() - 2].tip, refs.back().tip,
                           ratio);
        result.mesh_order_estimated = true;
      }
    }
    // Extrapolate only with a plausible order (0.5 … 12: an order outside says the meshes are
    // not in the asymptotic range, or the differences are at the reference's round-off).
    if (std::isfinite(p) && p >= 0.5 && p <= 12.0) {
      result.reference_tip = richardson(refs[refs.size() - 2].tip, refs.back().tip, ratio, p);
      result.extrapolated = true;
      result.mesh_order = p;
    } else {
      result.mesh_order = result.mesh_order_estimated ? p : 0.0;
    }
  }
  for (MeshReference& r : result.references) {
    r.mesh_error = max_difference(r.tip, result.reference_tip);
  }
}

/// A peer's run of the study, repeated (as run_sampled) until its CPU time sums to
/// min_cpu_seconds; the tip at the grid from the peer's own interpolant.
struct PeerSampled {
  peer::Summary summary;
  std::vector<double> tip;
  double cpu_seconds = 0.0;
  int repeats = 0;
};

PeerSampled run_peer(const MeshSystem& mesh, const std::vector<double>& grid,
                     const peer::Options& options, const double min_cpu_seconds) {
  const la::Vector v0 = la::zeros(mesh.system->n_dofs());
  PeerSampled out;
  repeat_for_cpu(out, min_cpu_seconds, [&](std::vector<double>& samples) {
    samples.assign(grid.size() * mesh.measured.size(), NAN);
    std::size_t k = 0;
    out.summary = peer::integrate(*mesh.system, mesh.initial, v0, options, grid,
                                  [&](double /*t*/, const la::Vector& y, const la::Vector& /*v*/) {
                                    for (std::size_t d = 0; d < mesh.measured.size(); ++d) {
                                      samples[d * grid.size() + k] = y(mesh.measured[d]);
                                    }
                                    ++k;
                                  });
    return out.summary.status == peer::Status::completed;
  });
  return out;
}

integ::Status study_status(const peer::Status s) {
  switch (s) {
    case peer::Status::completed: return integ::Status::completed;
    case peer::Status::budget_exceeded: return integ::Status::budget_exceeded;
    case peer::Status::solver_failure:
    case peer::Status::system_failure:
    case peer::Status::unavailable: return integ::Status::system_failure;
  }
  return integ::Status::system_failure;
}

/// The row of a run s (Sampled or PeerSampled) of method m at tol on mesh e with the given
/// status: its counts, CPU time and its errors against the mesh's time reference and R_∞.
template <class Run>
Row row_of(const StudySpec& spec, const StudyResult& result, const Method m, const std::size_t e,
           const double tol, const Run& s, const integ::Status status) {
  Row row;
  row.method = m;
  row.elements = spec.elements[e];
  row.tolerance = tol;
  row.steps = s.summary.steps;
  row.rejected = s.summary.rejected;
  row.cpu_seconds = s.cpu_seconds;
  row.repeats = s.repeats;
  row.status = status;
  row.dt_min = s.summary.dt_min;
  row.dt_max = s.summary.dt_max;
  row.mesh_error = result.references[e].mesh_error;
  const bool done = status == integ::Status::completed;
  row.time_error = done ? max_difference(s.tip, result.references[e].tip) : NAN;
  row.error = done ? max_difference(s.tip, result.reference_tip) : NAN;
  // Each measured DOF's part of the histories (laid out one after the other).
  const std::size_t n = result.grid.size();
  for (std::size_t d = 0; d < spec.measured.size(); ++d) {
    const auto part = [&](const std::vector<double>& h) {
      return std::span<const double>(h).subspan(d * n, n);
    };
    row.dof_time_errors.push_back(done ? max_difference(part(s.tip), part(result.references[e].tip))
                                       : NAN);
    row.dof_errors.push_back(done ? max_difference(part(s.tip), part(result.reference_tip)) : NAN);
  }
  return row;
}

/// 3. One study run's row: method m at tolerance tol on mesh e, its errors against the mesh's
///    time reference and against R_∞ (a peer's run through peer::integrate, peer_options).
Row study_row(const StudySpec& spec, const Meshes& meshes, const StudyResult& result,
              const Method m, const std::size_t e, const double tol) {
  if (is_peer(m)) {
    const double scale = la::max_abs(meshes[e].initial);
    const PeerSampled s = run_peer(meshes[e], result.grid,
                                   peer_options(spec, m, tol, scale, result.time_scale),
                                   spec.min_cpu_seconds);
    Row row = row_of(spec, result, m, e, tol, s, study_status(s.summary.status));
    row.peer_status = s.summary.status;
    row.estimated_error = NAN;
    return row;
  }
  integ::Options o = run_options(spec, m, tol);
  if (m == Method::automatic) {  // the target measures what the study measures
    o.target_dofs = meshes[e].measured;
  }
  const Sampled s = run_sampled(meshes[e], result.grid, o, spec.min_cpu_seconds);
  Row row = row_of(spec, result, m, e, tol, s, s.summary.status);
  row.estimated_error = s.summary.error_estimate;
  return row;
}

}  // namespace

StudyResult run_study(const StudySpec& spec, const ProgressSink& progress) {
  check_spec(spec);
  StudyResult result;
  result.measured = spec.measured;
  result.grid = output_grid(spec);
  result.time_scale = time_scale(spec);

  const auto n_meshes = static_cast<int>(spec.elements.size());
  StudyReporter report{progress, n_meshes};
  std::vector<std::vector<double>> tols;
  for (const Method m : spec.methods) {
    tols.push_back(tolerances(spec, m, result.time_scale));
    report.runs += n_meshes * static_cast<int>(tols.back().size());
  }
  Meshes meshes;
  if (!mesh_references(spec, meshes, result, report)) {
    return result;
  }
  converged_reference(spec, result);
  for (std::size_t mi = 0; mi < spec.methods.size(); ++mi) {
    const Method m = spec.methods[mi];
    for (std::size_t e = 0; e < spec.elements.size(); ++e) {
      for (const double tol : tols[mi]) {
        report.run(std::string(to_string(m)) + ", " + std::to_string(spec.elements[e]) +
               " elements, tolerance " + short_number(tol));
        result.rows.push_back(study_row(spec, meshes, result, m, e, tol));
      }
    }
  }
  return result;
}

double equal_accuracy_step_ratio(const StudyResult& result, const int elements,
                                 const Method faster, const Method baseline,
                                 const double baseline_tolerance) {
  const Row* base = nullptr;
  std::vector<const Row*> curve;
  for (const Row& r : result.rows) {
    if (r.elements != elements || r.status != integ::Status::completed) {
      continue;
    }
    if (r.method == baseline &&
        std::abs(r.tolerance - baseline_tolerance) <= 1e-9 * baseline_tolerance) {
      base = &r;
    }
    if (r.method == faster && r.time_error > 0.0) {
      curve.push_back(&r);
    }
  }
  if (base == nullptr || !(base->time_error > 0.0) || curve.size() < 2) {
    return NAN;
  }
  const double target = std::log(base->time_error);
  for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
    const double e0 = std::log(curve[i]->time_error);
    const double e1 = std::log(curve[i + 1]->time_error);
    if ((target - e0) * (target - e1) <= 0.0 && e0 != e1) {
      const double w = (target - e0) / (e1 - e0);
      const double log_steps = (1.0 - w) * std::log(static_cast<double>(curve[i]->steps)) +
                               w * std::log(static_cast<double>(curve[i + 1]->steps));
      return std::exp(log_steps) / static_cast<double>(base->steps);
    }
  }
  return NAN;
}

CpuAt least_cpu_at(const StudyResult& result, const int elements, const double time_error,
                   const std::span<const Method> methods) {
  CpuAt best;
  if (!(time_error > 0.0)) {
    return best;
  }
  const double target = std::log(time_error);
  for (const Method m : methods) {
    const Row* previous = nullptr;
    for (const Row& r : result.rows) {
      if (r.method != m || r.elements != elements || r.status != integ::Status::completed ||
          !(r.time_error > 0.0) || !(r.cpu_seconds > 0.0)) {
        continue;
      }
      if (previous != nullptr) {
        const double e0 = std::log(previous->time_error);
        const double e1 = std::log(r.time_error);
        if ((target - e0) * (target - e1) <= 0.0 && e0 != e1) {
          const double w = (target - e0) / (e1 - e0);
          const double cpu = std::exp((1.0 - w) * std::log(previous->cpu_seconds) +
                                      w * std::log(r.cpu_seconds));
          if (std::isnan(best.cpu_seconds) || cpu < best.cpu_seconds) {
            best = CpuAt{cpu, m};
          }
        }
      }
      previous = &r;
    }
  }
  return best;
}

double constant_step_cpu_at(const StudyResult& result, const int elements,
                            const double time_error) {
  constexpr std::array<Method, 3> kConstant{Method::newmark_constant, Method::galpha_constant,
                                            Method::radau_constant};
  return least_cpu_at(result, elements, time_error, kConstant).cpu_seconds;
}

std::vector<PeerRatio> peer_ratios(const StudyResult& result, const int elements,
                                   const Method peer) {
  std::vector<PeerRatio> out;
  const std::array<Method, 1> peers{peer};
  for (int d = 3; d <= 12; ++d) {
    const double e = std::pow(10.0, -d);
    const CpuAt p = least_cpu_at(result, elements, e, peers);
    const CpuAt f = least_cpu_at(result, elements, e, kMethods);
    if (std::isfinite(p.cpu_seconds) && std::isfinite(f.cpu_seconds)) {
      out.push_back(PeerRatio{e, f, p.cpu_seconds, f.cpu_seconds / p.cpu_seconds});
    }
  }
  return out;
}

double cpu_versus_constant(const StudyResult& result, const Row& row) {
  if (is_constant(row.method) || row.status != integ::Status::completed) {
    return NAN;
  }
  return row.cpu_seconds / constant_step_cpu_at(result, row.elements, row.time_error);
}

std::vector<std::string> csv_columns(const std::span<const std::string> measured) {
  std::vector<std::string> c{"method",         "elements",  "tolerance",  "steps",      "cpu_seconds",
          "error",          "time_error", "mesh_error", "reference",  "mesh_order",
          "tolerance_kind", "rejected",  "repeats",    "dt_min",     "dt_max",
          "estimated_error", "reference_uncertainty", "status", "cpu_vs_constant"};
  if (measured.size() > 1) {
    for (const std::string& m : measured) {
      c.push_back("error_" + m);
      c.push_back("time_error_" + m);
    }
  }
  return c;
}

void write_csv(const StudyResult& result, std::ostream& out) {
  out::CsvWriter csv(out, csv_columns(result.measured));
  const bool per_dof = result.measured.size() > 1;
  const std::string reference = result.extrapolated ? "richardson" : "finest-mesh";
  for (const Row& r : result.rows) {
    double uncertainty = NAN;
    for (const MeshReference& m : result.references) {
      if (m.elements == r.elements) {
        uncertainty = m.uncertainty;
      }
    }
    std::vector<out::CsvCell> cells{
        to_string(r.method), r.elements, r.tolerance, static_cast<std::int64_t>(r.steps),
        r.cpu_seconds, r.error, r.time_error, r.mesh_error, reference, result.mesh_order,
        tolerance_kind(r.method), static_cast<std::int64_t>(r.rejected), r.repeats,
        r.dt_min, r.dt_max, r.estimated_error, uncertainty,
        is_peer(r.method) ? peer::to_string(r.peer_status) : integ::to_string(r.status),
        cpu_versus_constant(result, r)};
    for (std::size_t d = 0; per_dof && d < result.measured.size(); ++d) {
      cells.emplace_back(r.dof_errors[d]);
      cells.emplace_back(r.dof_time_errors[d]);
    }
    csv.row(cells);
  }
}

}  // namespace flexb::wp
