// Problem definition: the scene as the data base's model specification.
#include "problem_definition/model.hpp"

#include "contracts/contracts.hpp"
#include "problem_definition/scene_resolve.hpp"

namespace flexb::scene {

db::ModelSpec model_spec(const Scene& scene) {
  require(!scene.is_pipe(), "scene::model_spec", "scene.is_pipe()", 1.0,
          "a beam scene ([beam] and [axial]); a pipe scene has no beam model");
  const Beam& beam = *scene.beam;
  db::ModelSpec spec = db::protruding_beam_spec(beam.elements, beam.rho_A, beam.EI);
  spec.cause = scene.axial->cause == Cause::root_force ? db::Cause::root_force
                                                       : db::Cause::acceleration_field;
  switch (scene.tip.support) {
    case Support::free:
      spec.tip = db::TipSupport::free;
      break;
    case Support::pinned:
      spec.tip = db::TipSupport::pinned;
      break;
    case Support::clamped:
      spec.tip = db::TipSupport::clamped;
      break;
  }
  const EffectSet& e = scene.effects;
  spec.tip_mass = e.has(Effect::tip_mass) ? scene.tip.mass : 0.0;
  if (e.has(Effect::physical_damping)) {
    if (scene.damping.model == DampingModel::yuh_young) {
      spec.damping.kind = db::DampingKind::yuh_young;
    } else {
      spec.damping.kind = db::DampingKind::constant_ratios;
      spec.damping.xi1 = scene.damping.xi1;
      spec.damping.xi2 = scene.damping.xi2;
    }
  }
  spec.effects.axial_load = e.has(Effect::root_force_k2);
  spec.effects.tip_mass = e.has(Effect::tip_mass);
  spec.effects.tip_support = e.has(Effect::tip_support);
  spec.effects.physical_damping = e.has(Effect::physical_damping);
  spec.profile = make_profile(*scene.axial);
  return spec;
}

}  // namespace flexb::scene
