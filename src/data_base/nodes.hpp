// Module: data base — the nodes of a model as beams.
// Secret (part of the data base's): which nodes make each beam of a model (a nested model has
// two: the moving beam and the envelope it passes through, Sec. 4.3), where each node lies on
// the undeformed axis at a protruding length L, and where a node's DOF sits among the free DOFs.
#pragma once

#include "data_base/data_base.hpp"
#include "linear_algebra/linear_algebra.hpp"

#include <string>
#include <vector>

namespace flexb::db {

/// One beam of a model: its name and its nodes from left to right.
struct BeamNodes {
  std::string name;        ///< "beam", or the name of a region with its own node list
  std::vector<int> nodes;  ///< node indices, left to right
};

/// The beams of model. The regions without an explicit node list continue one another (each
/// from the previous region's last node): together they are "beam" (a beam protruding from a
/// wall; the moving beam of a nested model: its left, nested and extruding parts). Each region
/// with an explicit node list (the envelope of nested_beam_spec, sharing the nested part's
/// nodes) is a beam of its own, named as the region. Order: "beam" first, then the others as
/// the regions come.
[[nodiscard]] std::vector<BeamNodes> beam_nodes(const Model& model);

/// X (m) of every node (index = node) at protruding length L: its distance along the
/// undeformed axis from the root node (X = 0), positive toward the tip, so the tip of a beam
/// protruding from a wall is at X = L and that of a nested beam at L_E + L; the nodes of a
/// simply-supported nested beam's left part have X < 0. Each element spans [X_left,
/// X_left + l] with l its length at L. Pre: L finite > 0 (InvalidArgument); every element
/// length at L > 0 (InvalidArgument naming the element).
[[nodiscard]] std::vector<double> node_positions(const Model& model, double L);

/// The value of a node's DOF (0: deflection y, 1: slope θ) in y, a vector over the free DOFs:
/// y(free_dof(node_dof(node, dof))), 0 where the supports constrain the DOF.
/// Pre: y.size() = n_dofs(), node and dof in range (InvalidArgument).
[[nodiscard]] double nodal_value(const Model& model, const la::Vector& y, int node, int dof);

}  // namespace flexb::db
