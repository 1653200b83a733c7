// Verification of the spatial element beyond the element: a uniform cantilever clamped at the
// axis of a frame spinning at constant Ω about Z (hub radius 0), assembled here from the spatial
// element (a test-only assembly loop), its frozen frequencies against the published
// rotating-beam values (recomputed to 12 digits by their Frobenius series); and the assembled
// rigid-body load of a spinning, extruding beam against the Coriolis force of Newton's law.
//
// Reference values: the non-dimensional out-of-plane (flapwise) frequencies ω√(ρA L⁴/EI) of the
// uniform Euler–Bernoulli cantilever with zero hub radius, for the rotation parameter
// Ω√(ρA L⁴/EI) = 0 … 10 — the case of Wright, Smith, Thresher & Wang (1982, "Vibration modes of
// centrifugally stiffened beams", J. Appl. Mech. 49, Table 1) and Hodges & Rutkowski (1981,
// AIAA J. 19), who print them to 4 decimals. Computed here to 12 digits by their Frobenius power
// series (rotating_beam_frobenius.py beside this file, mpmath at 60 digits, the header there
// says how), an independent method (no finite elements). The four-decimal values as recalled
// agree with the series within half a unit of the fourth decimal except two, one unit off
// (Ω = 4 mode 2: 24.2733|49 recalled as 24.2734; Ω = 6 mode 3: 66.6839|14 recalled as 66.6840).
// The in-plane (lead-lag) frequencies of this axially rigid model obey ω_in² = ω_out² − Ω² (the
// centrifugal softening ρAΩ² y adds −Ω² to every eigenvalue).
#include "element_matrices/spatial_element.hpp"

#include "coordinate_transformation/coordinate_transformation.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/spatial_system.hpp"
#include "flexb_test_support.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "stability_analysis/frozen_modes.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace {

using flexb::elem::RigidBodyMotion;
using flexb::elem::SpatialKinematics;
using flexb::elem::SpatialMatrices;
using flexb::elem::spatial_dof;
using flexb::elem::spatial_element;
using flexb::la::Index;
using flexb::la::Matrix;
using flexb::la::Vector;

/// Out-of-plane frequencies (first three modes) for Ω = 0, 1, …, 10 (see the header).
constexpr std::array<std::array<double, 3>, 11> kReference{{
    {3.5160152685, 22.0344915647, 61.6972144135},
    {3.68164681396, 22.1810111506, 61.8417625872},
    {4.13731957303, 22.6149219565, 62.2731841057},
    {4.79727853236, 23.3202636743, 62.9849674807},
    {5.58500142088, 24.2733493944, 63.9667604931},
    {6.44954474857, 25.446080358, 65.2050405219},
    {7.36037301931, 26.8090816785, 66.6839143815},
    {8.29963692798, 28.33408302, 68.3859506864},
    {9.25683760051, 29.9953818916, 70.2929621856},
    {10.2256862792, 31.7705137269, 72.3866806692},
    {11.2023277622, 33.6403658542, 74.649294597},
}};
constexpr double kReferenceRounding = 5e-9;  // the series' 12 printed digits, with room

/// The global matrices of an assembled beam (node j has DOFs 4j + [y, z, Θ, Φ]; node 0, at the
/// root, is clamped and removed).
struct Assembled {
  Matrix M;
  Matrix C;
  Matrix K;
  Vector R;
};

/// Assembles n equal elements of a beam of length L protruding from the frame origin at the
/// rate L̇ (with L̈), with unit ρA and EI, in the frame motion mo. Only the free DOFs are kept.
Assembled assemble(const int n, const double L, const double L_dot, const double L_ddot,
                   const RigidBodyMotion& mo) {
  const Index size = Index{4} * n;
  Assembled a{flexb::la::zeros(size, size), flexb::la::zeros(size, size),
              flexb::la::zeros(size, size), flexb::la::zeros(size)};
  for (int i = 1; i <= n; ++i) {
    const double f = 1.0 - static_cast<double>(i - 1) / n;  // d_i = L f (3.5)
    const SpatialKinematics kin{L / n,          L_dot / n,      L_ddot / n, L * f,
                                L_dot * f,      L_ddot * f,     L - L * f,  L_dot - L_dot * f,
                                L_dot,          L_ddot};
    const SpatialMatrices e = spatial_element(kin, {1.0, 1.0, 1.0}, mo, {false, 0.0, i == n});
    for (Index r = 0; r < 8; ++r) {
      const Index first = Index{4} * (i - 2);  // global free index of node i−1's first DOF
      const Index gr = first + r;
      if (gr < 0) {
        continue;
      }
      a.R(gr) += e.r_eq(r);
      for (Index c = 0; c < 8; ++c) {
        const Index gc = first + c;
        if (gc < 0) {
          continue;
        }
        a.M(gr, gc) += e.m(r, c);
        a.C(gr, gc) += e.c_eq(r, c);
        a.K(gr, gc) += e.k_eq(r, c);
      }
    }
  }
  return a;
}

/// The DOFs of one bending plane (0: y, Θ; 1: z, Φ) among the free DOFs.
std::vector<Index> plane_dofs(const int n, const int plane) {
  std::vector<Index> dofs;
  for (int node = 1; node <= n; ++node) {
    for (const int j : {0, 1}) {
      dofs.push_back(4 * (node - 1) + spatial_dof(plane, j));
    }
  }
  return dofs;
}

Matrix sub(const Matrix& a, const std::vector<Index>& r, const std::vector<Index>& c) {
  Matrix s = flexb::la::zeros(static_cast<Index>(r.size()), static_cast<Index>(c.size()));
  for (std::size_t i = 0; i < r.size(); ++i) {
    for (std::size_t j = 0; j < c.size(); ++j) {
      s(static_cast<Index>(i), static_cast<Index>(j)) = a(r[i], c[j]);
    }
  }
  return s;
}

/// The frozen eigenvalues λ = ω² of one plane of the cantilever spinning at Ω about Z.
Vector plane_eigenvalues(const int n, const double spin, const int plane) {
  RigidBodyMotion mo;
  mo.omega = {0.0, 0.0, spin};
  const Assembled a = assemble(n, 1.0, 0.0, 0.0, mo);
  const std::vector<Index> p = plane_dofs(n, plane);
  const auto eig = flexb::la::symmetric_generalized_eigen(sub(a.K, p, p), sub(a.M, p, p));
  EXPECT_EQ(eig.status, flexb::la::Status::success);
  return eig.eigenvalues;
}

// @req R-SPATEL-8
// The constant-length cantilever spinning at Ω about Z with 12 elements: the out-of-plane
// frequencies against the Frobenius-series values for Ω = 0 … 10, first three modes. Tolerance:
// the reference's rounding (5e-9) plus the mesh's own h⁴ error, estimated by Richardson from 12 and 24
// elements as (16/15)|ω12 − ω24| and allowed twice over; the observed order from 6, 12, 24
// elements is ≥ 3.8 for the third mode (h⁴ convergence of Hermite cubics). The in-plane
// frequencies are √(ω_out² − Ω²) to solver round-off, hence against √(reference² − Ω²) with the
// rounding propagated (× ω_out/ω_in). No damping, no Coriolis coupling (ω_x = 0): C_eq = 0 and
// the y–z blocks of K_eq and M vanish.
TEST(RotatingCantilever, FrequenciesMatchPublishedRotatingBeamValues) {
  for (std::size_t s = 0; s < kReference.size(); ++s) {
    const auto spin = static_cast<double>(s);
    const Vector out12 = plane_eigenvalues(12, spin, 1);
    const Vector out24 = plane_eigenvalues(24, spin, 1);
    const Vector out6 = plane_eigenvalues(6, spin, 1);
    const Vector in12 = plane_eigenvalues(12, spin, 0);
    for (Index k = 0; k < 3; ++k) {
      const double reference = kReference[s][static_cast<std::size_t>(k)];
      const double w12 = std::sqrt(out12(k));
      const double w24 = std::sqrt(out24(k));
      const double mesh_error = 16.0 / 15.0 * std::abs(w12 - w24);
      EXPECT_TRUE(flexb::testing::near(w12, reference, 0.0, kReferenceRounding + 2.0 * mesh_error))
          << "Omega " << spin << " mode " << k + 1 << " mesh error " << mesh_error;
      EXPECT_TRUE(flexb::testing::near(in12(k), out12(k) - spin * spin,
                                       flexb::testing::kSolverRoundOff))
          << "Omega " << spin << " mode " << k + 1;
      const double w_in = std::sqrt(reference * reference - spin * spin);
      EXPECT_TRUE(flexb::testing::near(std::sqrt(in12(k)), w_in, 0.0,
                                       (kReferenceRounding + 2.0 * mesh_error) * reference / w_in));
      if (k == 2) {
        const double order = flexb::testing::observed_order(std::abs(std::sqrt(out6(k)) - w24),
                                                            mesh_error * 15.0 / 16.0, 2.0);
        EXPECT_GE(order, 3.8) << "Omega " << spin;
      }
    }
  }
  RigidBodyMotion mo;
  mo.omega = {0.0, 0.0, 7.0};
  const Assembled a = assemble(12, 1.0, 0.0, 0.0, mo);
  EXPECT_EQ(flexb::la::max_abs(a.C), 0.0);
  const std::vector<Index> y = plane_dofs(12, 0);
  const std::vector<Index> z = plane_dofs(12, 1);
  EXPECT_EQ(flexb::la::max_abs(sub(a.K, y, z)), 0.0);
  EXPECT_EQ(flexb::la::max_abs(sub(a.M, y, z)), 0.0);
}

// @req R-SPAT-4
// The same cantilever through the spatial system and `flexb modes`' frozen modes
// (dyn::SpatialBeamSystem of a 12-element model with unit ρA, EI_z = EI_y, L = 1 m, its frame
// spinning at a constant Ω about Z, stab::frozen_modes of the first-order problem): the planes
// stay apart, and the y (in-plane) and z (out-of-plane) frequencies are those of the check
// above (this file's own assembly, verified there against the published values) for
// Ω = 0 … 10, to 1e-9 relative (the first-order eigen-solve against the symmetric one, a
// spectrum of ω_24/ω_1 ≈ 1e3 at Ω = 0: ε·1e6), and the first three out-of-plane within 2e-4 of
// the published values (the 12-element mesh error, which the check above bounds by Richardson:
// measured 1.24e-4 relative for mode 3 at Ω = 0, falling to 1.0e-4 at Ω = 10; modes 1, 2 below).
TEST(RotatingCantilever, FrozenModesOfTheSpatialSystemAreTheCheckedFrequencies) {
  flexb::db::ModelSpec spec = flexb::db::protruding_beam_spec(12, 1.0, 1.0);
  spec.profile = flexb::kin::polynomial(1.0, 0.0, 0.0);
  spec.effects = flexb::db::implied_effects(spec);
  for (std::size_t s = 0; s < kReference.size(); ++s) {
    const auto spin = static_cast<double>(s);
    const flexb::frames::AngleProfile still = flexb::frames::constant_rate(0.0, 0.0);
    const flexb::frames::AngleProfiles angles{still, still,
                                              flexb::frames::constant_rate(0.0, spin)};
    const flexb::dyn::SpatialBeamSystem system(flexb::db::Model(spec), {1.0}, angles);
    flexb::dyn::SystemMatrices m;
    ASSERT_TRUE(system.assemble(flexb::db::AxialState{1.0, 0.0, 0.0},
                                flexb::stab::frozen_motion(angles, 0.0), m)
                    .formed());
    const flexb::stab::FrozenModes f = flexb::stab::frozen_modes(m, flexb::stab::plane_dofs(system));
    ASSERT_EQ(f.status, flexb::la::Status::success);
    EXPECT_TRUE(f.decoupled);
    std::array<std::vector<double>, 2> w;
    for (const flexb::stab::FrozenMode& mode : f.modes) {
      w[mode.plane == flexb::stab::ModePlane::y ? 0 : 1].push_back(mode.omega);
    }
    for (const int plane : {0, 1}) {
      const Vector expected = plane_eigenvalues(12, spin, plane);
      ASSERT_EQ(static_cast<Index>(w[static_cast<std::size_t>(plane)].size()), expected.size());
      for (Index k = 0; k < expected.size(); ++k) {
        EXPECT_TRUE(flexb::testing::near(w[static_cast<std::size_t>(plane)][static_cast<std::size_t>(k)],
                                         std::sqrt(expected(k)), 1e-9))
            << "Omega " << spin << " plane " << plane << " mode " << k + 1;
      }
    }
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_TRUE(flexb::testing::near(w[1][k], kReference[s][k], 2e-4)) << "Omega " << spin;
    }
  }
}

// @req R-SPATEL-9
// The assembled rigid-body load of a beam extruding at constant L̇ from the axis of a frame
// spinning at constant ω_z: by Newton's law in the rotating frame the only transverse rigid-body
// force on the material (which moves along X at L̇) is the Coriolis force −2ρAω_zL̇ per length in
// y, so R_eq is its consistent load: q l at interior y DOFs, q l/2 and −q l²/12 at the tip's y and
// Θ, zero in z. With the element's axial component read as ḋ_i (as (6.20) prints it) instead of
// L̇, the interior y loads come out as −ρAω_z(L̇ + ḋ_i) l, which this test rejects. A uniform
// translation V (Galilean) adds no load. Tolerance: round-off of the assembly (kRoundOff ×
// the largest load).
TEST(RotatingCantilever, AssembledRigidBodyLoadIsTheCoriolisForce) {
  const int n = 4;
  const double L = 0.8;
  const double L_dot = 0.3;
  const double wz = 1.7;
  RigidBodyMotion mo;
  mo.omega = {0.0, 0.0, wz};
  const Assembled a = assemble(n, L, L_dot, 0.0, mo);
  const double q = -2.0 * wz * L_dot;  // ρA = 1
  const double l = L / n;
  Vector expected = flexb::la::zeros(Index{4} * n);
  for (int node = 1; node <= n; ++node) {
    const Index y = 4 * (node - 1) + spatial_dof(0, 0);
    const Index th = 4 * (node - 1) + spatial_dof(0, 1);
    expected(y) = node < n ? q * l : 0.5 * q * l;
    expected(th) = node < n ? 0.0 : -q * l * l / 12.0;
  }
  const double tol = flexb::testing::kRoundOff * std::abs(q) * l;
  for (Index i = 0; i < expected.size(); ++i) {
    EXPECT_TRUE(flexb::testing::near(a.R(i), expected(i), 0.0, tol)) << "DOF " << i;
  }
  RigidBodyMotion translating;
  translating.V = {0.4, -0.6, 0.9};
  const Assembled b = assemble(n, L, L_dot, 0.0, translating);
  EXPECT_LT(flexb::la::max_abs(b.R), flexb::testing::kRoundOff);
}

}  // namespace
