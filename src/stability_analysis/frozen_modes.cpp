// Module: stability analysis — the frozen modes and the frozen family of the spatial beam
// (frozen_modes.hpp).
#include "stability_analysis/frozen_modes.hpp"

#include "contracts/contracts.hpp"
#include "coordinate_transformation/coordinate_transformation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace flexb::stab {

namespace {

void require_dofs(const char* where, const std::vector<la::Index>& dofs, const la::Index n) {
  for (const la::Index k : dofs) {
    require(k >= 0 && k < n, where, "dof", static_cast<double>(k),
            "an index of the system's DOFs in [0, " + std::to_string(n) + ")");
  }
}

/// The modes of one system (one plane, or the coupled system) labelled plane, appended to out.
la::Status add_modes(const dyn::SystemMatrices& system, const ModePlane plane, FrozenModes& out) {
  const FrozenSpectrum s = frozen_eigenvalues(system);
  if (s.status != la::Status::success) {
    return s.status;
  }
  for (const la::Complex& l : s.eigenvalues) {
    if (l.imag() > 0.0) {
      const double w = std::abs(l);
      out.modes.push_back({w, -l.real() / w, plane});
    } else if (l.imag() == 0.0) {
      out.real_eigenvalues.push_back(l.real());
    }
  }
  return la::Status::success;
}

}  // namespace

const char* to_string(const ModePlane plane) {
  switch (plane) {
    case ModePlane::y: return "y";
    case ModePlane::z: return "z";
    case ModePlane::coupled: return "coupled";
  }
  return "?";
}

PlaneDofs plane_dofs(const dyn::SpatialBeamSystem& system) {
  PlaneDofs p;
  for (int node = 0; node < system.model().n_nodes(); ++node) {
    for (const int c : {0, 1, 2, 3}) {
      const la::Index k = system.free_dof(dyn::SpatialBeamSystem::node_dof(node, c));
      if (k >= 0) {
        (c % 2 == 0 ? p.y : p.z).push_back(k);
      }
    }
  }
  std::ranges::sort(p.y);
  std::ranges::sort(p.z);
  return p;
}

dyn::SystemMatrices restrict_to(const dyn::SystemMatrices& system,
                                const std::vector<la::Index>& dofs) {
  require_dofs("restrict_to", dofs, system.M.rows());
  const auto n = static_cast<la::Index>(dofs.size());
  dyn::SystemMatrices out{la::zeros(n, n), la::zeros(n, n), la::zeros(n, n), la::zeros(n)};
  for (la::Index i = 0; i < n; ++i) {
    const la::Index r = dofs[static_cast<std::size_t>(i)];
    out.F(i) = system.F.size() > r ? system.F(r) : 0.0;
    for (la::Index j = 0; j < n; ++j) {
      const la::Index c = dofs[static_cast<std::size_t>(j)];
      out.M(i, j) = system.M(r, c);
      out.C(i, j) = system.C(r, c);
      out.K(i, j) = system.K(r, c);
    }
  }
  return out;
}

bool planes_decouple(const dyn::SystemMatrices& system, const PlaneDofs& planes) {
  const la::Index n = system.M.rows();
  require_dofs("planes_decouple", planes.y, n);
  require_dofs("planes_decouple", planes.z, n);
  for (const la::Index a : planes.y) {
    for (const la::Index b : planes.z) {
      for (const la::Matrix* m : {&system.M, &system.C, &system.K}) {
        if ((*m)(a, b) != 0.0 || (*m)(b, a) != 0.0) {
          return false;
        }
      }
    }
  }
  return true;
}

FrozenModes frozen_modes(const dyn::SystemMatrices& system, const PlaneDofs& planes) {
  FrozenModes out;
  out.decoupled = planes_decouple(system, planes);
  if (out.decoupled) {
    out.status = add_modes(restrict_to(system, planes.y), ModePlane::y, out);
    if (out.status == la::Status::success) {
      out.status = add_modes(restrict_to(system, planes.z), ModePlane::z, out);
    }
  } else {
    out.status = add_modes(system, ModePlane::coupled, out);
  }
  std::ranges::stable_sort(out.modes, [](const FrozenMode& a, const FrozenMode& b) {
    return a.omega < b.omega;
  });
  std::ranges::sort(out.real_eigenvalues);
  return out;
}

elem::RigidBodyMotion frozen_motion(const frames::AngleProfiles& angles, const double t) {
  const frames::FrameMotion f =
      frames::frame_motion(angles, la::Vector3::Zero(), la::Vector3::Zero(), t);
  elem::RigidBodyMotion motion;
  for (std::size_t i = 0; i < 3; ++i) {
    motion.omega[i] = f.omega(static_cast<la::Index>(i));
    motion.omega_dot[i] = f.omega_dot(static_cast<la::Index>(i));
  }
  return motion;
}

FrozenFamily spatial_fixed_length_family(const dyn::SpatialBeamSystem& system, const double L,
                                         const Direction direction, const double L_ddot,
                                         const elem::RigidBodyMotion& motion, const double rho_A,
                                         const double EI) {
  const char* where = "spatial_fixed_length_family";
  require_positive(where, "L", L, "m");
  require_finite(where, "L_ddot", L_ddot);
  require_positive(where, "rho_A", rho_A, "kg/m");
  require_positive(where, "EI", EI, "N m^2");
  const double speed = std::sqrt(EI / rho_A) / L;  // L̇ per unit U, m/s (5.12)
  const double s = direction == Direction::extrusion ? 1.0 : -1.0;
  return [system, L, L_ddot, motion, speed, s](const double U, dyn::SystemMatrices& out) {
    require_finite("spatial_fixed_length_family", "U", U);
    (void)system.assemble(db::AxialState{L, s * U * speed, L_ddot}, motion, out);
  };
}

FrozenFamily restricted_family(FrozenFamily family, std::vector<la::Index> dofs) {
  require(!dofs.empty(), "restricted_family", "dofs.size()", 0.0, "at least one DOF");
  return [family = std::move(family), dofs = std::move(dofs)](const double U,
                                                              dyn::SystemMatrices& out) {
    dyn::SystemMatrices full;
    family(U, full);
    out = restrict_to(full, dofs);
  };
}

}  // namespace flexb::stab
