// Module: stability analysis — the frozen modes of a spatial beam (Ch. 6) and its frozen
// family for the sweeps of Ch. 5.
//
// A frozen instant of the spatial system (6.61), M χ̈ + C_eq χ̇ + K_eq χ = 0, has the eigenvalues
// λ of D (5.4), the same first-order problem the stability sweeps solve: in a rotating frame C_eq
// holds the gyroscopic c3 and K_eq the centrifugal and Euler terms (6.51)–(6.56), so the
// symmetric K φ = ω² M φ of the planar beam does not apply. Each complex pair λ, λ̄ (Im λ > 0) is
// one mode: ω = |λ| (the undamped frequency of a proportionally damped mode, λ = −ξω ± iω√(1−ξ²))
// and ξ = −Re λ / |λ|; a real λ (an overdamped mode, or a mode diverging in the rotating frame)
// is no oscillation and is listed apart.
// The planes: a node's y and Θ are the x–y plane (EI_z), z and Φ the x–z plane (EI_y). When M,
// C_eq and K_eq have no entry between the planes (no rotation, or a rotation about Z alone, Sec.
// 6.7.1), each plane is solved alone and its modes carry its name; otherwise the modes are those
// of the coupled system.
#pragma once

#include "data_base/data_base.hpp"
#include "dynamic_equations/spatial_system.hpp"
#include "dynamic_equations/system.hpp"
#include "element_matrices/spatial_element.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "stability_analysis/families.hpp"
#include "stability_analysis/stability_analysis.hpp"

#include <vector>

namespace flexb::stab {

/// The plane a frozen mode lives in.
enum class ModePlane {
  y,        ///< the x–y plane (deflection y, EI_z)
  z,        ///< the x–z plane (deflection z, EI_y)
  coupled,  ///< the planes are coupled (a rotation about X, or about Y and Z)
};

/// "y", "z", "coupled" (docs/outputs.md).
[[nodiscard]] const char* to_string(ModePlane plane);

/// The free DOFs of each plane of a spatial system, each ascending.
struct PlaneDofs {
  std::vector<la::Index> y;  ///< y and Θ of every node
  std::vector<la::Index> z;  ///< z and Φ of every node
};

/// The plane DOFs of a spatial system (SpatialBeamSystem::free_dof of node_dof(node, c): c = 0, 2
/// the y plane, 1, 3 the z plane).
[[nodiscard]] PlaneDofs plane_dofs(const dyn::SpatialBeamSystem& system);

/// M, C, K and F of system restricted to the DOFs dofs (rows and columns in that order).
/// Pre: every index in [0, n) (InvalidArgument).
[[nodiscard]] dyn::SystemMatrices restrict_to(const dyn::SystemMatrices& system,
                                              const std::vector<la::Index>& dofs);

/// True when every entry of M, C and K between a y DOF and a z DOF is exactly zero.
/// Pre: the indices of planes within the system (InvalidArgument).
[[nodiscard]] bool planes_decouple(const dyn::SystemMatrices& system, const PlaneDofs& planes);

struct FrozenMode {
  double omega = 0.0;  ///< |λ|, rad/s
  double xi = 0.0;     ///< −Re λ / |λ|
  ModePlane plane = ModePlane::coupled;
};

struct FrozenModes {
  la::Status status = la::Status::numerical_issue;  ///< that of the failed eigen-solve, if any
  bool decoupled = false;                 ///< the planes were solved apart (planes_decouple)
  std::vector<FrozenMode> modes;          ///< ascending ω (ties: y before z)
  std::vector<double> real_eigenvalues;   ///< 1/s, ascending: the real λ (no oscillation)
};

/// The modes of one frozen instant of a spatial system (header comment). status
/// numerical_issue when M is singular, no_convergence when the eigen-solver fails.
/// Pre: as planes_decouple.
[[nodiscard]] FrozenModes frozen_modes(const dyn::SystemMatrices& system, const PlaneDofs& planes);

/// The rigid-body motion of a spatial frame turning by θ_X, θ_Y, θ_Z(t) (zyx order, Sec. 6.2)
/// at the instant t: ω and ω̇ in the frame's components, V = 0 (frames::frame_motion).
/// Pre: as frames::frame_motion.
[[nodiscard]] elem::RigidBodyMotion frozen_motion(const frames::AngleProfiles& angles, double t);

/// Option (a) of the spatial beam: the frozen system at length L (m) in the frozen frame motion
/// (ω, ω̇ held), U ↦ L̇ = ±U√(EI/ρA)/L, L̈ = L_ddot; ρA and EI of U those of the x–y plane (EI_z).
/// The family owns a copy of system. Pre: as fixed_length_family.
[[nodiscard]] FrozenFamily spatial_fixed_length_family(const dyn::SpatialBeamSystem& system,
                                                       double L, Direction direction,
                                                       double L_ddot,
                                                       const elem::RigidBodyMotion& motion,
                                                       double rho_A, double EI);

/// The family restricted to the DOFs dofs (restrict_to of every frozen system): one plane of a
/// spatial family whose planes decouple. Pre: dofs non-empty (InvalidArgument).
[[nodiscard]] FrozenFamily restricted_family(FrozenFamily family, std::vector<la::Index> dofs);

}  // namespace flexb::stab
