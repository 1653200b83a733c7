// flexb scene-check SCENE: validate a scene and print it resolved (every default, the derived
// quantities, the effects that will be modelled).
#include "flexb/command.hpp"
#include "output/output.hpp"
#include "problem_definition/scene.hpp"

#include <iostream>
#include <memory>

namespace flexb::cli {

namespace {
struct SceneCheckOptions {
  std::string scene;
  bool json = false;
};

out::Json effects_json(const scene::Scene& s) {
  const std::vector<std::string> names = s.effects.names();
  return out::Json::strings(names);
}

int scene_check(const SceneCheckOptions& o) {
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
  std::cout << j.dump() << "\n";
  return kSuccess;
}
}  // namespace

Registration register_scene_check(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "scene-check",
      "Validate a scene and print it resolved: every default filled in, the derived quantities "
      "(rho_A, EI, tip mass, U at the start) and the effects that will be modelled");
  auto opts = std::make_shared<SceneCheckOptions>();
  cmd->add_option("scene", opts->scene, "The scene file (TOML)")->required();
  cmd->add_flag("--json", opts->json, "Print the derived quantities and effects as JSON");
  set_example(*cmd, "flexb scene-check scenes/example-retraction.toml");
  return {cmd, [opts] { return scene_check(*opts); }};
}

}  // namespace flexb::cli
