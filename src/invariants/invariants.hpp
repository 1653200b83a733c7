// Module: invariants (behaviour-hiding module of its own; see module-guide/MG.md, M14).
// Secret: how the invariant integrals of Sec. 2.2 are evaluated from a discrete state — Gauss
// quadrature over the elements with the exported Hermite shape functions, and the time
// derivatives of the integrals along the trajectory.
//
// Fields from the nodal vector y_e = [y1, θ1, y2, θ2] of an element (Ch. 3, Eqs. 3.15, 3.18):
//   Y = N y_e,  Y_X = N' y_e,  Y_XX = N'' y_e,  Y_XXX = N''' y_e,
//   material (transverse) velocity  w = Y_t + L̇ Y_X = N ẏ_e + (N_l l̇ + ḋ N') y_e   (3.4, 3.18)
//   Y_t at fixed X = w − L̇ Y_X.
// Invariant integrals over the protruding part 0 ≤ X ≤ L(t) (free tip, clamped root; the
// energy also over every region of a nested beam and its envelope):
//   E    = ∫ ½ρA w² + ½EI Y_XX² dX + ½m̂ ẏ_tip²                                 (2.58), (4.5)
//   P    = ∫ ρA w dX + m̂ ẏ_tip            dP/dt = EI Y_XXX(0)                     (2.35), (4.7)
//   Q    = ∫ ρA w Y_X dX                   dQ/dt = ½ρA w²|_tip − ½EI Y_XX(0)²     (2.46), (4.6)
//          (+ ½∫ρA L̈ Y_X² dX for a root force: SRS IM:tangentialMomentum)
//   H_tt = ∫ ½ρA(Y_t² − L̇²Y_X²) + ½EI Y_XX² dX
//          dH/dt = −L̇ ½ρA w²|_tip − ∫ ρA L̈ w Y_X dX                              (2.41), (2.42)
// (E leaves out the prescribed constant ½ρA L_B L̇² of (2.58), as (4.5) does.)
// The left-hand sides d/dt(·) are total derivatives along the trajectory: the central difference
// of ε ↦ I(t + ε, Y + εẎ, Ẏ + εŸ) with one Richardson step (ε and ε/2). The integrals are
// quadratic in (Y, Ẏ), so the difference is exact in the state; only the time dependence of the
// coefficients through L(t) leaves an O(ε⁴) error (ε = 1e-6 s by default).
// The consistent root reaction is the root row of the unconstrained equations
// R = [M Ÿ + C_eq Ẏ + K_eq Y]_root (constrained DOFs zero); for the FE model dP/dt = R exactly
// when the free rows are in equilibrium (rigid translation leaves the Lagrangian (3.19)
// unchanged), whereas the cubic's shear EI Y_XXX(0) is constant per element (Sec. 4.1.3).
// Physical damping (C_p = α_c M + β_c K, Eq. 4.2, in the FE equations only: the text's balances
// are stated without it). The balances of Sec. 2.2 come from the equation of motion multiplied
// by a test function and integrated over the beam: 1 for P (2.35), Y_X for Q (2.46), Y_t for
// H_tt (2.41). The FE equations carry the damping as the generalised force −C_p Ẏ, i.e. the
// distributed force whose virtual work on δY = N δq is −δqᵀ C_p Ẏ (mass part −α_c ρA N Ẏ,
// stiffness part the moment −β_c EI (N Ẏ)_XX). On each element the three test functions are
// polynomials of degree ≤ 3 in x (1; Y_X quadratic; Y_t = N ẏ_e + (l̇ N_l + (ḋ − L̇) N') y_e
// cubic), so each is exactly N z_e with z_e its end values and end slopes on that element
// (one-sided: Y_t's slope jumps at a moving node), and the damping's power on it is
//   D = −Σ_e z_eᵀ (α_c m_e + β_c k_e) ẏ_e       (m_e with m̂ in the tip element, k_e = ∫EI N''ᵀN'')
// (for P, z_e = [1, 0, 1, 0] and k_e z_e = 0: D_P = −α_c (∫ρA N Ẏ dX + m̂ ẏ_tip)). It is added
// to each right-hand side. The root reaction is then that of the damped equations, its row of
// C_p Ẏ included, and dP/dt = R + D_P (the free rows of the damped equations in equilibrium).
// All quantities are per the model's units: E in J, P in kg·m/s, Q in kg·m/s (per rad), forces N.
#pragma once

#include "data_base/data_base.hpp"
#include "linear_algebra/linear_algebra.hpp"

namespace flexb::inv {

/// The discrete state over the model's free DOFs at time t (s).
struct StateView {
  double t = 0.0;
  const la::Vector& y;  ///< Y
  const la::Vector& v;  ///< Ẏ
  const la::Vector& a;  ///< Ÿ (only the left-hand sides need it)
};

/// Both sides of a balance d/dt(I) = rhs at one instant.
struct Balance {
  double integral = 0.0;  ///< I itself
  double lhs = 0.0;       ///< d I / dt along the trajectory
  double rhs = 0.0;       ///< the boundary (and source) terms of the invariant statement, and
                          ///< the damping's power on the balance's test function (damping)
  double damping = 0.0;   ///< the damping's share of rhs (0 without Options::alpha_c, beta_c)
};

/// Options of the evaluation.
struct Options {
  double epsilon = 1e-6;  ///< time increment of the central difference, s (> 0)
  int quadrature_points = 4;  ///< Gauss–Legendre points per element: 4 integrates the degree-6
                              ///< integrands (w², Y_XX², w Y_X, …) exactly; 1..10
  /// The Rayleigh damping C_p = α_c M + β_c K of the state's instant (Eq. 4.2; the coefficients
  /// dyn::BeamSystem fitted at L(t), dyn::FormedTerms): α_c in 1/s, β_c in s, both finite ≥ 0;
  /// 0, 0: undamped. With damping each balance's right-hand side gains the power of the damping
  /// force −C_p Ẏ on its test function (header comment).
  double alpha_c = 0.0;
  double beta_c = 0.0;
};

/// Total energy (4.5) at axial state s: E = ∫ ½ρA w² + ½EI Y_XX² dX + ½m̂ẏ_tip², summed over
/// every element of every region (a nested beam's regions and its stationary envelope, whose
/// w = Y_t: Sec. 4.3) and the tip mass at whichever free end it sits (right or left). Any
/// supports (the energy needs no boundary condition; the balances below do).
/// Pre: y, v of size model.n_dofs() (InvalidArgument).
[[nodiscard]] double energy(const db::Model& model, const db::AxialState& s, const la::Vector& y,
                            const la::Vector& v, const Options& options = {});

/// Energy at time t (the axial state from the model's profile).
[[nodiscard]] double energy(const db::Model& model, const StateView& x,
                            const Options& options = {});

/// Transverse momentum balance (2.35)/(4.7): P, dP/dt and the cubic's shear EI Y_XXX(0) of the
/// root element (+ the damping's D_P with the options' α_c, β_c). Pre: the model has a profile;
/// the root is clamped; sizes as above.
[[nodiscard]] Balance transverse_momentum(const db::Model& model, const StateView& x,
                                          const Options& options = {});

/// Tangential momentum balance (2.46)/(4.6): Q, dQ/dt and ½ρA w²|_tip − ½EI Y_XX(0)²
/// (+ ½∫ρA L̈ Y_X² dX when the model has the axial-load effect of a root force; + the damping's
/// power on Y_X with the options' α_c, β_c). Without a tip mass (the statement's boundary
/// conditions (2.34)).
[[nodiscard]] Balance tangential_momentum(const db::Model& model, const StateView& x,
                                          const Options& options = {});

/// H_tt evolution (2.42) ((2.41) when L̈ = 0): H, dH/dt and −L̇½ρA w²|_tip − ∫ρA L̈ w Y_X dX
/// (+ the damping's power on Y_t with the options' α_c, β_c: header comment).
/// Derived for the acceleration-field Lagrangian (2.24); with a root force the k2 term adds a
/// source the statement does not contain.
[[nodiscard]] Balance hamiltonian_tt(const db::Model& model, const StateView& x,
                                     const Options& options = {});

/// The consistent root reaction R = [M Ÿ + C_eq Ẏ + K_eq Y + C_p Ẏ]_root, the root deflection row
/// of the unconstrained equations, from the element matrices of the elements at the root node
/// (C_p = α_c m + β_c k per element with the options' coefficients; none by default). For the
/// FE model dP/dt = R + D_P (transverse_momentum's damping) when the free rows are in
/// equilibrium. Pre: as transverse_momentum; α_c, β_c finite ≥ 0 (InvalidArgument).
[[nodiscard]] double root_reaction(const db::Model& model, const StateView& x,
                                   const Options& options = {});

/// Y at a node (its free deflection DOF; 0 when that DOF is constrained), m.
/// Pre: y of size model.n_dofs(); 0 ≤ node < model.n_nodes() (InvalidArgument).
[[nodiscard]] double deflection(const db::Model& model, const la::Vector& y, int node);

/// Y at the tip node (the free DOF of the tip deflection), m. Pre: sizes as above.
[[nodiscard]] double tip_deflection(const db::Model& model, const la::Vector& y);

}  // namespace flexb::inv
