// Module: data base — implementation.
#include "data_base/data_base.hpp"

#include "contracts/contracts.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace flexb::db {

namespace {

constexpr const char* kWhere = "Model";

std::string field(const std::size_t region, const char* name) {
  return "regions[" + std::to_string(region) + "]." + name;
}

void check_region(const RegionSpec& r, const std::size_t i) {
  require(r.n_elements >= 1, kWhere, field(i, "n_elements"), r.n_elements, "an integer >= 1");
  require(std::isfinite(r.rho_A) && r.rho_A > 0.0, kWhere, field(i, "rho_A"), r.rho_A,
          "a finite value > 0 kg/m");
  require(std::isfinite(r.EI) && r.EI >= 0.0, kWhere, field(i, "EI"), r.EI,
          "a finite value >= 0 N m^2");
  require_finite(kWhere, field(i, "length_offset"), r.length_offset);
  require_finite(kWhere, field(i, "length_per_L"), r.length_per_L);
  require_finite(kWhere, field(i, "distance_offset"), r.distance_offset);
  require_finite(kWhere, field(i, "distance_per_L"), r.distance_per_L);
  require_finite(kWhere, field(i, "material_speed"), r.material_speed);
  require(r.nodes.empty() || r.nodes.size() == static_cast<std::size_t>(r.n_elements) + 1U,
          kWhere, field(i, "nodes.size()"), static_cast<double>(r.nodes.size()),
          "0 or n_elements + 1");
  for (const int node : r.nodes) {
    require(node >= 0, kWhere, field(i, "nodes[]"), node, "a node index >= 0");
  }
}

void check_effects(const ModelSpec& s) {
  const Effects& e = s.effects;
  require(!e.axial_load || s.cause == Cause::root_force, kWhere, "effects.axial_load", 1.0,
          "false when cause is acceleration_field (no axial load, Sec. 2.1)");
  require(e.tip_mass || s.tip_mass == 0.0, kWhere, "tip_mass", s.tip_mass,
          "0 kg unless effects.tip_mass is set");
  require(e.tip_support == (s.tip != TipSupport::free), kWhere, "effects.tip_support",
          e.tip_support ? 1.0 : 0.0, "set exactly when the tip is pinned or clamped");
  require(e.physical_damping == (s.damping.kind != DampingKind::none), kWhere,
          "effects.physical_damping", e.physical_damping ? 1.0 : 0.0,
          "set exactly when damping.kind is not none");
}

}  // namespace

ModelSpec protruding_beam_spec(const int n_elements, const double rho_A, const double EI) {
  constexpr const char* where = "protruding_beam_spec";
  require(n_elements >= 1, where, "n_elements", n_elements, "an integer >= 1");
  require(std::isfinite(rho_A) && rho_A > 0.0, where, "rho_A", rho_A, "a finite value > 0 kg/m");
  require(std::isfinite(EI) && EI > 0.0, where, "EI", EI, "a finite value > 0 N m^2");
  RegionSpec r;
  r.name = "protruding";
  r.n_elements = n_elements;
  r.length_per_L = 1.0 / n_elements;  // l = L/n
  r.distance_per_L = 1.0;             // d_i = L − (i−1) l  (3.5)
  r.rho_A = rho_A;
  r.EI = EI;
  ModelSpec spec;
  spec.regions.push_back(std::move(r));
  return spec;
}

Effects implied_effects(const ModelSpec& spec) {
  Effects e;
  e.axial_load = spec.cause == Cause::root_force;
  e.tip_mass = spec.tip_mass > 0.0;
  e.tip_support = spec.tip != TipSupport::free;
  e.physical_damping = spec.damping.kind != DampingKind::none;
  return e;
}

Model::Model(ModelSpec spec) : spec_(std::move(spec)) {
  require(!spec_.regions.empty(), kWhere, "regions.size()", 0.0, "at least one region");
  int next_node = 0;
  int max_node = 0;
  for (std::size_t i = 0; i < spec_.regions.size(); ++i) {
    const RegionSpec& r = spec_.regions[i];
    check_region(r, i);
    std::vector<int> nodes = r.nodes;
    if (nodes.empty()) {
      const int first = i == 0 ? 0 : elements_.back().nodes[1];
      for (int j = 0; j <= r.n_elements; ++j) {
        nodes.push_back(first + j);
      }
    }
    for (int j = 0; j < r.n_elements; ++j) {
      Element e;
      e.region = static_cast<int>(i);
      e.local_index = j;
      e.nodes = {nodes[static_cast<std::size_t>(j)], nodes[static_cast<std::size_t>(j) + 1U]};
      require(e.nodes[0] != e.nodes[1], kWhere, field(i, "nodes[]"), e.nodes[0],
              "distinct nodes for each element");
      elements_.push_back(e);
    }
    max_node = std::max(max_node, *std::max_element(nodes.begin(), nodes.end()));
    next_node = max_node + 1;
  }
  n_nodes_ = next_node;
  require(spec_.root_node >= 0 && spec_.root_node < n_nodes_, kWhere, "root_node",
          spec_.root_node, "a node index in [0, n_nodes)");
  tip_node_ = spec_.tip_node < 0 ? n_nodes_ - 1 : spec_.tip_node;
  require(tip_node_ >= 0 && tip_node_ < n_nodes_ && tip_node_ != spec_.root_node, kWhere,
          "tip_node", spec_.tip_node, "-1 or a node index in [0, n_nodes) other than the root");
  require(std::isfinite(spec_.tip_mass) && spec_.tip_mass >= 0.0, kWhere, "tip_mass",
          spec_.tip_mass, "a finite value >= 0 kg");
  require(std::isfinite(spec_.damping.xi1) && spec_.damping.xi1 >= 0.0, kWhere, "damping.xi1",
          spec_.damping.xi1, "a finite value >= 0");
  require(std::isfinite(spec_.damping.xi2) && spec_.damping.xi2 >= 0.0, kWhere, "damping.xi2",
          spec_.damping.xi2, "a finite value >= 0");
  check_effects(spec_);

  // DOFs and constraints.
  std::vector<bool> fixed(static_cast<std::size_t>(n_unconstrained_dofs()), false);
  const auto fix = [&](const int node, const int dof) {
    require(node >= 0 && node < n_nodes_, kWhere, "constraint node", node,
            "a node index in [0, n_nodes)");
    require(dof == 0 || dof == 1, kWhere, "constraint dof", dof, "0 (y) or 1 (theta)");
    fixed[2 * static_cast<std::size_t>(node) + static_cast<std::size_t>(dof)] = true;
  };
  if (spec_.root_clamped) {
    fix(spec_.root_node, 0);  // Y = 0 at the root   (2.10)
    fix(spec_.root_node, 1);  // Y_X = 0 at the root
  }
  if (spec_.tip != TipSupport::free) {
    fix(tip_node_, 0);
  }
  if (spec_.tip == TipSupport::clamped) {
    fix(tip_node_, 1);
  }
  for (const DofConstraint& c : spec_.extra_constraints) {
    fix(c.node, c.dof);
  }
  free_of_.assign(fixed.size(), -1);
  for (std::size_t k = 0; k < fixed.size(); ++k) {
    if (fixed[k]) {
      constrained_.push_back(static_cast<la::Index>(k));
    } else {
      free_of_[k] = n_free_++;
    }
  }
  require(n_free_ >= 1, kWhere, "number of free DOFs", 0.0, "at least one");
  for (Element& e : elements_) {
    e.dofs = {node_dof(e.nodes[0], 0), node_dof(e.nodes[0], 1), node_dof(e.nodes[1], 0),
              node_dof(e.nodes[1], 1)};
    e.is_tip_element = e.nodes[1] == tip_node_;
  }
}

la::Index Model::free_dof(const la::Index unconstrained_dof) const {
  require(unconstrained_dof >= 0 && unconstrained_dof < n_unconstrained_dofs(), "Model::free_dof",
          "unconstrained_dof", static_cast<double>(unconstrained_dof),
          "an index in [0, 2 n_nodes)");
  return free_of_[static_cast<std::size_t>(unconstrained_dof)];
}

la::Index Model::node_dof(const int node, const int dof) const {
  require(node >= 0 && node < n_nodes_, "Model::node_dof", "node", node,
          "a node index in [0, n_nodes)");
  require(dof == 0 || dof == 1, "Model::node_dof", "dof", dof, "0 (y) or 1 (theta)");
  return 2 * la::Index{node} + dof;
}

elem::ElementKinematics Model::kinematics(const int element, const AxialState& s) const {
  FLEXB_ASSERT(element >= 0 && element < n_elements());
  const Element& e = elements_[static_cast<std::size_t>(element)];
  const RegionSpec& r = spec_.regions[static_cast<std::size_t>(e.region)];
  const double j = e.local_index;
  elem::ElementKinematics k;
  k.l = r.length_offset + r.length_per_L * s.L;
  k.l_dot = r.length_per_L * s.L_dot;
  k.l_ddot = r.length_per_L * s.L_ddot;
  k.d = r.distance_offset + r.distance_per_L * s.L - j * k.l;
  k.d_dot = r.distance_per_L * s.L_dot - j * k.l_dot + r.material_speed;
  k.d_ddot = r.distance_per_L * s.L_ddot - j * k.l_ddot;
  k.L_ddot = s.L_ddot;
  return k;
}

elem::ElementProperties Model::properties(const int element) const {
  FLEXB_ASSERT(element >= 0 && element < n_elements());
  const RegionSpec& r =
      spec_.regions[static_cast<std::size_t>(elements_[static_cast<std::size_t>(element)].region)];
  return {r.rho_A, r.EI};
}

elem::ElementTerms Model::terms(const int element, const double L_ddot) const {
  FLEXB_ASSERT(element >= 0 && element < n_elements());
  const Element& e = elements_[static_cast<std::size_t>(element)];
  const RegionSpec& r = spec_.regions[static_cast<std::size_t>(e.region)];
  elem::ElementTerms t;
  t.axial_load = spec_.effects.axial_load && r.carries_axial_load && L_ddot != 0.0;
  if (spec_.effects.tip_mass) {
    t.tip_mass = spec_.tip_mass;
    t.tip_mass_at_right_node = e.is_tip_element;
  }
  return t;
}

AxialState Model::axial_state(const double t) const {
  require(has_motion(), "Model::axial_state", "t", t, "a model with an axial profile");
  return spec_.profile->at(t);
}

}  // namespace flexb::db
