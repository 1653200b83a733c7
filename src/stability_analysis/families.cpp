#include "stability_analysis/families.hpp"

#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "element_matrices/element_matrices.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace flexb::stab {
namespace {

void check_scales(const char* where, const double rho_A, const double EI) {
  require_positive(where, "rho_A", rho_A, "kg/m");
  require_positive(where, "EI", EI, "N m^2");
}

double sign_of(const Direction d) { return d == Direction::extrusion ? 1.0 : -1.0; }

}  // namespace

FrozenFamily fixed_length_family(const dyn::BeamSystem& system, const double L,
                                 const Direction direction, const double L_ddot,
                                 const double rho_A, const double EI) {
  const char* where = "fixed_length_family";
  require_positive(where, "L", L, "m");
  require_finite(where, "L_ddot", L_ddot);
  check_scales(where, rho_A, EI);
  const double speed = std::sqrt(EI / rho_A) / L;  // L̇ per unit U, m/s
  const double s = sign_of(direction);
  return [system, L, L_ddot, speed, s](const double U, dyn::SystemMatrices& out) {
    require_finite("fixed_length_family", "U", U);
    (void)system.assemble(db::AxialState{L, s * U * speed, L_ddot}, out);
  };
}

FrozenFamily fixed_velocity_family(const dyn::BeamSystem& system, const double v,
                                   const double L_ddot, const double rho_A, const double EI) {
  const char* where = "fixed_velocity_family";
  require(std::isfinite(v) && v != 0.0, where, "v", v, "a finite non-zero velocity in m/s");
  require_finite(where, "L_ddot", L_ddot);
  check_scales(where, rho_A, EI);
  const double length_per_U = std::sqrt(EI / rho_A) / std::abs(v);  // m
  return [system, v, L_ddot, length_per_U](const double U, dyn::SystemMatrices& out) {
    require_positive("fixed_velocity_family", "U", U);
    (void)system.assemble(db::AxialState{U * length_per_U, v, L_ddot}, out);
  };
}

FrozenFamily parabolic_family(const dyn::BeamSystem& system, const double L, const double rho_A,
                              const double EI) {
  const char* where = "parabolic_family";
  require_positive(where, "L", L, "m");
  check_scales(where, rho_A, EI);
  const double speed = std::sqrt(EI / rho_A) / L;
  return [system, L, speed](const double U, dyn::SystemMatrices& out) {
    require_finite("parabolic_family", "U", U);
    const double L_dot = U * speed;
    (void)system.assemble(db::AxialState{L, L_dot, -L_dot * L_dot / L}, out);
  };
}

la::Vector null_vector(const la::Matrix& K) {
  const la::GeneralEigenResult r = la::general_eigen(K, true);
  if (r.status != la::Status::success) {
    return {};
  }
  la::Index best = 0;
  for (la::Index i = 1; i < r.eigenvalues.size(); ++i) {
    if (std::abs(r.eigenvalues(i)) < std::abs(r.eigenvalues(best))) {
      best = i;
    }
  }
  // The eigenvalue nearest zero of a real matrix is real here (a simple root of det K); its
  // eigenvector is real up to a complex factor, removed by dividing by its largest component.
  const la::ComplexVector v = r.eigenvectors.col(best);
  la::Index big = 0;
  for (la::Index i = 1; i < v.size(); ++i) {
    if (std::abs(v(i)) > std::abs(v(big))) {
      big = i;
    }
  }
  la::Vector s(v.size());
  for (la::Index i = 0; i < v.size(); ++i) {
    s(i) = (v(i) / v(big)).real();
  }
  return s;
}

std::vector<SimilarityPair> similarity_pairs(const FrozenFamily& parabolic, const double U_max,
                                             const int n_samples, const double tolerance) {
  require_positive("similarity_pairs", "U_max", U_max);
  const std::vector<double> roots =
      static_critical_values(parabolic, 0.0, U_max, n_samples, tolerance);
  std::vector<SimilarityPair> pairs;
  dyn::SystemMatrices sys;
  for (const double U : roots) {
    parabolic(U, sys);
    pairs.push_back({U, null_vector(sys.K)});
  }
  return pairs;
}

SimilarityPair first_similarity_pair(const dyn::BeamSystem& system, const double L,
                                     const double rho_A, const double EI) {
  const FrozenFamily family = parabolic_family(system, L, rho_A, EI);
  // U_1 → π from above or below within a few per cent for every mesh (Table 5.10: 3.16 with
  // four elements); 3π bounds the search below U_2.
  const std::vector<SimilarityPair> pairs =
      similarity_pairs(family, 0.8 * 3.0 * std::numbers::pi, 60, 1e-12);
  if (pairs.empty()) {
    throw std::runtime_error("first_similarity_pair: no U_1 below 2.4π");
  }
  return pairs.front();
}

FrozenFamily pipe_family(const PipeSpec& spec) {
  const char* where = "pipe_family";
  require(spec.beta > 0.0 && spec.beta < 1.0, where, "beta", spec.beta, "a ratio in (0, 1)");
  require(spec.n_elements >= 1, where, "n_elements", spec.n_elements, "at least 1");
  require_positive(where, "length", spec.length, "m");
  require_positive(where, "EI", spec.EI, "N m^2");
  require_positive(where, "mass_per_length", spec.mass_per_length, "kg/m");
  const int n = spec.n_elements;
  const la::Index n_all = 2 * (la::Index{n} + 1);
  // Free-DOF numbering over the nodes 0 … n with the supports removed.
  std::vector<la::Index> free(static_cast<std::size_t>(n_all));
  std::vector<bool> constrained(static_cast<std::size_t>(n_all), false);
  constrained[0] = true;                                   // y at the root
  constrained[static_cast<std::size_t>(n_all - 2)] =
      spec.supports != PipeSupports::clamped_free;         // y at the far end
  constrained[1] = spec.supports != PipeSupports::pinned_pinned;  // θ at the root
  constrained[static_cast<std::size_t>(n_all - 1)] = spec.supports == PipeSupports::clamped_clamped;
  la::Index n_free = 0;
  for (la::Index i = 0; i < n_all; ++i) {
    free[static_cast<std::size_t>(i)] = constrained[static_cast<std::size_t>(i)] ? -1 : n_free++;
  }
  const double M = spec.beta * spec.mass_per_length;  // fluid, kg/m
  const double m = spec.mass_per_length - M;          // pipe, kg/m
  const double l = spec.length / n;
  const double speed = std::sqrt(spec.EI / M) / spec.length;  // v per unit U, m/s
  return [=](const double U, dyn::SystemMatrices& out) {
    require_finite("pipe_family", "U", U);
    const double v = U * speed;
    out.M = la::zeros(n_free, n_free);
    out.C = la::zeros(n_free, n_free);
    out.K = la::zeros(n_free, n_free);
    out.F = la::zeros(n_free);
    elem::ElementKinematics pipe_kin;
    pipe_kin.l = l;
    elem::ElementKinematics fluid_kin = pipe_kin;
    fluid_kin.d_dot = v;  // the fluid moves through the element (5.22), ḋ = v
    const elem::ElementMatrices pipe = elem::element_matrices(pipe_kin, {m, spec.EI}, {});
    for (int e = 0; e < n; ++e) {
      fluid_kin.d = spec.length - e * l;  // (5.22); enters k2 only, which is not formed
      const elem::ElementMatrices fluid = elem::element_matrices(fluid_kin, {M, 0.0}, {});
      const auto first = 2 * static_cast<std::size_t>(e);  // the element's first nodal DOF
      const std::array<la::Index, 4> dofs{free[first], free[first + 1], free[first + 2],
                                          free[first + 3]};
      la::scatter_add(out.M, pipe.m + fluid.m, dofs);
      la::scatter_add(out.C, pipe.c_eq + fluid.c_eq, dofs);  // C2 − C2ᵀ (5.23)
      la::scatter_add(out.K, pipe.k_eq + fluid.k_eq, dofs);  // K − K_f (5.24)
    }
    if (spec.supports == PipeSupports::clamped_free) {
      const la::Index y = free[static_cast<std::size_t>(n_all - 2)];
      const la::Index theta = free[static_cast<std::size_t>(n_all - 1)];
      out.C(y, y) += M * v;          // T1 (G.91), (G.93)
      out.K(y, theta) += M * v * v;  // T2 (G.92), (G.93)
    }
  };
}

Labelling pipe_labelling(const PipeSupports supports) {
  return supports == PipeSupports::clamped_free ? Labelling::eigenvalue : Labelling::mode;
}

}  // namespace flexb::stab
