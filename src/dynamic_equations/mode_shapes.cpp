// Module: dynamic equations — the natural modes' shapes at the nodes (mode_shapes.hpp).
#include "dynamic_equations/mode_shapes.hpp"

#include "contracts/contracts.hpp"
#include "data_base/nodes.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace flexb::dyn {

namespace {

constexpr const char* kShapesWhere = "mode_shapes";

/// The first value, in order, whose modulus is within kLargestTie relative of the largest
/// modulus (0 when all vanish).
double signed_largest(const std::vector<double>& values) {
  double largest = 0.0;
  for (const double v : values) {
    largest = std::max(largest, std::abs(v));
  }
  for (const double v : values) {
    if (std::abs(v) >= largest * (1.0 - kLargestTie)) {
      return v;
    }
  }
  return 0.0;
}

/// The divisor of mode phi: the signed largest nodal y, else that of the slopes (the scale is
/// its inverse; dividing by it makes the largest nodal value exactly +1).
double divisor_of(const db::Model& model, const std::vector<db::BeamNodes>& beams,
                  const la::Vector& phi) {
  for (const int dof : {0, 1}) {
    std::vector<double> values;
    for (const db::BeamNodes& b : beams) {
      for (const int node : b.nodes) {
        values.push_back(db::nodal_value(model, phi, node, dof));
      }
    }
    const double v = signed_largest(values);
    if (v != 0.0) {
      return v;
    }
  }
  return 1.0;  // a zero mode: no eigen-solver returns one (φᵀ M φ = 1)
}

}  // namespace

ModeShapes mode_shapes(const db::Model& model, const double L, const ModalResult& modal,
                       const int count) {
  require(modal.status == la::Status::success, kShapesWhere, "modal.status", 0.0,
          "success (the shapes of a failed eigen-solve are not defined)");
  require(modal.modes.rows() == model.n_dofs(), kShapesWhere, "modal.modes.rows()",
          static_cast<double>(modal.modes.rows()),
          "the model's free DOFs (" + std::to_string(model.n_dofs()) + ")");
  require(count >= 0 && count <= modal.modes.cols(), kShapesWhere, "count", count,
          "0 to the modes solved (" + std::to_string(modal.modes.cols()) + ")");
  const std::vector<db::BeamNodes> beams = db::beam_nodes(model);
  const std::vector<double> X = db::node_positions(model, L);
  ModeShapes out;
  for (const db::BeamNodes& b : beams) {
    BeamShape shape{b.name, b.nodes, {}, {}, {}};
    for (const int node : b.nodes) {
      shape.X.push_back(X[static_cast<std::size_t>(node)]);
    }
    out.beams.push_back(std::move(shape));
  }
  for (int k = 0; k < count; ++k) {
    const la::Vector phi = modal.modes.col(k);
    const double divisor = divisor_of(model, beams, phi);
    out.scale.push_back(1.0 / divisor);
    for (BeamShape& shape : out.beams) {
      std::vector<double> y;
      std::vector<double> slope;
      // A held DOF stays +0 (not −0 from a negative divisor).
      const auto scaled = [&](const double v) { return v == 0.0 ? 0.0 : v / divisor; };
      for (const int node : shape.nodes) {
        y.push_back(scaled(db::nodal_value(model, phi, node, 0)));
        slope.push_back(scaled(db::nodal_value(model, phi, node, 1)));
      }
      shape.y.push_back(std::move(y));
      shape.slope.push_back(std::move(slope));
    }
  }
  return out;
}

}  // namespace flexb::dyn
