// flexb accuracy SCENE --out DIR: the work–precision study (SRS GS1 "Show what accuracy costs
// in time"; SRS Sec. 3.4). Writes DIR/work-precision.csv, DIR/work-precision.json (the references,
// the mesh order, the equal-accuracy step ratio) and the plot DIR/work-precision.png (unless
// --no-plot; --plot=FILE puts it elsewhere). With --peers the study also runs SUNDIALS CVODE
// (BDF) and IDA on the same systems (src/peer_solvers) and prints flexb's CPU against theirs.
// A spatial scene (beam.model = "spatial", Ch. 6) is studied on its SpatialBeamSystem, measuring
// the tip's y and z: a run's error is the larger of the two, each reported in the CSV; a nested
// beam in a simply-supported envelope (Sec. 4.3) both free ends, tip_y and left_tip_y, alike.
#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "data_base/nested.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/spatial_system.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "flexb/command.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "output/output.hpp"
#include "peer_solvers/peer_solvers.hpp"
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"
#include "stability_analysis/families.hpp"
#include "work_precision/work_precision.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace flexb::cli {

namespace {

struct AccuracyOptions {
  SceneInput scene;
  std::string out;
  std::vector<int> elements{2, 4, 8, 16};
  std::vector<std::string> methods;
  double rho_infinity = 0.8;
  int tolerances = 6;
  int reference_steps = 4096;
  double min_cpu = 0.02;
  double time_scale = 0.0;
  bool no_plot = false;
  bool peers = false;
  AnalysisOptions analysis;
};

/// The scene's initial deflection on a model of any element count (Ẏ = 0): the static tip-load
/// shape scaled to initial.tip_deflection, or the first similarity mode S_1 of that model with
/// its largest nodal component 1 (as the verification catalogue scales it, Sec. 4.1.4).
wp::InitialShape initial_shape(const scene::Scene& s) {
  const double scale = s.initial.tip_deflection;
  const double t_start = s.derived.t_start;
  if (s.initial.shape == scene::InitialShape::similarity_1) {
    const double rho_A = s.beam->rho_A;
    const double EI = s.beam->EI;
    return [=](const db::Model& model) {
      const stab::SimilarityPair p = stab::first_similarity_pair(model.n_elements(), rho_A, EI);
      if (p.status != la::Status::success) {
        throw InvalidArgument("flexb accuracy", "initial.shape", "\"similarity-1\"",
                              "a model with a first similarity value U_1 below 2.4 pi");
      }
      return p.S;
    };
  }
  return [=](const db::Model& model) {
    return dyn::tip_load_shape(model, model.axial_state(t_start).L, scale);
  };
}

/// A spatial scene's system on the model of any element count (flexb run's spatial_run_of on
/// that mesh): the SpatialBeamSystem with EI_y and the rotation of scene::spatial_spec,
/// Y(t_start) the static tip-load shape with the tip at (initial.tip_deflection,
/// initial.tip_deflection_z) (Sec. 6.7.3), measuring the tip's y and z.
wp::SystemFactory spatial_system(const scene::Scene& s) {
  return [s](const db::Model& model) {
    scene::SpatialSpec sp = scene::spatial_spec(s, model);
    auto system =
        std::make_unique<dyn::SpatialBeamSystem>(model, std::move(sp.EI_y), sp.rotation);
    wp::MeshSystem m;
    m.initial = system->tip_load_shape(model.axial_state(s.derived.t_start).L,
                                       s.initial.tip_deflection, s.initial.tip_deflection_z);
    if (m.initial.size() != system->n_dofs()) {
      throw s.error("initial.tip_deflection", out::format_double(s.initial.tip_deflection),
                    "a model whose static stiffness in each plane is regular (the tip-load "
                    "shape of Sec. 6.7.3 is singular on " +
                        std::to_string(model.n_elements()) + " elements)");
    }
    for (const int c : {0, 1}) {
      m.measured.push_back(
          system->free_dof(dyn::SpatialBeamSystem::node_dof(model.tip_node(), c)));
    }
    m.system = std::move(system);
    return m;
  };
}

/// A nested beam in a simply-supported envelope (Sec. 4.3, Fig. 4.20) has two free ends: its
/// study measures both, tip_y and left_tip_y (flexb run's history columns), on the planar
/// BeamSystem from the scene's initial shape (both tips deflected, as flexb run starts it).
bool has_left_tip(const scene::Scene& s) {
  return db::free_ends(db::Model(scene::model_spec(s))).left.has_value();
}

wp::SystemFactory two_tip_system(const scene::Scene& s) {
  return [initial = initial_shape(s)](const db::Model& model) {
    auto system = std::make_unique<dyn::BeamSystem>(model);
    const db::Model& m = system->model();
    wp::MeshSystem ms;
    ms.initial = initial(m);
    const db::FreeEnds ends = db::free_ends(m);
    ms.measured.push_back(m.free_dof(m.node_dof(ends.right, 0)));
    if (ends.left) {
      ms.measured.push_back(m.free_dof(m.node_dof(*ends.left, 0)));
    }
    ms.system = std::move(system);
    return ms;
  };
}

/// The scene's pre-conditions of a study: a beam scene with [time], a free tip, a deflection.
void require_study_scene(const scene::Scene& s) {
  scene::require_beam_scene(s, "flexb accuracy", true);
  if (s.tip.support != scene::Support::free) {
    throw s.error("tip.support", scene::to_string(s.tip.support),
                  "\"free\" (the study measures the tip deflection)");
  }
  if (s.initial.shape == scene::InitialShape::tip_deflection && s.initial.tip_deflection == 0.0 &&
      s.initial.tip_deflection_z == 0.0) {
    throw s.error("initial.tip_deflection", "0",
                  "a non-zero initial deflection (a beam at rest stays at rest: no error to "
                  "measure)");
  }
}

wp::StudySpec study_spec(const scene::Scene& s, const AccuracyOptions& o) {
  require_study_scene(s);
  wp::StudySpec spec;
  spec.model = scene::model_spec(s);
  if (s.is_spatial()) {
    spec.system = spatial_system(s);
    spec.measured = {"tip_y", "tip_z"};
    spec.other_planes = {scene::out_of_plane_spec(s)};
  } else if (has_left_tip(s)) {
    spec.system = two_tip_system(s);
    spec.initial = initial_shape(s);
    spec.measured = {"tip_y", "left_tip_y"};
  } else {
    spec.initial = initial_shape(s);
  }
  spec.time_scale = o.time_scale;
  spec.t_start = s.time->start;
  spec.t_end = s.time->end;
  spec.elements = o.elements;
  if (!o.methods.empty()) {
    spec.methods.clear();
    for (const std::string& name : o.methods) {
      const auto m = wp::method_from_string(name);
      if (!m) {  // unreachable: --methods is checked at parse time
        throw InvalidArgument("flexb accuracy", "--methods", name, "a method name");
      }
      spec.methods.push_back(*m);
    }
  }
  if (o.peers) {
    for (const wp::Method m : wp::peer_methods()) {
      if (std::find(spec.methods.begin(), spec.methods.end(), m) == spec.methods.end()) {
        spec.methods.push_back(m);
      }
    }
  }
  spec.rho_infinity = o.rho_infinity;
  spec.initial_dt = s.time->dt;
  spec.jerk_critical = s.time->jerk_critical;
  spec.tolerances = o.tolerances;
  spec.reference_steps_per_period = o.reference_steps;
  spec.min_cpu_seconds = o.min_cpu;
  wp::check_spec(spec);
  return spec;
}

/// The peers against flexb at equal time error on n elements (wp::peer_ratios), per peer.
out::Json peers_json(const wp::StudyResult& r, const int elements) {
  out::Json j;
  j.set("library", peer::description()).set("elements", elements);
  for (const wp::Method p : wp::peer_methods()) {
    out::Json rows = out::Json::Array{};
    for (const wp::PeerRatio& q : wp::peer_ratios(r, elements, p)) {
      out::Json x;
      x.set("time_error_m", q.time_error).set("flexb_method", std::string(to_string(q.flexb.method)));
      x.set("flexb_cpu_s", q.flexb.cpu_seconds).set("peer_cpu_s", q.peer_cpu_seconds);
      x.set("flexb_over_peer", q.ratio);
      rows.push(std::move(x));
    }
    j.set(std::string(to_string(p)), std::move(rows));
  }
  return j;
}

/// The ratios flexb-best / peer CPU at each time error (a decade) both reach, on n elements.
void print_peers(const wp::StudyResult& r, const int elements) {
  std::cout << "peers (" << peer::description() << ") on " << elements
            << " elements: the cheapest flexb method's CPU / the peer's, at equal time error\n";
  for (const wp::Method p : wp::peer_methods()) {
    const std::vector<wp::PeerRatio> ratios = wp::peer_ratios(r, elements, p);
    if (ratios.empty()) {
      std::cout << "  " << to_string(p) << ": no time error reached by both\n";
    }
    for (const wp::PeerRatio& q : ratios) {
      std::cout << "  " << to_string(p) << " at " << out::format_double(q.time_error)
                << " m: " << to_string(q.flexb.method) << " "
                << out::format_double(std::round(q.flexb.cpu_seconds * 1e6) / 1e3) << " ms, "
                << to_string(p) << " "
                << out::format_double(std::round(q.peer_cpu_seconds * 1e6) / 1e3)
                << " ms: ratio " << out::format_double(std::round(q.ratio * 1000.0) / 1000.0)
                << "\n";
    }
  }
}

out::Json summary_json(const scene::Scene& s, const wp::StudySpec& spec,
                       const wp::StudyResult& r, const double ratio, const int ratio_elements) {
  out::Json j;
  j.set("scene", s.file).set("title", s.title).set("version", version());
  j.set("effects", out::Json::strings(s.effects.names()));
  j.set("status", r.reference_failed ? "reference failed: " + r.message : std::string("completed"));
  j.set("t_start", spec.t_start).set("t_end", spec.t_end);
  j.set("time_scale_s", r.time_scale).set("time_scale_given", spec.time_scale > 0.0);
  j.set("measured", out::Json::strings(r.measured));
  j.set("output_points", static_cast<std::int64_t>(r.grid.size()));
  j.set("rho_infinity", spec.rho_infinity);
  out::Json refs = out::Json::Array{};
  for (const wp::MeshReference& m : r.references) {
    out::Json x;
    x.set("elements", m.elements).set("dt", m.dt).set("steps", static_cast<std::int64_t>(m.steps));
    x.set("uncertainty_m", m.uncertainty).set("mesh_error_m", m.mesh_error);
    refs.push(std::move(x));
  }
  j.set("time_references", std::move(refs));
  j.set("mesh_reference", r.extrapolated ? "richardson" : "finest-mesh");
  j.set("mesh_order", r.mesh_order).set("mesh_order_estimated", r.mesh_order_estimated);
  out::Json eq;
  eq.set("elements", ratio_elements).set("jerk_critical", spec.jerk_critical);
  eq.set("error_over_jerk_steps", ratio);
  j.set("equal_accuracy_newmark_error_vs_jerk", std::move(eq));
  long failed = 0;
  for (const wp::Row& row : r.rows) {
    failed += row.status == integ::Status::completed ? 0 : 1;
  }
  if (std::find(spec.methods.begin(), spec.methods.end(), wp::Method::cvode_bdf) !=
      spec.methods.end()) {
    j.set("peers", peers_json(r, ratio_elements));
  }
  j.set("runs", static_cast<std::int64_t>(r.rows.size()));
  j.set("runs_not_completed", static_cast<std::int64_t>(failed));
  return j;
}

/// The study's summary on standard output: the runs, the mesh reference, the equal-accuracy
/// step ratio of the error rule against the jerk rule (NFR-INT-2).
void print_summary(const scene::Scene& s, const wp::StudySpec& spec, const wp::StudyResult& r,
                   const std::filesystem::path& dir, const double ratio,
                   const int ratio_elements) {
  std::cout << "work-precision study of " << s.file << ": " << r.rows.size() << " runs in "
            << (dir / "work-precision.csv").string() << "\n";
  std::cout << "mesh reference: "
            << (r.extrapolated ? "Richardson in the element count, p = " +
                                     out::format_double(r.mesh_order) +
                                     (r.mesh_order_estimated ? " (observed)" : " (given)")
                               : std::string("the finest mesh (no extrapolation)"))
            << "\n";
  if (std::isfinite(ratio)) {
    std::cout << "at the time error of newmark-jerk (J_cr = " << out::format_double(spec.jerk_critical)
              << ", " << ratio_elements << " elements) newmark-error needs "
              << out::format_double(std::round(ratio * 1000.0) / 1000.0) << " x its steps\n";
  }
}

int run_accuracy(const AccuracyOptions& o) {
  const scene::Scene s = o.scene.read();
  const std::filesystem::path dir(o.out);
  const std::filesystem::path png = o.analysis.plot_target(dir, "work-precision.png");
  if (!o.no_plot) {
    o.scene.refuse_as_output(png.string(), "--plot");
  }
  if (o.peers && !peer::available()) {
    std::cerr << "flexb accuracy: --peers: " << peer::description() << "\n";
    return kBadInput;
  }
  const wp::StudySpec spec = study_spec(s, o);
  out::Progress progress(o.analysis.progress(), std::cerr);
  // SIGINT/SIGTERM: the study stops before its next run (Interrupted, exit 1); nothing is
  // written before the study ends.
  const StopSignals signals;
  const wp::StudyResult r = wp::run_study(spec, [&](const wp::StudyProgress& p) {
    throw_if_stopped("accuracy");
    progress.update(std::string("accuracy: ") + (p.reference ? "time reference " : "run ") +
                    std::to_string(p.index + 1) + " of " + std::to_string(p.total) + ": " +
                    std::string(p.what));
  });
  progress.finish();
  throw_if_stopped("accuracy");

  // The equal-accuracy step ratio (NFR-INT-2) on the scene's mesh, else the finest.
  int ratio_elements = spec.elements.back();
  for (const int n : spec.elements) {
    ratio_elements = n == s.beam->elements ? n : ratio_elements;
  }
  const double ratio = wp::equal_accuracy_step_ratio(r, ratio_elements, wp::Method::newmark_error,
                                                     wp::Method::newmark_jerk, spec.jerk_critical);
  {
    out::AtomicFile csv(dir / "work-precision.csv");
    wp::write_csv(r, csv.stream());
    csv.commit();
  }
  out::write_file_atomically(dir / "work-precision.json",
                             summary_json(s, spec, r, ratio, ratio_elements).dump() + "\n");
  if (r.reference_failed) {
    std::cerr << "flexb accuracy: " << r.message << "\n";
    return kAnalysisSaysNo;
  }
  long failed = 0;
  for (const wp::Row& row : r.rows) {
    failed += row.status == integ::Status::completed ? 0 : 1;
  }
  print_summary(s, spec, r, dir, ratio, ratio_elements);
  if (o.peers) {
    print_peers(r, ratio_elements);
  }
  print_written(dir / "work-precision.csv");
  print_written(dir / "work-precision.json");
  if (!o.no_plot) {
    out::PlotLabels labels;
    labels.title = plot_title(s);
    const out::PlotResult p =
        out::plot(out::PlotKind::work_precision, dir / "work-precision.csv", png, labels);
    if (p.ok) {
      print_written(png);
    } else {
      std::cerr << "flexb accuracy: no plot (" << p.message << ")\n";
    }
  }
  if (failed > 0) {
    std::cerr << "flexb accuracy: " << failed << " run(s) did not complete (see the status column)\n";
    return kAnalysisSaysNo;
  }
  return kSuccess;
}

}  // namespace

Registration register_accuracy(CLI::App& app) {
  return make_registration<AccuracyOptions>(
      app, "accuracy",
      "Work-precision study: error against CPU time for each integrator and step control, "
      "tolerance and element count, with the time and mesh errors separated (the tip "
      "deflection; of a spatial scene tip y and z, the error the larger of the two)",
      "flexb accuracy scenes/ch4-yuh-young-tc1.toml --out accuracy-tc1",
      [](CLI::App& cmd, AccuracyOptions& opts) {
        add_scene_argument(cmd, opts.scene);
        cmd.add_option("--out", opts.out, "Directory for work-precision.csv, .json and .png")
            ->required()
            ->check(non_empty_path());
        cmd.add_option("--elements", opts.elements, "Element counts, ascending (default 2,4,8,16)")
            ->delimiter(',')
            ->check(CLI::Range(1, scene::kMaxElements));
        cmd.add_option("--methods", opts.methods,
                       "Methods (default all): newmark-constant, newmark-jerk, newmark-error, "
                       "galpha-constant, galpha-error, radau-constant, radau-error; and auto "
                       "(not in the default: time.method = \"auto\", its tolerances the tip-error "
                       "targets 1e-4, 1e-5, ... m)")
            ->delimiter(',')
            ->check(CLI::IsMember({"newmark-constant", "newmark-jerk", "newmark-error",
                                   "galpha-constant", "galpha-error", "radau-constant",
                                   "radau-error", "auto"}));
        cmd.add_option("--rho-inf", opts.rho_infinity, "rho_infinity of generalised-alpha (default 0.8)")
            ->check(CLI::Range(0.0, 1.0));
        cmd.add_option("--tolerances", opts.tolerances, "Tolerances per method (default 6, >= 5; the peers of --peers run 2 more, two "
                       "decades tighter: 1e-3 ... 1e-10 by default)")
            ->check(CLI::Range(5, 30));
        cmd.add_option("--reference-steps", opts.reference_steps,
                       "Steps of the finest time reference per time scale min(T_1, L/|dL/dt|) (default 4096, >= 64)")
            ->check(CLI::Range(64, 1 << 20));
        cmd.add_option("--min-cpu", opts.min_cpu,
                       "Repeat each run until it has taken this much CPU time, s (default 0.02)")
            ->check(CLI::Range(0.0, 60.0));
        cmd.add_option("--time-scale", opts.time_scale,
                       "The time scale T the constant steps (T/16, T/32, ...) and the time references "
                       "are built on, s (default: computed, min(T_1, L/|dL/dt|) over the run; give "
                       "one to compare two scenes' studies on the same steps)")
            ->check(CLI::PositiveNumber);
        cmd.add_flag("--no-plot", opts.no_plot, "Do not draw work-precision.png");
        cmd.add_flag("--peers", opts.peers,
                     "Also run the peer solvers SUNDIALS CVODE (BDF) and IDA on the same systems "
                     "(methods cvode-bdf, ida) and print the cheapest flexb method's CPU over theirs "
                     "at each time error reached (needs a build with libsundials-dev; exit 2 without). "
                     "Their relative tolerances run two decades beyond flexb's; to reach 1e-9 m on "
                     "test case 1 add --tolerances 7 --reference-steps 8192 (the reference's "
                     "uncertainty, time_references[].uncertainty_m in the JSON, then about 2e-11 m)");
        opts.analysis.add_to(
            cmd, "The plot (drawn unless --no-plot) into FILE, relative to --out unless absolute "
                  "(default work-precision.png)");
      },
      run_accuracy);
}

}  // namespace flexb::cli
