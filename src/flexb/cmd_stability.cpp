// flexb stability SCENE [--json] [--loci FILE] [--plot[=FILE]] [--modes N] [--step dU]
// [--richardson] [--richardson-csv FILE]:
// critical values of the frozen system along a sweep of the non-dimensional velocity U
// (thesis Ch. 5; SRS Sec. 3.4).
//
// The scene decides the family (stability_analysis/families.hpp):
//   beam, polynomial profile   option (a) of App. F: L = stability.frozen_L fixed,
//                              L̇ = ±U√(EI/ρA)/L (the sign: stability.direction), L̈ = axial.a;
//   beam, any other profile    option (a) frozen at frozen_L with L̈ = L̈(t_start) of the profile;
//   beam, parabolic profile    L = η√t frozen at frozen_L: L̇ = U√(EI/ρA)/L, L̈ = −L̇²/L (Sec. 5.5);
//   pipe                       U = vL√(M/EI), β = M/(M+m) (Sec. 5.6). U is non-dimensional, so
//                              the pipe's length, EI and mass per length are set to 1.
//   spatial beam               option (a) of the spatial system (6.61) at frozen_L, the frame's ω,
//                              ω̇ of time.start held, U of the x–y plane's EI_z; where the planes
//                              decouple (no rotation, or about Z alone) each plane is swept apart.
// The sweep runs from U = 0 to stability.U_max; every critical value is root-found by the
// stability module; the static (Euler) values — where K_eq is singular — are listed beside them.
#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb/analyses.hpp"
#include "flexb/command.hpp"
#include "flexb/stability_richardson.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "output/output.hpp"
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"
#include "stability_analysis/families.hpp"
#include "stability_analysis/stability_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace flexb::cli {

namespace {

struct StabilityOptions {
  SceneInput scene;
  bool json = false;
  std::string loci;
  int modes = -1;       // −1: the default (3 for beams, as Figs. 5.1–5.3; 2 for pipes)
  double step = 0.25;   // largest sweep step |ΔU|; halved where matching is ambiguous
  bool richardson = false;     // also sweep 2n and 4n elements and extrapolate (R-STAB-21)
  std::string richardson_csv;  // the extrapolated values as CSV (implies richardson)
  AnalysisOptions analysis;
};

/// The samples of det K_eq for the static (Euler) values: a sign change is bracketed when the
/// sample spacing is below the spacing of neighbouring roots (about 2π per pair, Table 5.10).
constexpr int kStaticSamplesPerUnitU = 20;
constexpr double kTolerance = 1e-12;  // relative, of each root-found value (≤ 1e-8 required)

/// The spatial scene's study (beam.model = "spatial"): option (a) at frozen_L with the frame
/// frozen at time.start; the planes' families when they decouple at both ends of the sweep
/// (the coupling is that of ω and ω̇ alone, which the sweep holds).
Study spatial_study(const scene::Scene& s, Study st) {
  if (s.axial->profile == scene::Profile::parabolic) {
    throw s.error("axial.profile", "\"parabolic\"",
                  "a profile other than parabolic: flexb stability of a spatial scene sweeps "
                  "option (a), L fixed and L_dot = U sqrt(EI_z/rho_A)/L");
  }
  const db::Model model(scene::model_spec(s));
  scene::SpatialSpec spec = scene::spatial_spec(s, model);
  const dyn::SpatialBeamSystem system(model, std::move(spec.EI_y), spec.rotation);
  const elem::RigidBodyMotion motion =
      spec.rotation ? stab::frozen_motion(*spec.rotation, s.time ? s.time->start : 0.0)
                    : elem::RigidBodyMotion{};
  const stab::Direction d = s.stability->direction == scene::Direction::extrusion
                                ? stab::Direction::extrusion
                                : stab::Direction::retraction;
  const bool polynomial = s.axial->profile == scene::Profile::polynomial;
  const double L = s.stability->frozen_L;
  st.family = stab::spatial_fixed_length_family(system, L, d, polynomial ? s.axial->a : s.derived.L_ddot,
                                                motion, s.beam->rho_A, s.beam->EI);
  st.family_name = polynomial ? "spatial, fixed-length" : "spatial, fixed-length, L_ddot at t_start";
  const stab::PlaneDofs planes = stab::plane_dofs(system);
  bool decouple = true;
  for (const double U : {st.sweep.U_begin, st.sweep.U_end}) {
    dyn::SystemMatrices m;
    st.family(U, m);
    decouple = decouple && stab::planes_decouple(m, planes);
  }
  if (decouple) {
    st.planes.emplace_back(stab::ModePlane::y, stab::restricted_family(st.family, planes.y));
    st.planes.emplace_back(stab::ModePlane::z, stab::restricted_family(st.family, planes.z));
  }
  st.spatial = true;
  st.speed_per_U = std::sqrt(s.beam->EI / s.beam->rho_A) / L;
  st.scene_U = s.derived.U;
  st.sweep.labelling = stab::Labelling::eigenvalue;
  st.elements = s.beam->elements;
  return st;
}

}  // namespace

Study study_of(const scene::Scene& s, const int modes, const double step) {
  if (!s.stability) {
    throw s.error("stability", "no [stability] table",
                  "a [stability] table with U_max (the end of the sweep of U)");
  }
  Study st;
  st.sweep.U_begin = 0.0;
  st.sweep.U_end = s.stability->U_max;
  st.sweep.step = step;
  st.sweep.tolerance = kTolerance;
  if (s.is_spatial()) {
    st.sweep.modes = modes >= 0 ? modes : 3;
    return spatial_study(s, std::move(st));
  }
  if (s.is_pipe()) {
    stab::PipeSpec spec;
    switch (s.pipe->supports) {
      case scene::PipeSupports::pinned_pinned: spec.supports = stab::PipeSupports::pinned_pinned; break;
      case scene::PipeSupports::clamped_clamped: spec.supports = stab::PipeSupports::clamped_clamped; break;
      case scene::PipeSupports::clamped_free: spec.supports = stab::PipeSupports::clamped_free; break;
    }
    spec.beta = s.pipe->beta;
    spec.n_elements = s.pipe->elements;
    st.family = stab::pipe_family(spec);
    st.sweep.labelling = stab::pipe_labelling(spec.supports);
    st.sweep.modes = modes >= 0 ? modes : 2;
    st.family_name = "pipe";
    st.elements = s.pipe->elements;
    return st;
  }
  const dyn::BeamSystem system{db::Model(scene::model_spec(s))};
  const double rho_A = s.beam->rho_A;
  const double EI = s.beam->EI;
  const double L = s.stability->frozen_L;
  if (s.axial->profile == scene::Profile::parabolic) {
    st.family = stab::parabolic_family(system, L, rho_A, EI);
    st.family_name = "parabolic";
  } else {
    // Option (a) for every other profile: the sweep replaces L̇; L̈ is the polynomial's a, or
    // the profile's L̈ at t_start (a scene made for `run` needs no second file).
    const stab::Direction d = s.stability->direction == scene::Direction::extrusion
                                  ? stab::Direction::extrusion
                                  : stab::Direction::retraction;
    const bool polynomial = s.axial->profile == scene::Profile::polynomial;
    const double L_ddot = polynomial ? s.axial->a : s.derived.L_ddot;
    st.family = stab::fixed_length_family(system, L, d, L_ddot, rho_A, EI);
    st.family_name = polynomial ? "fixed-length" : "fixed-length, L_ddot at t_start";
  }
  st.speed_per_U = std::sqrt(EI / rho_A) / L;  // (5.12): U = L L̇ √(ρA/EI)
  st.scene_U = s.derived.U;
  st.sweep.labelling = stab::Labelling::eigenvalue;
  st.sweep.modes = modes >= 0 ? modes : 3;
  st.elements = s.beam->elements;
  return st;
}

namespace {

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Writes the loci of the labels 1..max_labels (all when max_labels is 0 or larger than 2n).
void write_loci(const stab::Loci& loci, const std::filesystem::path& path, la::Index max_labels) {
  std::vector<std::string> header{"U"};
  la::Index n = loci.lambda.empty() ? 0 : loci.lambda.front().size();
  if (max_labels > 0 && max_labels < n) {
    n = max_labels;
  }
  for (la::Index j = 1; j <= n; ++j) {
    header.push_back("re_" + std::to_string(j));
    header.push_back("im_" + std::to_string(j));
  }
  out::AtomicFile file(path);
  out::CsvWriter csv(file.stream(), header);
  std::vector<out::CsvCell> row(header.size(), out::CsvCell(0.0));
  for (std::size_t k = 0; k < loci.U.size(); ++k) {
    row[0] = loci.U[k];
    for (la::Index j = 0; j < n; ++j) {
      const auto c = static_cast<std::size_t>(2 * j + 1);
      row[c] = loci.lambda[k](j).real();
      row[c + 1] = loci.lambda[k](j).imag();
    }
    csv.row(row);
  }
  file.commit();
}

/// The plot's file (AnalysisOptions::plot_target; no --out): --plot=FILE, else beside the loci
/// file (its name with .png), else loci.png.
std::filesystem::path plot_path(const StabilityOptions& o) {
  if (!o.analysis.plot_file().empty() || o.loci.empty()) {
    return o.analysis.plot_target({}, "loci.png");
  }
  std::filesystem::path p(o.loci);
  return p.replace_extension(".png");
}

/// The critical values as the plot marks them: label, U, type (the JSON's names).
void write_marks(const std::vector<stab::CriticalValue>& critical, const std::filesystem::path& path) {
  out::AtomicFile file(path);
  out::CsvWriter csv(file.stream(), {"label", "U", "type"});
  for (const stab::CriticalValue& e : critical) {
    csv.row({e.name, e.U, stab::to_string(e.type)});
  }
  file.commit();
}

/// The loci plot into png: the tracked modes' eigenvalues (labels 1 … 2·modes), as Figs. 5.1–5.3
/// draw them (the higher ones would set the scale of Im λ and hide them), each critical value
/// marked with its label, the axes with their units, the scene's title above. The data go to
/// scratch files beside the plot, removed after drawing. False (with a message) when no plot.
bool draw_loci(const scene::Scene& s, const Study& st, const stab::StabilityResult& r,
               const std::filesystem::path& png) {
  std::filesystem::path data = png;
  data.replace_extension(".plot-data.csv");
  std::filesystem::path marks = png;
  marks.replace_extension(".plot-marks.csv");
  write_loci(r.loci, data, 2 * static_cast<la::Index>(st.sweep.modes));
  write_marks(r.critical, marks);
  out::PlotLabels labels;
  labels.title = plot_title(s);
  labels.marks = marks;
  labels.x_label = s.is_pipe() ? "U = v·L·√(M/EI) (–, Eq. 5.25)" : "U = v·L·√(ρA/EI) (–, Eq. 5.12)";
  labels.y_unit = s.is_pipe() ? "– (non-dimensional time)" : "1/s";
  const out::PlotResult p = out::plot(out::PlotKind::loci, data, png, labels);
  std::error_code ignored;
  std::filesystem::remove(data, ignored);
  std::filesystem::remove(marks, ignored);
  if (!p.ok) {
    std::cerr << "flexb stability: no plot written (" << p.message << ")\n";
  }
  return p.ok;
}

out::Json event_json(const stab::CriticalValue& e, const Study& st) {
  out::Json j;
  j.set("label", e.name).set("U", e.U).set("type", stab::to_string(e.type));
  j.set("label_base", e.label);
  if (st.speed_per_U > 0.0) {
    j.set("speed_m_s", e.U * st.speed_per_U);
  }
  j.set("eigenvalue", out::Json::numbers(std::array<double, 2>{e.eigenvalue.real(),
                                                                e.eigenvalue.imag()}));
  j.set("before", stab::to_string(e.before)).set("after", stab::to_string(e.after));
  return j;
}

/// name left-aligned in `columns` columns (a prime ′ is three bytes of UTF-8, one column).
std::string padded(const std::string& name, const std::size_t columns) {
  std::size_t width = 0;
  for (const char c : name) {
    width += (static_cast<unsigned char>(c) & 0xC0U) != 0x80U ? 1 : 0;  // UTF-8 lead bytes
  }
  return name + std::string(width < columns ? columns - width : 0, ' ');
}

/// The number of eigenvalue labels of the sweep (2n).
la::Index label_count(const stab::StabilityResult& r) {
  return r.loci.lambda.empty() ? 0 : r.loci.lambda.front().size();
}

/// The sweep's outcome: its result (a spatial scene's planes swept apart: their critical values
/// merged in ascending U, no loci), the plane of each critical value ("y", "z", "coupled"; empty
/// for a planar scene) and the eigenvalue labels of one sweep (2n; of each plane, n per plane).
struct Outcome {
  stab::StabilityResult r;
  std::vector<std::string> planes;
  la::Index eigenvalues = 0;
};

/// family, stopping at its next sample after SIGINT/SIGTERM (Interrupted, exit 1).
stab::FrozenFamily stoppable(stab::FrozenFamily family) {
  return [family = std::move(family)](const double U, dyn::SystemMatrices& m) {
    throw_if_stopped("stability");
    family(U, m);
  };
}

/// The sweep of the study: one analyse() of its family, or one per plane (Study::planes).
Outcome sweep_of(const Study& st) {
  Outcome o;
  if (st.planes.empty()) {
    o.r = stab::analyse(stoppable(st.family), st.sweep);
    o.eigenvalues = label_count(o.r);
    o.planes.assign(o.r.critical.size(), st.spatial ? "coupled" : "");
    return o;
  }
  o.r.status = la::Status::success;
  std::vector<std::pair<stab::CriticalValue, std::string>> events;
  for (const auto& [plane, family] : st.planes) {
    stab::StabilityResult p = stab::analyse(stoppable(family), st.sweep);
    if (p.status != la::Status::success) {
      o.r.status = p.status;
      o.r.message = std::string("the ") + stab::to_string(plane) + " plane: " + p.message;
      return o;
    }
    o.eigenvalues = label_count(p);
    for (stab::CriticalValue& e : p.critical) {
      events.emplace_back(std::move(e), stab::to_string(plane));
    }
  }
  std::ranges::stable_sort(events, [](const auto& a, const auto& b) { return a.first.U < b.first.U; });
  for (auto& [e, plane] : events) {
    o.r.critical.push_back(std::move(e));
    o.planes.push_back(plane);
  }
  return o;
}

/// Which labels were searched for which events (R-STAB-17): a default that follows a few modes
/// says so, and that no way into instability was left out.
std::string searched(const Study& st, const Outcome& o) {
  const la::Index n = o.eigenvalues;
  const la::Index tracked =
      st.sweep.modes == 0 ? n : std::min<la::Index>(n, 2 * la::Index{st.sweep.modes});
  const std::string each = st.planes.empty() ? "" : " of each plane (y, z: swept apart)";
  return "divergences, Hopf crossings and imaginary-axis collisions searched among all " +
         std::to_string(n) + " eigenvalues" + each + "; real-axis coalescences among eigenvalues 1-" +
         std::to_string(tracked) +
         (tracked < n ? " (--modes " + std::to_string(st.sweep.modes) + "; --modes 0: all)"
                      : std::string(" (all)"));
}

void print_text(const scene::Scene& s, const Study& st, const Outcome& o,
                const std::vector<double>& statics) {
  const stab::StabilityResult& r = o.r;
  std::cout << "Critical values of " << s.file << " (" << st.family_name << " family, "
            << st.elements << " elements, U from 0 to " << out::format_double(st.sweep.U_end)
            << (st.spatial ? ", U = L L_dot sqrt(rho_A/EI_z)" : "") << "):\n" << searched(st, o)
            << "\n";
  if (st.speed_per_U > 0.0) {
    std::cout << "speed = U x " << out::format_double(st.speed_per_U) << " m/s at L = "
              << out::format_double(s.stability->frozen_L) << " m; the scene's own U (t_start) = "
              << out::format_double(st.scene_U) << "\n";
  }
  std::cout << (st.spatial ? "plane    " : "")
            << "label           U           type      speed [m/s]  before -> after\n";
  for (std::size_t i = 0; i < r.critical.size(); ++i) {
    const stab::CriticalValue& e = r.critical[i];
    std::array<char, 192> line{};
    std::array<char, 32> speed{'-'};
    if (st.speed_per_U > 0.0) {
      (void)std::snprintf(speed.data(), speed.size(), "%.6g", e.U * st.speed_per_U);
    }
    (void)std::snprintf(line.data(), line.size(), " %14.10g  %-12s %-11s %s -> %s\n", e.U,
                        stab::to_string(e.type), speed.data(), stab::to_string(e.before),
                        stab::to_string(e.after));
    std::cout << (st.spatial ? padded(o.planes[i], 9) : std::string()) << padded(e.name, 10)
              << line.data();
  }
  std::cout << "static (Euler) values, K_eq singular:";
  for (const double U : statics) {
    std::cout << ' ' << out::format_double(U);
  }
  std::cout << (statics.empty() ? " none\n" : "\n");
}

/// The object of --json (docs/outputs.md).
out::Json result_json(const scene::Scene& s, const Study& st, const Outcome& o,
                      const std::vector<double>& statics, const double cpu) {
  const stab::StabilityResult& r = o.r;
  out::Json j;
  j.set("scene", s.file).set("title", s.title);
  j.set("status", r.status == la::Status::success ? std::string("completed") : r.message);
  j.set("family", st.family_name).set("elements", st.elements);
  if (st.spatial) {
    j.set("model", "spatial").set("planes_swept_apart", !st.planes.empty());
  }
  j.set("effects", out::Json::strings(s.effects.names()));
  out::Json sweep;
  sweep.set("U_min", st.sweep.U_begin).set("U_max", st.sweep.U_end);
  if (!s.is_pipe()) {
    sweep.set("frozen_L", s.stability->frozen_L).set("scene_U", st.scene_U);
    sweep.set("speed_m_s_per_U", st.speed_per_U);
    sweep.set("direction", s.stability->direction == scene::Direction::extrusion
                               ? "extrusion"
                               : "retraction");
  }
  sweep.set("modes_tracked", st.sweep.modes).set("eigenvalues", o.eigenvalues);
  sweep.set("searched", searched(st, o)).set("max_step", st.sweep.step);
  sweep.set("tolerance", st.sweep.tolerance).set("samples", r.loci.U.size());
  j.set("sweep", std::move(sweep));
  out::Json critical{out::Json::Array{}};
  for (std::size_t i = 0; i < r.critical.size(); ++i) {
    out::Json e = event_json(r.critical[i], st);
    if (st.spatial) {
      e.set("plane", o.planes[i]);
    }
    critical.push(std::move(e));
  }
  j.set("critical", std::move(critical));
  j.set("static_critical", out::Json::numbers(statics));
  j.set("cpu_seconds", cpu);
  return j;
}

int run_stability(const StabilityOptions& o) {
  const scene::Scene s = o.scene.read();
  const Study st = study_of(s, o.modes, o.step);
  const std::filesystem::path png = o.analysis.plot() ? plot_path(o) : std::filesystem::path();
  if (!st.planes.empty() && (!o.loci.empty() || !png.empty())) {
    throw InvalidArgument("flexb stability", o.loci.empty() ? "--plot" : "--loci",
                          o.loci.empty() ? png.string() : o.loci,
                          "a planar scene or a spatial one whose planes couple (the planes of "
                          "this scene are swept apart and their loci are not written)");
  }
  o.scene.refuse_as_output(o.loci, "--loci");
  o.scene.refuse_as_output(png.string(), "--plot");
  o.scene.refuse_as_output(o.richardson_csv, "--richardson-csv");
  if (st.spatial && (o.richardson || !o.richardson_csv.empty())) {
    throw InvalidArgument("flexb stability", "--richardson", "beam.model = \"spatial\"",
                          "a planar scene (the extrapolation over meshes is verified for the "
                          "planar beam and the pipe, R-STAB-15)");
  }
  const double cpu0 = cpu_seconds();
  // SIGINT/SIGTERM: the sweep stops at its next sample of U (Interrupted, exit 1); nothing is
  // written before the sweep ends.
  const StopSignals signals;
  const stab::FrozenFamily family = stoppable(st.family);
  const Outcome outcome = sweep_of(st);
  const stab::StabilityResult& r = outcome.r;
  const int samples = std::max(1, static_cast<int>(st.sweep.U_end * kStaticSamplesPerUnitU));
  const std::vector<double> statics =
      r.status == la::Status::success
          ? stab::static_critical_values(family, 0.0, st.sweep.U_end, samples, kTolerance)
          : std::vector<double>{};
  std::string failed;
  const bool richardson = (o.richardson || !o.richardson_csv.empty()) &&
                          r.status == la::Status::success;
  const Extrapolation x =
      richardson ? extrapolate(s, o.modes, o.step, r, failed) : Extrapolation{};
  throw_if_stopped("stability");
  const double cpu = cpu_seconds() - cpu0;

  std::vector<std::filesystem::path> written;
  if (!o.loci.empty()) {
    write_loci(r.loci, o.loci, 0);
    written.emplace_back(o.loci);
  }
  if (!png.empty() && draw_loci(s, st, r, png)) {
    written.push_back(png);
  }
  if (!o.richardson_csv.empty() && failed.empty()) {
    write_extrapolation(x, o.richardson_csv);
    written.emplace_back(o.richardson_csv);
  }
  const bool ok = r.status == la::Status::success && failed.empty();
  if (o.json) {
    out::Json j = result_json(s, st, outcome, statics, cpu);
    if (richardson && failed.empty()) {
      j.set("richardson", extrapolation_json(x));
    }
    std::cout << j.dump() << "\n";
  } else if (ok) {
    print_text(s, st, outcome, statics);
    if (richardson) {
      print_extrapolation(x);
    }
  }
  for (const std::filesystem::path& f : written) {
    print_written(f, o.json);
  }
  if (!ok) {
    std::cerr << "flexb stability: the sweep stopped: " << (failed.empty() ? r.message : failed)
              << "\n";
    return kAnalysisSaysNo;
  }
  return kSuccess;
}

}  // namespace

Registration register_stability(CLI::App& app) {
  return make_registration<StabilityOptions>(
      app, "stability",
      "Critical values of the frozen system along a sweep of the non-dimensional velocity U "
      "(divergence, coalescence, Hopf; Ch. 5); a spatial scene: option (a) of the spatial "
      "system with the frame's rotation at time.start held, each plane swept apart where the "
      "planes decouple (U of EI_z)",
      "flexb stability scenes/ch5-table5.1-n10.toml --json --loci loci.csv "
                    "--plot",
      [](CLI::App& cmd, StabilityOptions& opts) {
        add_scene_argument(cmd, opts.scene, "The scene file (TOML) with a [stability] table");
        cmd.add_flag("--json", opts.json,
                     "Print one JSON object: \"critical\" (label, U, type, eigenvalue, phase portrait "
                     "before and after) in ascending U, \"static_critical\", the sweep's settings");
        cmd.add_option("--loci", opts.loci,
                       "Write the tracked eigenvalue loci as CSV: U, then re_j, im_j for each "
                       "eigenvalue label j");
        cmd.add_option("--modes", opts.modes,
                       "Number of lowest modes whose branches are followed for real-axis coalescences "
                       "(0: every mode; default 3 for a beam as Figs. 5.1-5.3, 2 for a pipe); "
                       "divergences, Hopf crossings and imaginary-axis collisions are searched among "
                       "every eigenvalue whatever N")
            ->check(CLI::Range(0, 1000));
        cmd.add_option("--step", opts.step,
                       "Largest sweep step in U (halved where eigenvalue matching is ambiguous)")
            ->check(CLI::Range(1e-6, 10.0));
        cmd.add_flag("--richardson", opts.richardson,
                     "Also sweep the scene with 2 and 4 times its elements, match each critical value "
                     "by type and label and extrapolate it (Richardson, order 2 for a beam: the "
                     "order the critical values are verified to converge at; 4 for a pipe); prints "
                     "U on the three meshes, the observed order, the extrapolated value and its error "
                     "bar |R(2n,4n) - R(n,2n)| (JSON: \"richardson\"); a value found on some meshes "
                     "only is listed with the meshes that found it");
        cmd.add_option("--richardson-csv", opts.richardson_csv,
                       "Write the extrapolated values of --richardson as CSV (implies --richardson): "
                       "label, label_base, type, found_on, U_n, U_2n, U_4n, observed_order, "
                       "extrapolated, error");
        opts.analysis.add_to(
            cmd, "Draw the eigenvalue loci with each critical value marked: beside --loci (its name "
                  "with .png), else loci.png; --plot=FILE: into FILE");
      },
      run_stability);
}

}  // namespace flexb::cli
