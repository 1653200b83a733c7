// flexb scene-check SCENE: validate a scene and print it resolved (every default, the derived
// quantities, the effects that will be modelled).
#include "flexb/command.hpp"
#include "output/output.hpp"
#include "problem_definition/scene.hpp"

#include <iostream>
#include <memory>

namespace flexb::cli {

namespace {
out::Json effects_json(const scene::Scene& s) {
  const std::vector<std::string> names = s.effects.names();
  return out::Json::strings(names);
}

CommandText help() {
  return {"scene-check",
          "Validate a scene and print it resolved: every default filled in, the derived "
          "quantities (rho_A, EI, tip mass, U at the start) and the effects that will be "
          "modelled",
          "flexb scene-check scenes/example-retraction.toml",
          "Print the derived quantities and effects as JSON"};
}

int scene_check(const SceneJsonOptions& o) {
  const scene::Scene s = scene::read_scene_file(o.scene);
  if (!o.json) {
    std::cout << scene::resolved_toml(s);
    return kSuccess;
  }
  out::Json j;
  j.set("file", s.file).set("title", s.title).set("effects", effects_json(s));
  if (!s.is_pipe()) {
    const scene::Derived& d = s.derived;
    out::Json derived;
    derived.set("t_start", d.t_start)
        .set("L", d.L)
        .set("L_dot", d.L_dot)
        .set("L_ddot", d.L_ddot)
        .set("rho_A", s.beam->rho_A)
        .set("EI", s.beam->EI)
        .set("U", d.U)
        .set("element_length", d.element_length)
        .set("tip_mass", d.tip_mass)
        .set("tip_mass_ratio", d.tip_mass_ratio);
    j.set("derived", std::move(derived));
  }
  return print_result(j.dump());
}
}  // namespace

Registration register_scene_check(CLI::App& app) {
  return register_scene_json(app, help(), scene_check);
}

}  // namespace flexb::cli
