// Module: element matrices (behaviour-hiding, see module-guide/MG.md).
// Secret: how the matrices of one planar variable-domain beam element are computed from their
// integral definitions (Gauss–Legendre quadrature of the Hermite shape functions, the chain rule
// for the total time derivatives).
//
// Element coordinate convention (after Chrono FEA, written here as the contract):
//   x ∈ [0, l] from the element's left node (the node nearer the root), nodal vector
//   {y} = [y1, θ1, y2, θ2] (0-based indices 0..3; the thesis's 1-based m(3,3) is index (2,2)).
//   d is the distance of the left node to the tip (3.5), ḋ the material speed ẋ through the
//   element (3.4). Ṅ = ∂N/∂l·l̇ at fixed x (3.18).
//
// Matrices (Eqs. 3.20–3.25, 3.28, 4.10, 4.11), all per element, SI units:
//   m  = ∫ ρA NᵀN dx (+ m̂ at (2,2) for the tip element)                     [kg]
//   k  = ∫ EI N''ᵀN'' dx                                                       [N/m]
//   k1 = ∫ ρA (Ṅ + ḋN')ᵀ(Ṅ + ḋN') dx                                          [N/m]
//   k2 = ∫ L̈ (ρA (d − x) + m̂) N'ᵀN' dx                                       [N/m]
//   c2 = ∫ ρA Nᵀ(Ṅ + ḋN') dx,  c1 = c2ᵀ                                        [kg/s]
//   ṁ, ċ2: total time derivatives (through l, l̇, ḋ)                          [kg/s], [N/m]
//   c_eq = ṁ + c2 − c2ᵀ (3.30),  k_eq = k + ċ2 − k1 − k2 (3.31).
// The reading of k1 is that of the Lagrangian (3.6): (3.22)'s "NᵀN′" is ṄᵀN′ (the dot was
// lost in the OCR); k2 uses L̈ as (3.1) and (4.11) do, where (3.6), (3.23) print L̇.
#pragma once

#include "linear_algebra/linear_algebra.hpp"

#include <array>

namespace flexb::elem {

/// Kinematics of one element at an instant. Lengths in m, rates in m/s, m/s².
struct ElementKinematics {
  double l = 0.0;       ///< element length l > 0
  double l_dot = 0.0;   ///< l̇
  double l_ddot = 0.0;  ///< l̈
  double d = 0.0;       ///< distance of the left node to the tip, d_i (3.5); used by k2 only
  double d_dot = 0.0;   ///< ḋ_i = material speed through the element ẋ (3.4)
  double d_ddot = 0.0;  ///< d̈_i
  double L_ddot = 0.0;  ///< axial acceleration L̈ of the beam (k2 only)
};

/// Section properties of the element (uniform along it).
struct ElementProperties {
  double rho_A = 0.0;  ///< mass per length ρA > 0, kg/m
  double EI = 0.0;     ///< flexural rigidity EI ≥ 0, N·m² (0 for a fluid element)
};

/// Which optional terms to form. A term not formed is exactly zero in the result.
struct ElementTerms {
  bool axial_load = false;       ///< form k2 (root-force cause; the caller skips it when L̈ = 0)
  double tip_mass = 0.0;         ///< m̂ ≥ 0 in kg: enters k2 of every element (4.11)
  bool tip_mass_at_right_node = false;  ///< this is the tip element: m(2,2) += m̂ (4.10)
  bool tip_mass_at_left_node = false;   ///< the tip is this element's left node: m(0,0) += m̂
};

/// The full matrix set of one element (fixed size, no heap allocation).
struct ElementMatrices {
  la::Matrix4 m;       ///< consistent mass (+ tip mass)
  la::Matrix4 k;       ///< bending stiffness
  la::Matrix4 k1;      ///< from the convective kinetic energy
  la::Matrix4 k2;      ///< axial-load (geometric) stiffness, zero unless formed
  la::Matrix4 c2;      ///< gyroscopic coupling; c1 = c2ᵀ
  la::Matrix4 m_dot;   ///< ṁ = ∂m/∂l·l̇
  la::Matrix4 c2_dot;  ///< ċ2 = ∂c2/∂l·l̇ + ∂c2/∂l̇·l̈ + ∂c2/∂ḋ·d̈
  la::Matrix4 c_eq;    ///< ṁ + c2 − c2ᵀ                                    (3.30)
  la::Matrix4 k_eq;    ///< k + ċ2 − k1 − k2                                (3.31)
};

/// Hermite cubic shape functions (3.16) and their derivatives at one x ∈ [0, l]; each a row
/// [N1, N2, N3, N4] stored as a 4-vector.
struct ShapeFunctions {
  la::Vector4 N;     ///< N(x; l)
  la::Vector4 N_x;   ///< ∂N/∂x
  la::Vector4 N_xx;  ///< ∂²N/∂x²
  la::Vector4 N_xxx; ///< ∂³N/∂x³ (constant along the element)
  la::Vector4 N_l;   ///< ∂N/∂l at fixed x (Ṅ = N_l·l̇)
  la::Vector4 N_xl;  ///< ∂²N/∂x∂l at fixed x (Ṅ' = N_xl·l̇)
};

/// Shape functions at x for an element of length l.
/// Pre: l finite > 0, x finite in [0, l] (InvalidArgument).
[[nodiscard]] ShapeFunctions shape_functions(double x, double l);

/// The full matrix set of one element.
/// Pre: kin.l > 0; all kinematic values finite; props.rho_A > 0, props.EI ≥ 0;
/// terms.tip_mass ≥ 0 (InvalidArgument naming the argument and its value).
[[nodiscard]] ElementMatrices element_matrices(const ElementKinematics& kin,
                                               const ElementProperties& props,
                                               const ElementTerms& terms);

/// As element_matrices(), writing into out (no allocation; for assembly loops).
void element_matrices(const ElementKinematics& kin, const ElementProperties& props,
                      const ElementTerms& terms, ElementMatrices& out);

/// The three matrices a time step assembles (NFR-INT-1): the element's share of M, of C (with
/// the Rayleigh term C_p = α m + β k element by element, (4.2)) and of K_eq.
struct StepMatrices {
  la::Matrix4 m;     ///< as ElementMatrices::m, bit for bit (with the tip mass)
  la::Matrix4 c;     ///< c_eq + α m + β k (α = β = 0: c_eq)
  la::Matrix4 k_eq;  ///< k + ċ2 − k1 − k2
};

/// As element_matrices() followed by c = c_eq + α m + β k, in one pass: every entry of the
/// element's matrices is l^(s_i + s_j) (s = [0, 1, 0, 1]) times a combination of constant
/// moment matrices, so c and k_eq are formed entry by entry from combined moments without the
/// seven intermediate matrices. Equal to the general path to round-off (m bit for bit; c, k_eq
/// within a few ulp of their largest term: tests/element_matrices). Pre and exceptions as
/// element_matrices(); α (1/s), β (s) finite.
void step_matrices(const ElementKinematics& kin, const ElementProperties& props,
                   const ElementTerms& terms, double alpha, double beta, StepMatrices& out);

/// The prescribed rotation of the frame about Z seen by one planar element (Ch. 6 restricted to
/// the XY plane, ω = ω_z e_Z, no translation of the origin V = 0), with the element's place in
/// the frame: X0 the left node's X (distance from the rotation axis), the material moving along X
/// at axial_speed (L̇ for a protruding beam).
struct PlanarRotation {
  double omega = 0.0;        ///< ω_z, rad/s
  double omega_dot = 0.0;    ///< ω̇_z, rad/s²
  double X0 = 0.0;           ///< m
  double X0_dot = 0.0;       ///< m/s
  double axial_speed = 0.0;  ///< m/s
};

/// The rotation terms of one planar element: the y-plane part of the spatial element's
/// (6.27), (6.32), (6.33), (6.38), (6.43), (6.44), (6.54) for ω = ω_z e_Z, V = 0 (derived in
/// spatial_element.hpp, where P = X0 + x, f_y = Pω, a = axial_speed):
///   k3 = ω² m (with m̂ at the tip: the centrifugal softening, (6.27), (6.38))        [N/m]
///   k5 = ∫ ω² (m̂ X_t + ½ρA(X_t² − P²)) N'ᵀN' dx, X_t = X0 + d (stiffening, (6.54)) [N/m]
///   r1 = ∫ ρA (f_y (Ṅ + ḋN')ᵀ − a ω Nᵀ) dx (+ m̂ at x = l)                          [N]
///   r2 = ∫ ρA f_y Nᵀ dx (+ m̂ at x = l),  ṙ2 its total time derivative               [N]
///   k_eq gains −k3 + k5, r_eq = r1 − ṙ2 (the equation's load, (6.59)).
/// The terms not listed (c3, k6, k7, k8) vanish for rotation about Z alone.
struct PlanarRotationTerms {
  la::Matrix4 k3;
  la::Matrix4 k5;
  la::Vector4 r1;
  la::Vector4 r2;
  la::Vector4 r2_dot;
  la::Vector4 r_eq;
};

/// The rotation terms of the element with matrices em (its m, with the tip mass, gives k3).
/// Pre: the inputs of element_matrices(); rot's values finite (InvalidArgument).
void planar_rotation_terms(const ElementKinematics& kin, const ElementProperties& props,
                           const ElementTerms& terms, const PlanarRotation& rot,
                           const la::Matrix4& m, PlanarRotationTerms& out);

/// The Gauss–Legendre rule sizes used, with the polynomial degree in x of each integrand:
/// k: N''ᵀN'' degree 2 → 2 points; k2: (d − x)N'ᵀN' degree 5 → 3 points;
/// m, ṁ, k1, c2, ċ2: degree 6 (NᵀN, ṄᵀṄ, NᵀṄ, … with cubic N, Ṅ) → 4 points
/// (an n-point rule integrates degree 2n − 1 exactly).
struct QuadratureSizes {
  int stiffness = 2;
  int axial_load = 3;
  int inertia = 4;
};
inline constexpr QuadratureSizes kQuadratureSizes{};

}  // namespace flexb::elem
