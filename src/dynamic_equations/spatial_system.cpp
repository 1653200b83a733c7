// Module: dynamic equations — assembly of the spatial beam's system equations (spatial_system.hpp).
#include "dynamic_equations/spatial_system.hpp"

#include "contracts/contracts.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "element_matrices/spatial_element.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace flexb::dyn {

namespace {

constexpr const char* kWhere = "SpatialBeamSystem";

/// True for a stationary region (the envelope): no length or distance rate, no axial load.
bool is_stationary(const db::RegionSpec& r) {
  return r.length_per_L == 0.0 && r.distance_per_L == 0.0 && r.material_speed == 0.0 &&
         !r.carries_axial_load;
}

void check_regions(const db::Model& model) {
  for (const db::RegionSpec& r : model.regions()) {
    require(r.distance_per_L == 1.0 || is_stationary(r), kWhere, "region " + r.name, 1.0,
            "a region moving with the tip (distance_per_L = 1) or a stationary one (the "
            "envelope)");
  }
  for (const db::Element& el : model.elements()) {
    const db::RegionSpec& r = model.regions()[static_cast<std::size_t>(el.region)];
    if (is_stationary(r) && el.local_index == 0) {
      require(el.nodes[0] == model.spec().root_node, kWhere, "region " + r.name, el.nodes[0],
              "a stationary region that starts at the root node");
    }
  }
}

void check(const db::Model& model, const std::vector<double>& EI_y) {
  require(EI_y.size() == model.regions().size(), kWhere, "EI_y.size()",
          static_cast<double>(EI_y.size()), "one EI_y per region of the model");
  for (const double v : EI_y) {
    require(std::isfinite(v) && v >= 0.0, kWhere, "EI_y", v, "a finite value >= 0 N m^2");
  }
  const db::Effects& e = model.effects();
  require(!e.transverse_loads && !e.transverse_field, kWhere, "effects", 1.0,
          "no transverse loads or field in a spatial model");
  for (const db::Element& el : model.elements()) {
    require(!el.is_left_tip_element, kWhere, "tip_node", model.tip_node(),
            "a tip mass at a right element end");
  }
  check_regions(model);
}

/// The model of the z plane: every region's EI replaced by its EI_y.
db::ModelSpec z_plane_spec(const db::Model& model, const std::vector<double>& EI_y) {
  db::ModelSpec zs = model.spec();
  for (std::size_t r = 0; r < zs.regions.size(); ++r) {
    zs.regions[r].EI = EI_y[r];
  }
  return zs;
}

}  // namespace

SpatialBeamSystem::SpatialBeamSystem(db::Model model, std::vector<double> EI_y,
                                     std::optional<frames::AngleProfiles> rotation)
    : model_(std::move(model)), EI_y_(std::move(EI_y)), rotation_(rotation) {
  check(model_, EI_y_);
  require(!rotation_ || !model_.effects().rotation, kWhere, "rotation", 1.0,
          "either the model's rotation about Z or a spatial rotation, not both");
  for (const db::RegionSpec& r : model_.regions()) {
    stationary_.push_back(is_stationary(r));
  }
  for (int e = 0; e < model_.n_elements() && root_element_ < 0; ++e) {
    const db::Element& el = model_.elements()[static_cast<std::size_t>(e)];
    if (el.nodes[0] == model_.spec().root_node && !stationary_[static_cast<std::size_t>(el.region)]) {
      root_element_ = e;
    }
  }
  require(root_element_ >= 0, kWhere, "root_node", model_.spec().root_node,
          "the left node of an element of the moving beam");
  std::vector<bool> fixed(static_cast<std::size_t>(4 * model_.n_nodes()), false);
  for (const la::Index k : model_.constrained_dofs()) {  // planar DOF 2·node + dof
    const auto node = static_cast<int>(k / 2);
    const int first = k % 2 == 0 ? 0 : 2;  // deflection → y, z; slope → Θ, Φ
    fixed[static_cast<std::size_t>(node_dof(node, first))] = true;
    fixed[static_cast<std::size_t>(node_dof(node, first + 1))] = true;
  }
  free_of_.assign(fixed.size(), -1);
  for (std::size_t k = 0; k < fixed.size(); ++k) {
    if (!fixed[k]) {
      free_of_[k] = n_free_++;
    }
  }
  for (const db::Element& el : model_.elements()) {
    std::array<la::Index, 8> d{};
    for (std::size_t node = 0; node < 2; ++node) {
      for (std::size_t c = 0; c < 4; ++c) {
        const la::Index k = node_dof(el.nodes[node], static_cast<int>(c));
        d[4 * node + c] = free_of_[static_cast<std::size_t>(k)];
      }
    }
    dofs_.push_back(d);
    for (const la::Index a : d) {
      for (const la::Index b : d) {
        if (a >= 0 && b >= 0) {
          bandwidth_ = std::max(bandwidth_, a > b ? a - b : b - a);
        }
      }
    }
  }
  for (int node = 0; node < model_.n_nodes(); ++node) {
    for (int dof = 0; dof < 2; ++dof) {
      if (model_.free_dof(model_.node_dof(node, dof)) >= 0) {
        plane_dof_.push_back({free_of_[static_cast<std::size_t>(node_dof(node, 2 * dof))],
                              free_of_[static_cast<std::size_t>(node_dof(node, 2 * dof + 1))]});
        z_sign_.push_back(dof == 0 ? 1.0 : -1.0);  // (6.3): Φ = −z_x
      }
    }
  }
  if (model_.effects().physical_damping) {
    plane_y_.emplace(model_);
    plane_z_.emplace(db::Model(z_plane_spec(model_, EI_y_)));
  }
}

la::Index SpatialBeamSystem::node_dof(const int node, const int component) {
  require(node >= 0 && component >= 0 && component < 4, kWhere, "component", component,
          "0 (y), 1 (z), 2 (Theta) or 3 (Phi) of a node >= 0");
  return 4 * la::Index{node} + component;
}

la::Index SpatialBeamSystem::free_dof(const la::Index unconstrained) const {
  require(unconstrained >= 0 && unconstrained < static_cast<la::Index>(free_of_.size()), kWhere,
          "unconstrained", static_cast<double>(unconstrained), "an index in [0, 4 n_nodes)");
  return free_of_[static_cast<std::size_t>(unconstrained)];
}

FormResult SpatialBeamSystem::matrices(const double t, SystemMatrices& out) const {
  if (!rotation_) {
    return assemble(model_.axial_state(t), model_.rotation_state(t), out);
  }
  const frames::FrameMotion f =
      frames::frame_motion(*rotation_, la::Vector3::Zero(), la::Vector3::Zero(), t);
  elem::RigidBodyMotion motion;
  for (std::size_t i = 0; i < 3; ++i) {
    motion.omega[i] = f.omega(static_cast<la::Index>(i));
    motion.omega_dot[i] = f.omega_dot(static_cast<la::Index>(i));
  }
  return assemble(model_.axial_state(t), motion, out);
}

FormResult SpatialBeamSystem::assemble(const db::AxialState& s, const db::RotationState& r,
                                       SystemMatrices& out) const {
  elem::RigidBodyMotion motion;
  motion.omega = {0.0, 0.0, r.omega};
  motion.omega_dot = {0.0, 0.0, r.omega_dot};
  return assemble(s, motion, out);
}

elem::SpatialKinematics SpatialBeamSystem::spatial_kinematics(
    const int e, const db::AxialState& s, const elem::ElementKinematics& root) const {
  const elem::ElementKinematics k = model_.kinematics(e, s);
  const db::Element& el = model_.elements()[static_cast<std::size_t>(e)];
  if (stationary_[static_cast<std::size_t>(el.region)]) {
    // The envelope: X0 = j l from the root, its material at rest, d to its own free end.
    const db::RegionSpec& r = model_.regions()[static_cast<std::size_t>(el.region)];
    const double X0 = el.local_index * k.l;
    return {k.l, 0.0, 0.0, (r.n_elements - el.local_index) * k.l, 0.0, 0.0, X0, 0.0, 0.0,
            k.L_ddot};
  }
  return {k.l,   k.l_dot,   k.l_ddot, k.d,          k.d_dot,
          k.d_ddot, root.d - k.d, root.d_dot - k.d_dot, root.d_dot, k.L_ddot};
}

FormResult SpatialBeamSystem::assemble(const db::AxialState& s,
                                       const elem::RigidBodyMotion& motion,
                                       SystemMatrices& out) const {
  const la::Index n = n_free_;
  for (la::Matrix* a : {&out.M, &out.C, &out.K}) {
    a->resize(n, n);
    a->setZero();
  }
  out.F.resize(n);
  out.F.setZero();
  // Speed (NFR-SPAT-3): only the four matrices the equation needs, in one pass per element.
  const elem::ElementKinematics root = model_.kinematics(root_element_, s);  // X_t = d(root)
  elem::SpatialStepMatrices em;
  for (int e = 0; e < model_.n_elements(); ++e) {
    const db::Element& el = model_.elements()[static_cast<std::size_t>(e)];
    const bool stationary = stationary_[static_cast<std::size_t>(el.region)];
    const elem::ElementProperties p = model_.properties(e);
    const elem::ElementTerms terms = model_.terms(e, s.L_ddot);
    elem::spatial_step_matrices(spatial_kinematics(e, s, root),
                          {p.rho_A, EI_y_[static_cast<std::size_t>(el.region)], p.EI}, motion,
                          {terms.axial_load, stationary ? 0.0 : terms.tip_mass,
                           terms.tip_mass_at_right_node},
                          em);
    scatter(dofs_[static_cast<std::size_t>(e)], em, out);
  }
  return plane_y_ ? add_damping(s, out) : FormResult{};
}

FormResult SpatialBeamSystem::add_damping(const db::AxialState& s, SystemMatrices& out) const {
  SystemParts py;
  SystemParts pz;
  if (plane_y_->assemble_parts(s, true, py).status != la::Status::success ||
      plane_z_->assemble_parts(s, true, pz).status != la::Status::success) {
    return {FormStatus::numerical_failure,
            "the eigen-solve for a plane's Rayleigh damping C_p failed"};
  }
  for (std::size_t i = 0; i < plane_dof_.size(); ++i) {
    for (std::size_t j = 0; j < plane_dof_.size(); ++j) {
      const auto pi = static_cast<la::Index>(i);
      const auto pj = static_cast<la::Index>(j);
      out.C(plane_dof_[i][0], plane_dof_[j][0]) += py.C_p(pi, pj);
      out.C(plane_dof_[i][1], plane_dof_[j][1]) += z_sign_[i] * z_sign_[j] * pz.C_p(pi, pj);
    }
  }
  return {};
}

void SpatialBeamSystem::scatter(const std::array<la::Index, 8>& d,
                                const elem::SpatialStepMatrices& em, SystemMatrices& out) {
  if (std::adjacent_find(d.begin(), d.end(), [](const la::Index a, const la::Index b) {
        return a < 0 || b != a + 1;
      }) == d.end()) {  // eight consecutive free DOFs: one block each (the same sums)
    out.M.block<8, 8>(d[0], d[0]) += em.m;
    out.C.block<8, 8>(d[0], d[0]) += em.c_eq;
    out.K.block<8, 8>(d[0], d[0]) += em.k_eq;
    out.F.segment<8>(d[0]) += em.r_eq;
    return;
  }
  for (std::size_t i = 0; i < 8; ++i) {
    if (d[i] < 0) {
      continue;
    }
    const auto ii = static_cast<la::Index>(i);
    out.F(d[i]) += em.r_eq(ii);
    for (std::size_t j = 0; j < 8; ++j) {
      if (d[j] >= 0) {
        const auto jj = static_cast<la::Index>(j);
        out.M(d[i], d[j]) += em.m(ii, jj);
        out.C(d[i], d[j]) += em.c_eq(ii, jj);
        out.K(d[i], d[j]) += em.k_eq(ii, jj);
      }
    }
  }
}

la::Vector SpatialBeamSystem::tip_load_shape(const double L, const double y_tip,
                                             const double z_tip) const {
  const db::Model mz(z_plane_spec(model_, EI_y_));
  const la::Vector y = dyn::tip_load_shape(model_, L, y_tip);
  const la::Vector z = dyn::tip_load_shape(mz, L, z_tip);
  if (y.size() == 0 || z.size() == 0) {
    return {};
  }
  la::Vector out = la::zeros(n_free_);
  for (int node = 0; node < model_.n_nodes(); ++node) {
    for (int dof = 0; dof < 2; ++dof) {
      const la::Index k = model_.free_dof(model_.node_dof(node, dof));
      if (k < 0) {
        continue;
      }
      const double sign = dof == 0 ? 1.0 : -1.0;  // (6.3): Φ = −z_x
      out(free_of_[static_cast<std::size_t>(node_dof(node, 2 * dof))]) = y(k);
      out(free_of_[static_cast<std::size_t>(node_dof(node, 2 * dof + 1))]) = sign * z(k);
    }
  }
  return out;
}

}  // namespace flexb::dyn
