// Problem definition: the scene as the data base's model specification (R-SCENE-9). The model
// is built from this specification — the scene's values and its effect set — and nothing else.
#pragma once

#include "data_base/data_base.hpp"
#include "problem_definition/scene.hpp"

namespace flexb::scene {

/// The model specification of a beam scene: one protruding region of beam.elements elements
/// (ρA, EI) clamped at the wall; the tip support and mass m̂; the damping (modal ratios both 0
/// are no damping); the cause of the axial motion; the effects of scene.effects (root-force-k2 →
/// axial_load, tip-mass, tip-support, physical-damping) and the profile L(t).
/// Pre: a beam scene, !scene.is_pipe() (InvalidArgument).
[[nodiscard]] db::ModelSpec model_spec(const Scene& scene);

}  // namespace flexb::scene
