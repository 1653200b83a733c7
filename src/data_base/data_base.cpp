// Module: data base — implementation.
#include "data_base/data_base.hpp"

#include "contracts/contracts.hpp"
#include "data_base/rotation.hpp"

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
  require(e.transverse_loads || s.loads.empty(), kWhere, "loads.size()",
          static_cast<double>(s.loads.size()), "0 unless effects.transverse_loads is set");
  require_finite(kWhere, "field_y", s.field_y);
  require(e.transverse_field || s.field_y == 0.0, kWhere, "field_y", s.field_y,
          "0 m/s^2 unless effects.transverse_field is set");
}

void check_load(const NodalLoad& load, const std::size_t k) {
  const std::string name = "loads[" + std::to_string(k) + "]";
  require(load.dof == 0 || load.dof == 1, kWhere, name + ".dof", load.dof, "0 (y) or 1 (theta)");
  require(load.time.empty() ? load.value.size() == 1U : load.value.size() == load.time.size(),
          kWhere, name + ".value.size()", static_cast<double>(load.value.size()),
          "1 for a constant load, else time.size()");
  for (const double v : load.value) {
    require_finite(kWhere, name + ".value[]", v);
  }
  for (std::size_t i = 0; i < load.time.size(); ++i) {
    require_finite(kWhere, name + ".time[]", load.time[i]);
    require(i == 0 || load.time[i] > load.time[i - 1], kWhere, name + ".time[]", load.time[i],
            "strictly ascending times");
  }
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
  e.transverse_loads = !spec.loads.empty();
  e.transverse_field = spec.field_y != 0.0;
  e.rotation = detail::rotation_is_prescribed(spec);
  return e;
}

namespace {

/// The pre-conditions on the tip node (given or resolved), the tip mass, the damping ratios and
/// the effects.
void check_tip_damping_effects(const ModelSpec& spec, const int n_nodes, const int tip_node) {
  require(tip_node >= 0 && tip_node < n_nodes && tip_node != spec.root_node, kWhere, "tip_node",
          spec.tip_node, "-1 or a node index in [0, n_nodes) other than the root");
  require(std::isfinite(spec.tip_mass) && spec.tip_mass >= 0.0, kWhere, "tip_mass",
          spec.tip_mass, "a finite value >= 0 kg");
  require(std::isfinite(spec.damping.xi1) && spec.damping.xi1 >= 0.0, kWhere, "damping.xi1",
          spec.damping.xi1, "a finite value >= 0");
  require(std::isfinite(spec.damping.xi2) && spec.damping.xi2 >= 0.0, kWhere, "damping.xi2",
          spec.damping.xi2, "a finite value >= 0");
  check_effects(spec);
  detail::check_rotation(spec);
}

/// The elements of every region in order with their nodes (consecutive unless the region lists
/// its own), the number of nodes (one past the largest node used) and the tip node.
struct Layout {
  std::vector<Element> elements;
  int n_nodes = 0;
  int tip_node = 0;
};

/// The layout of the spec's regions, with the pre-conditions on the regions, the root and tip
/// nodes, the tip mass, the damping ratios and the effects.
Layout lay_out(const ModelSpec& spec) {
  require(!spec.regions.empty(), kWhere, "regions.size()", 0.0, "at least one region");
  Layout out;
  std::vector<Element>& elements = out.elements;
  int max_node = 0;
  for (std::size_t i = 0; i < spec.regions.size(); ++i) {
    const RegionSpec& r = spec.regions[i];
    check_region(r, i);
    std::vector<int> nodes = r.nodes;
    if (nodes.empty()) {
      const int first = i == 0 ? 0 : elements.back().nodes[1];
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
      elements.push_back(e);
    }
    max_node = std::max(max_node, *std::max_element(nodes.begin(), nodes.end()));
    out.n_nodes = max_node + 1;
  }
  require(spec.root_node >= 0 && spec.root_node < out.n_nodes, kWhere, "root_node",
          spec.root_node, "a node index in [0, n_nodes)");
  out.tip_node = spec.tip_node < 0 ? out.n_nodes - 1 : spec.tip_node;
  check_tip_damping_effects(spec, out.n_nodes, out.tip_node);
  return out;
}

/// Which unconstrained DOFs (2 per node: y, θ) are fixed: the clamped root (2.10), the tip
/// support and the extra constraints.
std::vector<bool> fixed_dofs(const ModelSpec& spec, const int n_nodes, const int tip_node) {
  std::vector<bool> fixed(2 * static_cast<std::size_t>(n_nodes), false);
  const auto fix = [&](const int node, const int dof) {
    require(node >= 0 && node < n_nodes, kWhere, "constraint node", node,
            "a node index in [0, n_nodes)");
    require(dof == 0 || dof == 1, kWhere, "constraint dof", dof, "0 (y) or 1 (theta)");
    fixed[2 * static_cast<std::size_t>(node) + static_cast<std::size_t>(dof)] = true;
  };
  if (spec.root_clamped) {
    fix(spec.root_node, 0);  // Y = 0 at the root   (2.10)
    fix(spec.root_node, 1);  // Y_X = 0 at the root
  }
  if (spec.tip != TipSupport::free) {
    fix(tip_node, 0);
  }
  if (spec.tip == TipSupport::clamped) {
    fix(tip_node, 1);
  }
  for (const DofConstraint& c : spec.extra_constraints) {
    fix(c.node, c.dof);
  }
  return fixed;
}

/// A tip that no element ends at (the left free end of a nested beam): the first element that
/// starts there carries m̂.
void mark_left_tip_element(std::vector<Element>& elements, const int tip_node) {
  if (std::none_of(elements.begin(), elements.end(),
                   [](const Element& e) { return e.is_tip_element; })) {
    const auto it = std::find_if(elements.begin(), elements.end(),
                                 [tip_node](const Element& e) { return e.nodes[0] == tip_node; });
    if (it != elements.end()) {
      it->is_left_tip_element = true;
    }
  }
}

}  // namespace

Model::Model(ModelSpec spec) : spec_(std::move(spec)) {
  Layout layout = lay_out(spec_);
  elements_ = std::move(layout.elements);
  n_nodes_ = layout.n_nodes;
  tip_node_ = layout.tip_node;

  // DOFs and constraints.
  const std::vector<bool> fixed = fixed_dofs(spec_, n_nodes_, tip_node_);
  free_of_.assign(fixed.size(), -1);
  for (std::size_t k = 0; k < fixed.size(); ++k) {
    if (fixed[k]) {
      constrained_.push_back(static_cast<la::Index>(k));
    } else {
      free_of_[k] = n_free_++;
    }
  }
  require(n_free_ >= 1, kWhere, "number of free DOFs", 0.0, "at least one");
  for (std::size_t k = 0; k < spec_.loads.size(); ++k) {
    const NodalLoad& load = spec_.loads[k];
    check_load(load, k);
    const std::string name = "loads[" + std::to_string(k) + "].node";
    require(load.node >= 0 && load.node < n_nodes_, kWhere, name, load.node,
            "a node index in [0, n_nodes)");
    require(free_of_[static_cast<std::size_t>(node_dof(load.node, load.dof))] >= 0, kWhere, name,
            load.node, "a node whose loaded DOF is not constrained");
  }
  for (Element& e : elements_) {
    e.dofs = {node_dof(e.nodes[0], 0), node_dof(e.nodes[0], 1), node_dof(e.nodes[1], 0),
              node_dof(e.nodes[1], 1)};
    e.is_tip_element = e.nodes[1] == tip_node_;
  }
  mark_left_tip_element(elements_, tip_node_);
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
    t.tip_mass_at_left_node = e.is_left_tip_element;
  }
  return t;
}

double Model::load_value(const std::size_t k, const double t) const {
  FLEXB_ASSERT(k < spec_.loads.size());
  const NodalLoad& load = spec_.loads[k];
  if (load.time.empty() || t <= load.time.front()) {
    return load.value.front();
  }
  if (t >= load.time.back()) {
    return load.value.back();
  }
  const auto hi = static_cast<std::size_t>(
      std::upper_bound(load.time.begin(), load.time.end(), t) - load.time.begin());
  const double w = (t - load.time[hi - 1]) / (load.time[hi] - load.time[hi - 1]);
  return load.value[hi - 1] + w * (load.value[hi] - load.value[hi - 1]);
}

AxialState Model::axial_state(const double t) const {
  require(has_motion(), "Model::axial_state", "t", t, "a model with an axial profile");
  const kin::AxialState s = spec_.profile->at(t);
  return spec_.quasi_static ? AxialState{s.L, 0.0, 0.0} : AxialState{s};
}

}  // namespace flexb::db
