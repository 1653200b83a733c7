// Module: data base — the nodes of a model as beams (nodes.hpp).
#include "data_base/nodes.hpp"

#include "contracts/contracts.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace flexb::db {

namespace {

/// The nodes of region r (its explicit list, or those of its elements, left to right).
std::vector<int> region_nodes(const Model& model, const int r) {
  const RegionSpec& spec = model.regions()[static_cast<std::size_t>(r)];
  if (!spec.nodes.empty()) {
    return spec.nodes;
  }
  std::vector<int> nodes;
  for (const Element& e : model.elements()) {
    if (e.region == r) {
      if (nodes.empty()) {
        nodes.push_back(e.nodes[0]);
      }
      nodes.push_back(e.nodes[1]);
    }
  }
  return nodes;
}

}  // namespace

std::vector<BeamNodes> beam_nodes(const Model& model) {
  std::vector<BeamNodes> beams{{"beam", {}}};
  const int regions = static_cast<int>(model.regions().size());
  for (int r = 0; r < regions; ++r) {
    const std::vector<int> nodes = region_nodes(model, r);
    if (!model.regions()[static_cast<std::size_t>(r)].nodes.empty()) {
      beams.push_back({model.regions()[static_cast<std::size_t>(r)].name, nodes});
      continue;
    }
    std::vector<int>& chain = beams.front().nodes;
    // A region continues from the previous one's last node: that node is listed once.
    const std::size_t skip = !chain.empty() && chain.back() == nodes.front() ? 1 : 0;
    chain.insert(chain.end(), nodes.begin() + static_cast<std::ptrdiff_t>(skip), nodes.end());
  }
  return beams;
}

std::vector<double> node_positions(const Model& model, const double L) {
  require(std::isfinite(L) && L > 0.0, "node_positions", "L", L, "a finite value > 0 m");
  const AxialState stationary{L, 0.0, 0.0};
  std::vector<double> X(static_cast<std::size_t>(model.n_nodes()), NAN);
  std::vector<double> lengths;
  for (int e = 0; e < model.n_elements(); ++e) {
    const double l = model.kinematics(e, stationary).l;
    require(l > 0.0, "node_positions", "the length of element " + std::to_string(e), l,
            "a length > 0 m at L = " + format_value(L) + " m");
    lengths.push_back(l);
  }
  X[static_cast<std::size_t>(model.spec().root_node)] = 0.0;
  // From the root outward: an element with one node placed places the other. Each pass places
  // at least one more node while any element joins a placed node to an unplaced one.
  for (bool placed = true; placed;) {
    placed = false;
    for (int e = 0; e < model.n_elements(); ++e) {
      const Element& el = model.elements()[static_cast<std::size_t>(e)];
      double& left = X[static_cast<std::size_t>(el.nodes[0])];
      double& right = X[static_cast<std::size_t>(el.nodes[1])];
      const double l = lengths[static_cast<std::size_t>(e)];
      if (std::isnan(right) && !std::isnan(left)) {
        right = left + l;
        placed = true;
      } else if (std::isnan(left) && !std::isnan(right)) {
        left = right - l;
        placed = true;
      }
    }
  }
  return X;
}

double nodal_value(const Model& model, const la::Vector& y, const int node, const int dof) {
  require(y.size() == model.n_dofs(), "nodal_value", "y.size()", static_cast<double>(y.size()),
          "the model's free DOFs (" + std::to_string(model.n_dofs()) + ")");
  const la::Index f = model.free_dof(model.node_dof(node, dof));
  return f < 0 ? 0.0 : y(f);
}

}  // namespace flexb::db
