// flexb modes SCENE [--json]: natural frequencies of the stationary beam at L = L(t_start) with
// the scene's supports, tip mass and damping (issue 3; SCENES.md).
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb/command.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "output/output.hpp"
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"

#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <vector>

namespace flexb::cli {

namespace {

CommandText help() {
  return {"modes",
          "Natural frequencies of the stationary beam at L = L(t_start) with the scene's "
          "supports, tip mass and damping",
          "flexb modes scenes/example-retraction.toml --json",
          "Print one JSON object: frequencies_rad_s, frequencies_hz (ascending) and, with "
          "damping, damping_ratios"};
}

int run_modes(const SceneJsonOptions& o) {
  const scene::Scene s = scene::read_scene_file(o.scene);
  if (s.is_pipe()) {
    throw s.error("pipe", "a table",
                  "a beam scene ([beam] and [axial]): flexb modes does not treat pipes");
  }
  const db::Model model(scene::model_spec(s));
  const double L = s.derived.L;
  const dyn::ModalResult modal = dyn::natural_frequencies(model, L);
  if (modal.status != la::Status::success) {
    std::cerr << "flexb modes: the eigen-solve of K phi = omega^2 M phi failed at L = " << L
              << " m (M not positive definite or a negative eigenvalue)\n";
    return kAnalysisSaysNo;
  }
  const auto n = static_cast<std::size_t>(modal.omega.size());
  std::vector<double> omega(n);
  std::vector<double> hz(n);
  for (std::size_t i = 0; i < n; ++i) {
    omega[i] = modal.omega(static_cast<la::Index>(i));
    hz[i] = omega[i] / (2.0 * std::numbers::pi);
  }
  // Damping ratio of mode i: ξ_i = φ_iᵀ C_p φ_i / (2 ω_i) with M-orthonormal φ_i (exact for the
  // proportional C_p = α_c M + β_c K, whose modes are those of M, K).
  std::vector<double> xi;
  const bool damped = s.effects.has(scene::Effect::physical_damping);
  if (damped) {
    const dyn::BeamSystem system(model);
    dyn::SystemParts parts;
    (void)system.assemble_parts(db::AxialState{L, 0.0, 0.0}, true, parts);
    xi.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = static_cast<la::Index>(i);
      xi[i] = modal.modes.col(c).dot(parts.C_p * modal.modes.col(c)) / (2.0 * omega[i]);
    }
  }
  if (o.json) {
    out::Json j;
    j.set("scene", s.file).set("L", L).set("elements", s.beam->elements);
    j.set("effects", out::Json::strings(s.effects.names()));
    j.set("frequencies_rad_s", out::Json::numbers(omega));
    j.set("frequencies_hz", out::Json::numbers(hz));
    if (damped) {
      j.set("damping_ratios", out::Json::numbers(xi));
    }
    return print_result(j.dump());
  }
  std::cout << "Natural frequencies of " << s.file << " at L = " << out::format_double(L)
            << " m (" << s.beam->elements << " elements, stationary):\n";
  std::cout << (damped ? "mode   omega [rad/s]        f [Hz]     damping ratio\n"
                       : "mode   omega [rad/s]        f [Hz]\n");
  for (std::size_t i = 0; i < n; ++i) {
    std::array<char, 96> line{};
    if (damped) {
      (void)std::snprintf(line.data(), line.size(), "%4zu  %14.8g  %14.8g  %14.6g\n", i + 1,
                          omega[i], hz[i], xi[i]);
    } else {
      (void)std::snprintf(line.data(), line.size(), "%4zu  %14.8g  %14.8g\n", i + 1, omega[i],
                          hz[i]);
    }
    std::cout << line.data();
  }
  return kSuccess;
}

}  // namespace

Registration register_modes(CLI::App& app) { return register_scene_json(app, help(), run_modes); }

}  // namespace flexb::cli
