// Module: dynamic equations — the natural modes' shapes at the nodes.
// Secret (part of the module's): how a mode over the free DOFs (ModalResult::modes) becomes
// the deflection and slope of every node of each beam, and how it is scaled.
#pragma once

#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"

#include <string>
#include <vector>

namespace flexb::dyn {

/// One beam's nodes in the shapes of the modes (db::beam_nodes, db::node_positions).
struct BeamShape {
  std::string name;                        ///< "beam" or "envelope"
  std::vector<int> nodes;                  ///< model node indices, left to right
  std::vector<double> X;                   ///< m, each node's distance from the root
  std::vector<std::vector<double>> y;      ///< y[k][i]: mode k's deflection at node i (—)
  std::vector<std::vector<double>> slope;  ///< slope[k][i]: its slope dy/dX (1/m)
};

/// The scaled shapes of the lowest modes of a ModalResult.
struct ModeShapes {
  std::vector<BeamShape> beams;  ///< "beam" first; a nested model also has "envelope"
  /// Per mode: the factor s_k of the scaled shape s_k φ_k, φ_k the M-orthonormal mode
  /// (φ_kᵀ M φ_k = 1 in the model's units: kg per unit y²), so y = s_k φ_k at the free DOFs.
  std::vector<double> scale;
};

/// The relative margin within which nodal |y| values count as the largest when the sign of a
/// mode is fixed: the first such node (beam order, left to right) gets y = +1.
inline constexpr double kLargestTie = 1e-9;

/// The shapes of the `count` lowest modes of `modal` (a natural_frequencies result of model at
/// L): each mode k scaled so that the largest |y| over the nodes of every beam is 1, and the
/// node that has it (the first node, in beam order from left to right, whose |y| is within
/// kLargestTie relative of the largest) has y = +1; slopes are scaled alike. A mode whose
/// nodal y all vanish is scaled so that the largest |slope| is 1 m⁻¹ (the first, +). A
/// constrained DOF is 0. Pre (InvalidArgument): modal.status success, modal.modes with n_dofs()
/// rows, 0 ≤ count ≤ its columns; L as db::node_positions.
[[nodiscard]] ModeShapes mode_shapes(const db::Model& model, double L, const ModalResult& modal,
                                     int count);

}  // namespace flexb::dyn
