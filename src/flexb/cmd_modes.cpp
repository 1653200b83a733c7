// flexb modes SCENE [--json] [--length L [--shapes FILE] | --sweep-length N [--csv FILE]]
// [--modes K]: natural frequencies of the stationary beam at L = L(t_start), at a given L, or
// along L(t) over the scene's time span, with the scene's supports, tip mass and damping
// (Sec. 4.1, 5.2; SRS Sec. 3.4); at one length also the modes' shapes at the nodes (JSON
// "shapes", CSV --shapes). Warnings (standard error, exit status 0): overdamped modes, modes the
// mesh does not resolve.
// A spatial scene (beam.model = "spatial", Ch. 6): the frozen modes of the spatial system at
// the instant (stab::frozen_modes: the first-order problem of M, C_eq, K_eq with the frame's ω and
// ω̇ of that instant held), each labelled by its plane when the planes decouple.
#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/mode_shapes.hpp"
#include "flexb/analyses.hpp"
#include "flexb/command.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "output/output.hpp"
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"
#include "stability_analysis/frozen_modes.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace flexb::cli {

ModalTable modal_table(const scene::Scene& s, const db::Model& model, const double L) {
  ModalTable t;
  const dyn::ModalResult modal = dyn::natural_frequencies(model, L);
  if (modal.status != la::Status::success) {
    return t;
  }
  t.ok = true;
  const auto n = static_cast<std::size_t>(modal.omega.size());
  t.omega.resize(n);
  t.hz.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    t.omega[i] = modal.omega(static_cast<la::Index>(i));
    t.hz[i] = t.omega[i] / (2.0 * std::numbers::pi);
  }
  // Damping ratio of mode i: ξ_i = φ_iᵀ C_p φ_i / (2 ω_i) with M-orthonormal φ_i (exact for the
  // proportional C_p = α_c M + β_c K, whose modes are those of M, K).
  if (s.effects.has(scene::Effect::physical_damping)) {
    const dyn::BeamSystem system(model);
    dyn::SystemParts parts;
    (void)system.assemble_parts(db::AxialState{L, 0.0, 0.0}, true, parts);
    t.xi.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = static_cast<la::Index>(i);
      t.xi[i] = modal.modes.col(c).dot(parts.C_p * modal.modes.col(c)) / (2.0 * t.omega[i]);
    }
  }
  return t;
}

std::string modal_table_text(const ModalTable& t, const std::string& prefix) {
  const bool damped = !t.xi.empty();
  std::string out = prefix + (damped ? "mode   omega [rad/s]        f [Hz]     damping ratio\n"
                                     : "mode   omega [rad/s]        f [Hz]\n");
  for (std::size_t i = 0; i < t.omega.size(); ++i) {
    std::array<char, 96> line{};
    if (damped) {
      (void)std::snprintf(line.data(), line.size(), "%4zu  %14.8g  %14.8g  %14.6g\n", i + 1,
                          t.omega[i], t.hz[i], t.xi[i]);
    } else {
      (void)std::snprintf(line.data(), line.size(), "%4zu  %14.8g  %14.8g\n", i + 1,
                          t.omega[i], t.hz[i]);
    }
    out += prefix;
    out += line.data();
  }
  if (damped) {
    out += prefix;
    out += kRayleighNote;
    out += "\n";
  }
  return out;
}

namespace {

constexpr const char* kModesWhere = "flexb modes";

struct ModesOptions {
  SceneInput scene;
  bool json = false;
  bool quiet = false;      // accepted as every analysis command accepts it (no progress line)
  std::string length;      // --length L [m], read by length_of
  const CLI::Option* length_option = nullptr;  // given or not: L(t_start) when not
  int sweep = 0;           // --sweep-length N: N instants from time.start to time.end; 0: none
  std::string csv;         // --csv FILE: the sweep as CSV
  std::string shapes;      // --shapes FILE: the mode shapes at one length as CSV
  int modes = 0;           // --modes K: the K lowest modes; 0: every mode of the model
};

/// The value of --length: a finite number > 0 (m), within the protruding lengths the model
/// allows (a simply-supported envelope's left part, L_B − L − L_E, must stay > 0; Eq. 4.12).
double length_of(const scene::Scene& s, const std::string& text) {
  double L = 0.0;
  const char* const end = text.data() + text.size();
  const auto [at, ec] = std::from_chars(text.data(), end, L);
  if (ec != std::errc() || at != end || !std::isfinite(L) || L <= 0.0) {
    throw InvalidArgument(kModesWhere, "--length", text,
                          "the protruding length L > 0 m (a finite number, e.g. 0.5)");
  }
  if (s.envelope && s.beam->length > 0.0 && !(L < s.beam->length - s.envelope->length)) {
    throw InvalidArgument(kModesWhere, "--length", text,
                          "a protruding length 0 < L < beam.length - envelope.length = " +
                              out::format_double(s.beam->length - s.envelope->length) +
                              " m (the left part's length L_B - L - L_E must stay > 0)");
  }
  return L;
}

/// The table of the K lowest modes (all of them when K is 0 or more than the model has).
ModalTable lowest(ModalTable t, const int modes) {
  const auto k = static_cast<std::size_t>(modes);
  if (modes > 0 && k < t.omega.size()) {
    t.omega.resize(k);
    t.hz.resize(k);
    if (!t.xi.empty()) {
      t.xi.resize(k);
    }
  }
  return t;
}

/// The mode numbers (1-based, ascending) as ranges: "3", "6-20", "1, 9-20".
std::string mode_list(const std::vector<std::size_t>& modes) {
  std::string text;
  for (std::size_t i = 0; i < modes.size();) {
    std::size_t j = i;
    while (j + 1 < modes.size() && modes[j + 1] == modes[j] + 1) {
      ++j;
    }
    text += (text.empty() ? "" : ", ") + std::to_string(modes[i]);
    if (j > i) {
      text += "-" + std::to_string(modes[j]);
    }
    i = j + 1;
  }
  return text;
}

/// Warnings on standard error (the exit status stays 0): modes above what the mesh resolves,
/// and overdamped modes (ξ > 1 at some length of the tables).
///
/// Resolution: the cubic Hermite element's frequencies converge from above as O(h⁴), and the
/// error of mode i grows steeply with i/n. Measured against the Euler–Bernoulli cantilever
/// (cos βL cosh βL = −1) at n = 4, 10, 20 elements: mode i = n/2 is 0.12 %, 0.25 %, 0.32 % high,
/// the error passes 1 % near i = 0.7 n and the last modes are 20-60 % high. So a mode
/// i > max(1, n/2) is flagged as not resolved, n the model's elements (docs/outputs.md).
void warn(const std::vector<ModalTable>& tables, const int elements) {
  const std::size_t count = tables.front().omega.size();
  const auto resolved = static_cast<std::size_t>(std::max(1, elements / 2));
  if (count > resolved) {
    std::vector<std::size_t> above;
    for (std::size_t i = resolved + 1; i <= count; ++i) {
      above.push_back(i);
    }
    std::cerr << "flexb modes: warning: " << (above.size() == 1 ? "mode " : "modes ")
              << mode_list(above) << (above.size() == 1 ? " is" : " are") << " above what the mesh of " << elements << " elements resolves (mode i > n/2 = "
              << resolved << ": the cubic Hermite element's frequencies are within about 0.3 % "
              << "up to i = n/2, past 1 % from about 0.7 n); use more elements (beam.elements) or --modes "
              << resolved << "\n";
  }
  std::vector<std::size_t> overdamped;
  double xi_max = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    double xi = 0.0;
    for (const ModalTable& t : tables) {
      xi = t.xi.empty() ? xi : std::max(xi, t.xi[i]);
    }
    if (xi > 1.0) {
      overdamped.push_back(i + 1);
      xi_max = std::max(xi_max, xi);
    }
  }
  if (!overdamped.empty()) {
    std::cerr << "flexb modes: warning: " << (overdamped.size() == 1 ? "mode " : "modes ")
              << mode_list(overdamped) << (overdamped.size() == 1 ? " is" : " are") << " overdamped (damping ratio > 1, up to " << out::format_double(xi_max)
              << "): no free oscillation; omega is the undamped frequency\n";
  }
}

/// The modal table at L, or nullopt after the message when the eigen-solve fails.
std::optional<ModalTable> table_at(const scene::Scene& s, const db::Model& model, const double L,
                                   const int modes) {
  const ModalTable t = modal_table(s, model, L);
  if (!t.ok) {
    std::cerr << "flexb modes: the eigen-solve of K phi = omega^2 M phi failed at L = "
              << out::format_double(L)
              << " m (M not positive definite or a negative eigenvalue)\n";
    return std::nullopt;
  }
  return lowest(t, modes);
}

out::Json scene_json(const scene::Scene& s, const db::Model& model) {
  out::Json j;
  j.set("scene", s.file).set("elements", s.beam->elements);
  j.set("dofs", static_cast<int>(model.n_dofs()));  // free DOFs: 16 / 24 nested (Secs. 5.2.3, 4.3)
  j.set("effects", out::Json::strings(s.effects.names()));
  return j;
}

void set_table(out::Json& j, const ModalTable& t) {
  j.set("frequencies_rad_s", out::Json::numbers(t.omega));
  j.set("frequencies_hz", out::Json::numbers(t.hz));
  if (!t.xi.empty()) {
    j.set("damping_ratios", out::Json::numbers(t.xi));
  }
}

/// What "normalisation" says of the shapes (dyn::mode_shapes; docs/outputs.md).
constexpr const char* kShapesNormalisation = "max_abs_y";

/// The shapes of the table's modes at L (the eigen-solve behind t succeeded at L).
dyn::ModeShapes shapes_at(const db::Model& model, const double L, const ModalTable& t) {
  return dyn::mode_shapes(model, L, dyn::natural_frequencies(model, L),
                          static_cast<int>(t.omega.size()));
}

/// "shapes": the normalisation and, per beam, its nodes, X_m and y, slope_per_m per mode.
out::Json shapes_json(const dyn::ModeShapes& shapes) {
  out::Json beams{out::Json::Array{}};
  for (const dyn::BeamShape& b : shapes.beams) {
    out::Json y{out::Json::Array{}};
    out::Json slope{out::Json::Array{}};
    for (std::size_t k = 0; k < b.y.size(); ++k) {
      y.push(out::Json::numbers(b.y[k]));
      slope.push(out::Json::numbers(b.slope[k]));
    }
    const std::vector<double> nodes(b.nodes.begin(), b.nodes.end());
    out::Json beam;
    beam.set("name", b.name).set("nodes", out::Json::numbers(nodes));
    beam.set("X_m", out::Json::numbers(b.X)).set("y", std::move(y));
    beam.set("slope_per_m", std::move(slope));
    beams.push(std::move(beam));
  }
  out::Json j;
  j.set("normalisation", kShapesNormalisation).set("beams", std::move(beams));
  return j;
}

/// The CSV of --shapes: one row per mode, beam and node (mode, omega_rad_s, beam, node, X_m,
/// y, slope_per_m), modes ascending, each beam's nodes left to right.
void write_shapes_csv(const dyn::ModeShapes& shapes, const ModalTable& t,
                      const std::string& path) {
  out::AtomicFile file(path);
  out::CsvWriter csv(file.stream(),
                     {"mode", "omega_rad_s", "beam", "node", "X_m", "y", "slope_per_m"});
  for (std::size_t k = 0; k < t.omega.size(); ++k) {
    for (const dyn::BeamShape& b : shapes.beams) {
      for (std::size_t i = 0; i < b.nodes.size(); ++i) {
        csv.row({static_cast<int>(k + 1), t.omega[k], std::string_view(b.name), b.nodes[i],
                 b.X[i], b.y[k][i], b.slope[k][i]});
      }
    }
  }
  file.commit();
}

int run_at_length(const scene::Scene& s, const db::Model& model, const ModesOptions& o) {
  const bool given = o.length_option != nullptr && o.length_option->count() > 0;
  const double L = given ? length_of(s, o.length) : s.derived.L;
  o.scene.refuse_as_output(o.shapes, "--shapes");
  const std::optional<ModalTable> t = table_at(s, model, L, o.modes);
  if (!t) {
    return kAnalysisSaysNo;
  }
  warn({*t}, model.n_elements());
  const std::optional<dyn::ModeShapes> shapes =
      o.json || !o.shapes.empty() ? std::optional(shapes_at(model, L, *t)) : std::nullopt;
  if (!o.shapes.empty()) {
    write_shapes_csv(*shapes, *t, o.shapes);
  }
  if (o.json) {
    out::Json j = scene_json(s, model);
    j.set("L", L).set("L_from", given ? "--length" : "L(t_start)");
    set_table(j, *t);
    j.set("shapes", shapes_json(*shapes));
    (void)print_result(j.dump());
  } else {
    std::cout << "Natural frequencies of " << s.file << " at L = " << out::format_double(L)
              << " m (" << (given ? "--length" : "L(t_start)") << ", " << s.beam->elements
              << " elements, stationary):\n";
    std::cout << modal_table_text(*t, "");
  }
  if (!o.shapes.empty()) {  // after the command's own text (R-CLI-17)
    print_written(o.shapes, o.json);
  }
  return kSuccess;
}

/// One instant of the sweep: t [s], L(t) [m] and the modal table at L(t).
struct SweepRow {
  double t = 0.0;
  double L = 0.0;
  ModalTable table;
};

/// The CSV of the sweep: t_s, L_m, then omega_k_rad_s, f_k_hz (and xi_k with damping) per mode.
void write_sweep_csv(const std::vector<SweepRow>& rows, const std::string& path) {
  const ModalTable& first = rows.front().table;
  std::vector<std::string> header{"t_s", "L_m"};
  for (std::size_t k = 1; k <= first.omega.size(); ++k) {
    header.push_back("omega_" + std::to_string(k) + "_rad_s");
    header.push_back("f_" + std::to_string(k) + "_hz");
    if (!first.xi.empty()) {
      header.push_back("xi_" + std::to_string(k));
    }
  }
  out::AtomicFile file(path);
  out::CsvWriter csv(file.stream(), header);
  for (const SweepRow& r : rows) {
    std::vector<out::CsvCell> cells{r.t, r.L};
    for (std::size_t k = 0; k < r.table.omega.size(); ++k) {
      cells.emplace_back(r.table.omega[k]);
      cells.emplace_back(r.table.hz[k]);
      if (!r.table.xi.empty()) {
        cells.emplace_back(r.table.xi[k]);
      }
    }
    csv.row(cells);
  }
  file.commit();
}

/// One row of a sweep's text table: t [s], L [m], ω_k [rad/s] and (spatial) each mode's plane.
struct SweepText {
  double t = 0.0;
  double L = 0.0;
  std::vector<double> omega;
  std::vector<std::string> planes;  // empty: no plane column (the planar beam)
};

/// The table of a sweep: the header t, L, omega_k [rad/s] (and plane) per mode, then the rows.
void print_sweep_rows(const std::vector<SweepText>& rows) {
  const bool planes = !rows.front().planes.empty();
  std::string header = "         t [s]          L [m]";
  for (std::size_t k = 1; k <= rows.front().omega.size(); ++k) {
    std::array<char, 40> cell{};
    const std::string name = "omega_" + std::to_string(k) + " [rad/s]";
    (void)std::snprintf(cell.data(), cell.size(), "  %18s", name.c_str());
    header += cell.data();
    header += planes ? " plane  " : "";
  }
  std::cout << header << "\n";
  for (const SweepText& r : rows) {
    std::array<char, 64> lead{};
    (void)std::snprintf(lead.data(), lead.size(), "%14.8g %14.8g", r.t, r.L);
    std::cout << lead.data();
    for (std::size_t k = 0; k < r.omega.size(); ++k) {
      std::array<char, 40> cell{};
      (void)std::snprintf(cell.data(), cell.size(), "  %18.10g", r.omega[k]);
      std::cout << cell.data();
      if (planes) {
        std::cout << ' ' << r.planes[k] << std::string(7 - std::min<std::size_t>(7, r.planes[k].size()), ' ');
      }
    }
    std::cout << "\n";
  }
}

void print_sweep_text(const scene::Scene& s, const std::vector<SweepRow>& rows) {
  std::cout << "Natural frequencies of " << s.file << " along L(t), " << rows.size()
            << " instants from time.start to time.end (" << s.beam->elements
            << " elements, stationary at each L; f_k = omega_k/(2 pi) Hz):\n";
  std::vector<SweepText> text;
  text.reserve(rows.size());
  for (const SweepRow& r : rows) {
    text.push_back({r.t, r.L, r.table.omega, {}});
  }
  print_sweep_rows(text);
}

/// The N instants of --sweep-length, t_i = start + i (end − start)/(N − 1) (the last one time.end
/// exactly), after its pre-conditions: a [time] table, --csv not the scene.
std::vector<double> sweep_instants(const scene::Scene& s, const ModesOptions& o) {
  if (!s.time) {
    throw InvalidArgument(kModesWhere, "--sweep-length", std::to_string(o.sweep),
                          "a scene with a [time] table (the sweep runs from time.start to "
                          "time.end)");
  }
  o.scene.refuse_as_output(o.csv, "--csv");
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(o.sweep));
  for (int i = 0; i < o.sweep; ++i) {
    t.push_back(i + 1 == o.sweep ? s.time->end
                                 : s.time->start + (s.time->end - s.time->start) * i /
                                                       static_cast<double>(o.sweep - 1));
  }
  return t;
}

int run_length_sweep(const scene::Scene& s, const db::Model& model, const ModesOptions& o) {
  std::vector<SweepRow> rows;
  std::vector<ModalTable> tables;
  for (const double t : sweep_instants(s, o)) {
    const double L = model.axial_state(t).L;
    const std::optional<ModalTable> table = table_at(s, model, L, o.modes);
    if (!table) {
      std::cerr << "flexb modes: the sweep stopped at t = " << out::format_double(t) << " s\n";
      return kAnalysisSaysNo;
    }
    rows.push_back({t, L, *table});
    tables.push_back(*table);
  }
  warn(tables, model.n_elements());
  if (!o.csv.empty()) {
    write_sweep_csv(rows, o.csv);
  }
  const auto written = [&] {  // after the command's own text (R-CLI-17)
    if (!o.csv.empty()) {
      print_written(o.csv, o.json);
    }
  };
  if (o.json) {
    out::Json j = scene_json(s, model);
    out::Json sweep{out::Json::Array{}};
    for (const SweepRow& r : rows) {
      out::Json row;
      row.set("t", r.t).set("L", r.L);
      set_table(row, r.table);
      sweep.push(std::move(row));
    }
    j.set("sweep", std::move(sweep));
    (void)print_result(j.dump());
    written();
    return kSuccess;
  }
  print_sweep_text(s, rows);
  written();
  return kSuccess;
}


// --- The spatial beam (beam.model = "spatial", Ch. 6) ---------------------------------------

/// One frozen instant of a spatial scene: t [s], L [m], the frame's motion held and the modes.
struct SpatialInstant {
  double t = 0.0;
  double L = 0.0;
  elem::RigidBodyMotion motion;
  stab::FrozenModes modes;
};

/// The spatial system of a scene and its frame's rotation (scene::spatial_spec).
struct SpatialModel {
  dyn::SpatialBeamSystem system;
  std::optional<frames::AngleProfiles> rotation;
  stab::PlaneDofs planes;
};

SpatialModel spatial_model_of(const scene::Scene& s) {
  const db::Model model(scene::model_spec(s));
  scene::SpatialSpec spec = scene::spatial_spec(s, model);
  dyn::SpatialBeamSystem system(model, std::move(spec.EI_y), spec.rotation);
  stab::PlaneDofs planes = stab::plane_dofs(system);
  return {std::move(system), spec.rotation, std::move(planes)};
}

/// The modes at L with the frame frozen at t (stationary: L̇ = L̈ = 0, as the planar modes), the
/// K lowest when modes > 0. status numerical_issue when a plane's damping could not be formed.
SpatialInstant spatial_instant(const SpatialModel& m, const double t, const double L,
                               const int modes) {
  SpatialInstant in{t, L, m.rotation ? stab::frozen_motion(*m.rotation, t) : elem::RigidBodyMotion{},
                    {}};
  dyn::SystemMatrices matrices;
  if (!m.system.assemble(db::AxialState{L, 0.0, 0.0}, in.motion, matrices).formed()) {
    return in;
  }
  in.modes = stab::frozen_modes(matrices, m.planes);
  const auto k = static_cast<std::size_t>(modes);
  if (modes > 0 && k < in.modes.modes.size()) {
    in.modes.modes.resize(k);
  }
  return in;
}

bool spatial_failed(const SpatialInstant& in) {
  if (in.modes.status == la::Status::success) {
    return false;
  }
  std::cerr << "flexb modes: the eigen-solve of the frozen spatial system failed at t = "
            << out::format_double(in.t) << " s, L = " << out::format_double(in.L)
            << " m (M singular, the damping's eigen-solve or the eigen-solver failed)\n";
  return true;
}

/// Warnings (standard error): modes above what the mesh resolves (each plane about n/2 of its
/// modes, so 2·max(1, n/2) of the list), and real eigenvalues (no oscillation).
void warn_spatial(const std::vector<SpatialInstant>& rows, const int elements) {
  const std::size_t count = rows.front().modes.modes.size();
  const auto resolved = static_cast<std::size_t>(2 * std::max(1, elements / 2));
  if (count > resolved) {
    std::cerr << "flexb modes: warning: modes " << resolved + 1 << "-" << count
              << " are above what the mesh of " << elements
              << " elements resolves (each plane about n/2 of its modes, 2 n/2 = " << resolved
              << " of the list); use more elements (beam.elements) or --modes " << resolved
              << "\n";
  }
  std::size_t real = 0;
  for (const SpatialInstant& r : rows) {
    real = std::max(real, r.modes.real_eigenvalues.size());
  }
  if (real > 0) {
    std::cerr << "flexb modes: warning: up to " << real
              << " real eigenvalues (no oscillation: overdamped modes, or a divergence in the "
                 "rotating frame where positive) are listed apart as real_eigenvalues, not as "
                 "modes\n";
  }
}

std::vector<double> spatial_column(const SpatialInstant& in, const int what) {
  std::vector<double> v;
  for (const stab::FrozenMode& m : in.modes.modes) {
    v.push_back(what == 0 ? m.omega : what == 1 ? m.omega / (2.0 * std::numbers::pi) : m.xi);
  }
  return v;
}

std::vector<std::string> spatial_planes(const SpatialInstant& in) {
  std::vector<std::string> v;
  for (const stab::FrozenMode& m : in.modes.modes) {
    v.emplace_back(stab::to_string(m.plane));
  }
  return v;
}

/// The JSON of one instant: t, L, the frame's ω, ω̇, decoupled, the frequencies, planes, damping
/// ratios (with physical damping) and the real eigenvalues.
void set_spatial(out::Json& j, const SpatialInstant& in, const bool damped) {
  j.set("t", in.t).set("L", in.L);
  j.set("omega_frame_rad_s", out::Json::numbers(in.motion.omega));
  j.set("omega_dot_frame_rad_s2", out::Json::numbers(in.motion.omega_dot));
  j.set("decoupled", in.modes.decoupled);
  j.set("frequencies_rad_s", out::Json::numbers(spatial_column(in, 0)));
  j.set("frequencies_hz", out::Json::numbers(spatial_column(in, 1)));
  j.set("planes", out::Json::strings(spatial_planes(in)));
  if (damped) {
    j.set("damping_ratios", out::Json::numbers(spatial_column(in, 2)));
  }
  j.set("real_eigenvalues", out::Json::numbers(in.modes.real_eigenvalues));
}

std::string spatial_table_text(const SpatialInstant& in, const bool damped) {
  std::string text = damped ? "mode   omega [rad/s]        f [Hz]  plane     damping ratio\n"
                            : "mode   omega [rad/s]        f [Hz]  plane\n";
  for (std::size_t i = 0; i < in.modes.modes.size(); ++i) {
    const stab::FrozenMode& m = in.modes.modes[i];
    std::array<char, 112> line{};
    (void)std::snprintf(line.data(), line.size(), damped ? "%4zu  %14.8g  %14.8g  %-7s  %14.6g\n"
                                                         : "%4zu  %14.8g  %14.8g  %-7s\n",
                        i + 1, m.omega, m.omega / (2.0 * std::numbers::pi),
                        stab::to_string(m.plane), m.xi);
    text += line.data();
  }
  const std::vector<double>& real = in.modes.real_eigenvalues;
  if (!real.empty()) {
    text += std::to_string(real.size()) + " real eigenvalues (no oscillation) from " +
            out::format_double(real.front()) + " to " + out::format_double(real.back()) +
            " 1/s (--json lists them)\n";
  }
  return text;
}

std::string frame_text(const elem::RigidBodyMotion& m) {
  return "omega = (" + out::format_double(m.omega[0]) + ", " + out::format_double(m.omega[1]) +
         ", " + out::format_double(m.omega[2]) + ") rad/s, omega_dot = (" +
         out::format_double(m.omega_dot[0]) + ", " + out::format_double(m.omega_dot[1]) + ", " +
         out::format_double(m.omega_dot[2]) + ") rad/s^2";
}

double start_of(const scene::Scene& s) { return s.time ? s.time->start : 0.0; }

int run_spatial_at_length(const scene::Scene& s, const SpatialModel& m, const ModesOptions& o) {
  if (!o.shapes.empty()) {
    throw InvalidArgument(kModesWhere, "--shapes", o.shapes,
                          "a planar scene (the shapes of a spatial scene's modes are not written)");
  }
  const bool given = o.length_option != nullptr && o.length_option->count() > 0;
  const double L = given ? length_of(s, o.length) : s.derived.L;
  const SpatialInstant in = spatial_instant(m, start_of(s), L, o.modes);
  if (spatial_failed(in)) {
    return kAnalysisSaysNo;
  }
  warn_spatial({in}, m.system.model().n_elements());
  const bool damped = s.effects.has(scene::Effect::physical_damping);
  if (o.json) {
    out::Json j;
    j.set("scene", s.file).set("model", "spatial").set("elements", s.beam->elements);
    j.set("dofs", static_cast<int>(m.system.n_dofs()));
    j.set("effects", out::Json::strings(s.effects.names()));
    j.set("L_from", given ? "--length" : "L(t_start)");
    set_spatial(j, in, damped);
    (void)print_result(j.dump());
    return kSuccess;
  }
  std::cout << "Frozen frequencies of " << s.file << " (spatial, " << m.system.n_dofs()
            << " DOFs, " << s.beam->elements << " elements) at L = " << out::format_double(L)
            << " m (" << (given ? "--length" : "L(t_start)") << "), the frame frozen at t = "
            << out::format_double(in.t) << " s: " << frame_text(in.motion) << "; planes "
            << (in.modes.decoupled ? "decoupled" : "coupled") << ":\n";
  std::cout << spatial_table_text(in, damped);
  return kSuccess;
}

void write_spatial_csv(const std::vector<SpatialInstant>& rows, const bool damped,
                       const std::string& path) {
  std::vector<std::string> header{"t_s", "L_m"};
  for (std::size_t k = 1; k <= rows.front().modes.modes.size(); ++k) {
    for (const char* c : {"omega_", "f_", "plane_", "xi_"}) {
      if (std::string(c) != "xi_" || damped) {
        header.push_back(c + std::to_string(k) +
                         (std::string(c) == "omega_" ? "_rad_s" : std::string(c) == "f_" ? "_hz" : ""));
      }
    }
  }
  out::AtomicFile file(path);
  out::CsvWriter csv(file.stream(), header);
  for (const SpatialInstant& r : rows) {
    std::vector<out::CsvCell> cells{r.t, r.L};
    for (const stab::FrozenMode& m : r.modes.modes) {
      cells.emplace_back(m.omega);
      cells.emplace_back(m.omega / (2.0 * std::numbers::pi));
      cells.emplace_back(std::string_view(stab::to_string(m.plane)));
      if (damped) {
        cells.emplace_back(m.xi);
      }
    }
    csv.row(cells);
  }
  file.commit();
}

void print_spatial_sweep(const scene::Scene& s, const std::vector<SpatialInstant>& rows) {
  std::cout << "Frozen frequencies of " << s.file << " (spatial) along L(t) and the frame's "
            << "rotation, " << rows.size() << " instants from time.start to time.end ("
            << s.beam->elements << " elements, stationary at each L, omega and omega_dot held; "
            << "each mode's plane after its omega):\n";
  std::vector<SweepText> text;
  text.reserve(rows.size());
  for (const SpatialInstant& r : rows) {
    text.push_back({r.t, r.L, spatial_column(r, 0), spatial_planes(r)});
  }
  print_sweep_rows(text);
}

int run_spatial_sweep(const scene::Scene& s, const SpatialModel& m, const ModesOptions& o) {
  std::vector<SpatialInstant> rows;
  std::size_t count = 0;
  for (const double t : sweep_instants(s, o)) {
    SpatialInstant in = spatial_instant(m, t, m.system.model().axial_state(t).L, o.modes);
    if (spatial_failed(in)) {
      std::cerr << "flexb modes: the sweep stopped at t = " << out::format_double(t) << " s\n";
      return kAnalysisSaysNo;
    }
    count = rows.empty() ? in.modes.modes.size() : std::min(count, in.modes.modes.size());
    rows.push_back(std::move(in));
  }
  for (SpatialInstant& r : rows) {  // one column per mode: as many as every instant has
    r.modes.modes.resize(count);
  }
  warn_spatial(rows, m.system.model().n_elements());
  const bool damped = s.effects.has(scene::Effect::physical_damping);
  if (!o.csv.empty()) {
    write_spatial_csv(rows, damped, o.csv);
  }
  if (o.json) {
    out::Json j;
    j.set("scene", s.file).set("model", "spatial").set("elements", s.beam->elements);
    j.set("dofs", static_cast<int>(m.system.n_dofs()));
    j.set("effects", out::Json::strings(s.effects.names()));
    out::Json sweep{out::Json::Array{}};
    for (const SpatialInstant& r : rows) {
      out::Json row;
      set_spatial(row, r, damped);
      sweep.push(std::move(row));
    }
    j.set("sweep", std::move(sweep));
    (void)print_result(j.dump());
  } else {
    print_spatial_sweep(s, rows);
  }
  if (!o.csv.empty()) {
    print_written(o.csv, o.json);
  }
  return kSuccess;
}

int run_modes(const ModesOptions& o) {
  const scene::Scene s = o.scene.read();
  if (s.is_pipe()) {
    throw s.error("pipe", "a table",
                  "a beam scene ([beam] and [axial]): flexb modes does not treat pipes");
  }
  if (s.is_spatial()) {
    const SpatialModel m = spatial_model_of(s);
    return o.sweep > 0 ? run_spatial_sweep(s, m, o) : run_spatial_at_length(s, m, o);
  }
  const db::Model model(scene::model_spec(s));
  return o.sweep > 0 ? run_length_sweep(s, model, o) : run_at_length(s, model, o);
}

void add_options(CLI::App& cmd, ModesOptions& o) {
  add_scene_argument(cmd, o.scene);
  cmd.add_flag("--json", o.json,
               "Print one JSON object: L, frequencies_rad_s, frequencies_hz (ascending), with "
               "damping damping_ratios, and the modes' \"shapes\" at the nodes (each beam's "
               "X_m, y and slope_per_m per mode, largest |y| 1); with --sweep-length a "
               "\"sweep\" array of rows (no shapes); a spatial scene adds \"planes\" (y, z or "
               "coupled), \"real_eigenvalues\", the frame's omega_frame_rad_s, no shapes");
  cmd.add_flag("-q,--quiet", o.quiet, "No progress line on standard error (none is drawn)");
  auto* length = cmd.add_option("--length", o.length,
                                "The protruding length L [m] of the stationary beam (default: "
                                "L(t_start) of the scene's axial profile)");
  auto* sweep = cmd.add_option("--sweep-length", o.sweep,
                               "A table of the frequencies at N equally spaced instants t from "
                               "time.start to time.end, at L(t) of the axial profile (N >= 2)")
                    ->check(CLI::Range(2, 100000))
                    ->excludes(length);
  o.length_option = length;
  cmd.add_option("--csv", o.csv,
                 "Write the --sweep-length table as CSV: t_s, L_m, then omega_k_rad_s, f_k_hz "
                 "(and xi_k with damping) for each mode k; a spatial scene adds plane_k after f_k_hz")
      ->check(non_empty_path())
      ->needs(sweep);
  cmd.add_option("--shapes", o.shapes,
                 "Write the modes' shapes at the nodes as CSV: mode, omega_rad_s, beam (\"beam\", "
                 "with an [envelope] also \"envelope\"), node, X_m (from the root), y and "
                 "slope_per_m, each mode scaled to a largest |y| of 1 (that node +1); --json "
                 "carries them as \"shapes\". Not with --sweep-length, nor for a spatial scene")
      ->check(non_empty_path())
      ->excludes(sweep);
  cmd.add_option("--modes", o.modes,
                 "Print the K lowest modes (0, the default: every mode of the model); a mode "
                 "above half the element count draws a warning (not resolved by the mesh)")
      ->check(CLI::Range(0, 100000));
}

}  // namespace

Registration register_modes(CLI::App& app) {
  return make_registration<ModesOptions>(
      app, "modes",
      "Natural frequencies of the stationary beam at L = L(t_start) (or --length L, or along "
      "L(t) with --sweep-length N) with the scene's supports, tip mass and damping; a spatial "
      "scene (beam.model = \"spatial\"): the frozen modes of M, C_eq, K_eq with the frame's "
      "rotation rate held (frequencies in the rotating frame), each labelled by its plane (y, "
      "z) where the planes decouple",
      "flexb modes scenes/example-retraction.toml --length 0.4 --json", add_options, run_modes);
}

}  // namespace flexb::cli
