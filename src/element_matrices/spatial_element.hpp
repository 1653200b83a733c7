// Module: element matrices — the spatial variable-domain element of Ch. 6 (same secret as
// element_matrices.hpp: the element formulation, the quadrature of the integral definitions and
// the chain rule for the total time derivatives).
//
// Element coordinate convention (the contract):
//   x ∈ [0, l] from the element's left node (nearer the root) along the system-fixed X axis;
//   nodal vector {χ} = [y1, z1, Θ1, Φ1, y2, z2, Θ2, Φ2] (6.6), 0-based indices 0..7.
//   y bends in the xy plane with Θ = y_x (3.16); z bends in the xz plane with the shape functions
//   (6.3), N_z = [φ1, −lφ2, φ3, −lφ4], so Φ = −z_x (a right-handed rotation about y).
//   X0 is the left node's X coordinate (distance from the frame origin), d the distance from the
//   left node to the tip (3.5); the material moves through the element at ḋ (3.4) and along X at
//   the axial speed s = L̇ (0 for an envelope beam, whose material does not move).
//   The frame XYZ rotates at ω and its origin moves at V (XYZ components, (6.15), (6.16));
//   a_x is the origin's absolute acceleration along X (the "V̇_x" of (6.49), (6.53)).
//
// Derived from the Lagrangian (6.20)–(6.22), (6.36), (6.45), (6.50), with P = X0 + x,
// f_y = V_y + Pω_z, f_z = V_z − Pω_y, a = s + V_x, B = Ṅ + ḋN' for each plane (per length):
//   ½|V|² ∋ ½(B_yχ + N_yχ̇)² + ½(B_zχ + N_zχ̇)² + ½(ω_x² + ω_z²)y² + ½(ω_x² + ω_y²)z² − ω_yω_z yz
//          + ω_x[(z_t + ḋz_x)y − (y_t + ḋy_x)z] + f_y u_y + f_z u_z + (ω_x f_z − aω_z) y
//          + (aω_y − ω_x f_y) z,
// which gives the matrices below (integrals over the element, plus the tip-mass point terms
// (6.37)–(6.44) at x = l with weight m̂ for the tip element):
//   m  = ∫ρA (N_yᵀN_y + N_zᵀN_z)                                   (6.23), (6.37)
//   k1 = ∫ρA (B_yᵀB_y + B_zᵀB_z),  c2 = ∫ρA (N_yᵀB_y + N_zᵀB_z), c1 = c2ᵀ  (6.24)–(6.26)
//   k3 = ∫ρA ((ω_x² + ω_z²)N_yᵀN_y + (ω_x² + ω_y²)N_zᵀN_z)           (6.27), (6.38)
//   k6 = ∫2ρA ḋ ω_x (N_z'ᵀN_y − N_y'ᵀN_z)                            (6.28), (6.39)
//   k7 = ∫2ρA ω_x (Ṅ_zᵀN_y − Ṅ_yᵀN_z)                                (6.29), (6.40)
//   c3 = ∫2ρA ω_x (N_zᵀN_y − N_yᵀN_z)  (skew)                        (6.30), (6.41)
//   k8 = ∫2ρA ω_y ω_z N_yᵀN_z                                         (6.31), (6.42)
//   r1 = ∫ρA (f_y B_yᵀ + (ω_x f_z − aω_z) N_yᵀ + f_z B_zᵀ + (aω_y − ω_x f_y) N_zᵀ)  (6.32), (6.43)
//   r2 = ∫ρA (f_y N_yᵀ + f_z N_zᵀ)                                    (6.33), (6.44)
//   k  = ∫(EI_z N_y''ᵀN_y'' + EI_y N_z''ᵀN_z'')                        (6.47)
//   k2, k4, k5 = ∫F (N_y'ᵀN_y' + N_z'ᵀN_z') with F = L̈(ρA(d − x) + m̂), a_x(ρA(d − x) + m̂),
//   (ω_y² + ω_z²)(m̂ X_t + ½ρA(X_t² − P²)), X_t = X0 + d the tip's X     (6.52)–(6.54)
// (here Nᵀ N denotes the column-times-row product). Lagrange's equations (6.58) give
//   m χ̈ + c_eq χ̇ + k_eq χ = r_eq                                       (6.59)
//   c_eq = ṁ + c2 − c2ᵀ + c3
//   k_eq = k + ċ2 + ½ċ3 − k1 − k2 − k3 − k4 + k5 − sym(k6) − sym(k7) + sym(k8)
//   r_eq = r1 − ṙ2
// with sym(A) = (A + Aᵀ)/2: k6, k7, k8 enter the Lagrangian only through their quadratic forms.
// This differs from the printed (6.60) — see interfaces/element_matrices.md (spatial part).
// Units: m kg; k… N/m; c… kg/s; r1 N; r2 kg·m/s; entries coupling rotations carry factors of m.
#pragma once

#include "linear_algebra/linear_algebra.hpp"

#include <array>

namespace flexb::elem {

/// Kinematics of one spatial element at an instant (m, m/s, m/s²).
struct SpatialKinematics {
  double l = 0.0;            ///< element length l > 0
  double l_dot = 0.0;        ///< l̇
  double l_ddot = 0.0;       ///< l̈
  double d = 0.0;            ///< distance of the left node to the tip, d_i (3.5)
  double d_dot = 0.0;        ///< ḋ_i, material speed through the element (3.4)
  double d_ddot = 0.0;       ///< d̈_i
  double X0 = 0.0;           ///< X of the left node (≥ 0 for a beam from the origin)
  double X0_dot = 0.0;       ///< Ẋ0
  double axial_speed = 0.0;  ///< the material's speed along X, L̇ (0 for an envelope)
  double L_ddot = 0.0;       ///< L̈, for k2 only
};

/// Section properties (uniform along the element).
struct SpatialProperties {
  double rho_A = 0.0;  ///< ρA > 0, kg/m
  double EI_y = 0.0;   ///< bending in the xz plane (z deflection), N·m² ≥ 0
  double EI_z = 0.0;   ///< bending in the xy plane (y deflection), N·m² ≥ 0
};

/// The prescribed rigid-body motion of the frame XYZ at the instant, XYZ components.
struct RigidBodyMotion {
  std::array<double, 3> omega{};      ///< ω, rad/s
  std::array<double, 3> omega_dot{};  ///< ω̇, rad/s²
  std::array<double, 3> V{};          ///< V of the origin, m/s
  std::array<double, 3> V_dot{};      ///< rate of V's XYZ components, m/s²
  double a_x = 0.0;                   ///< origin's absolute acceleration along X (k4), m/s²
};

/// Which optional terms to form. A term not formed is exactly zero.
struct SpatialTerms {
  bool axial_load = false;    ///< form k2 (root-force cause)
  double tip_mass = 0.0;      ///< m̂ ≥ 0, kg: in k2, k4, k5 of every element
  bool tip_element = false;   ///< this element carries the tip mass at x = l (6.37)–(6.44)
};

/// The full set of one spatial element (fixed size, no heap allocation).
struct SpatialMatrices {
  la::Matrix8 m, k, k1, k2, k3, k4, k5, k6, k7, k8;
  la::Matrix8 c2, c3;                 ///< c1 = c2ᵀ
  la::Matrix8 m_dot, c2_dot, c3_dot;  ///< total time derivatives
  la::Matrix8 c_eq, k_eq;             ///< (6.59)
  la::Vector8 r1, r2, r2_dot, r_eq;   ///< loads of the rigid-body motion
  bool rotation = false;     ///< ω or ω̇ non-zero: k3, k5–k8, c3, ċ3 were formed
  bool translation = false;  ///< V or V̇ non-zero (with rotation: r1, r2 were formed)
};

/// The spatial element's matrices. Pre: kin.l > 0; all inputs finite; rho_A > 0; EI_y,
/// EI_z ≥ 0; tip_mass ≥ 0 (InvalidArgument naming the argument and its value).
/// Rotation terms are formed only when ω or ω̇ is non-zero, load vectors only when the frame
/// rotates or translates: a zero motion gives bit for bit the result of no motion.
void spatial_element(const SpatialKinematics& kin, const SpatialProperties& props,
                     const RigidBodyMotion& motion, const SpatialTerms& terms,
                     SpatialMatrices& out);
[[nodiscard]] SpatialMatrices spatial_element(const SpatialKinematics& kin,
                                              const SpatialProperties& props,
                                              const RigidBodyMotion& motion,
                                              const SpatialTerms& terms);

/// What a time step assembles of one spatial element (NFR-SPAT-3): its m, c_eq, k_eq, r_eq
/// (6.59), as SpatialMatrices holds them.
struct SpatialStepMatrices {
  la::Matrix8 m;     ///< kg (with the tip mass)
  la::Matrix8 c_eq;  ///< kg/s
  la::Matrix8 k_eq;  ///< N/m
  la::Vector8 r_eq;  ///< N (zero when the frame neither rotates nor translates)
};

/// As spatial_element() but only m, c_eq, k_eq, r_eq, in one pass: N_z = S N_y with
/// S = diag(1, −1, 1, −1) (6.3), so every block of the four is S-signed combinations of seven
/// moments of the y plane (Σ W NNᵀ, Σ W NBᵀ, …) summed over the Gauss points and the tip mass,
/// without the 19 intermediate matrices. Equal to spatial_element() to round-off (the same
/// products in another association: tests/element_matrices). Pre and exceptions as
/// spatial_element(); the same terms are formed under the same conditions.
void spatial_step_matrices(const SpatialKinematics& kin, const SpatialProperties& props,
                           const RigidBodyMotion& motion, const SpatialTerms& terms,
                           SpatialStepMatrices& out);

/// The index in {χ} (6.6) of local DOF j ∈ {0: deflection at node 1, 1: slope at node 1,
/// 2: deflection at node 2, 3: slope at node 2} of plane p ∈ {0: y, 1: z}.
[[nodiscard]] constexpr int spatial_dof(const int plane, const int j) { return 2 * j + plane; }

}  // namespace flexb::elem
