// Module: dynamic equations — the load vector F of transverse loads and fields (Sec. 4.3).
//
//   F = Σ_loads P_k(t) e_k  +  a_Y (Σ_e ρA_e ∫₀^l Nᵀ dx + m̂ e_tip),
//   ∫₀^l Nᵀ dx = l [1/2, l/12, 1/2, −l/12]ᵀ  (the Hermite cubics of (3.16)),
// over the free DOFs; the field acts on every element of every region (both beams where they
// overlap) and on the tip mass, as gravity does (a_Y < 0 pulls toward −y). Only the effects
// the model has are formed: without transverse_loads and transverse_field F is untouched.
//
// A caller's distributed load (DistributedLoad: not a scene key; the source of a manufactured
// solution, docs/verification-mms.md) adds, per element of the rigid-wall beam,
//   F_e += ∫₀^l Nᵀ(x) f(t, X_e + x) dx   (X_e = L − d_i, the element's left node from the wall)
// by 4-point Gauss–Legendre quadrature (exact when f is a polynomial of degree ≤ 4 in x: N is
// cubic and the rule integrates degree 7; for a smooth f its error per element is O(l⁹)), and a
// tip force P and moment Q at the tip node's y and θ (the natural tip conditions (2.6) of a
// beam loaded there: EI Y_XXX = −P, EI Y_XX = Q at X = L).
#pragma once

#include "data_base/data_base.hpp"
#include "linear_algebra/linear_algebra.hpp"

#include <functional>

namespace flexb::dyn {

/// A force P (N, +y) and a moment Q (N·m, turning the slope θ positive) at the tip node.
struct TipLoad {
  double force = 0.0;
  double moment = 0.0;
};

/// A transverse load given by the caller as functions of time. Either part may be empty.
struct DistributedLoad {
  /// f(t, X): force per unit length (N/m, +y) at t (s) and X (m, from the wall, 0 ≤ X ≤ L(t)).
  std::function<double(double t, double X)> per_length;
  /// The tip force and moment at t (s).
  std::function<TipLoad(double t)> tip;
  /// True when either part is given.
  [[nodiscard]] bool present() const noexcept {
    return static_cast<bool>(per_length) || static_cast<bool>(tip);
  }
};

/// True when a distributed load can act on model: it has one region, the moving beam of n
/// equal elements from the rigid wall (l = L/n, d_i = L − (i − 1) l, no material speed), so
/// that X = L − d_i + x runs over 0 ≤ X ≤ L(t).
[[nodiscard]] bool accepts_distributed_load(const db::Model& model) noexcept;

/// Adds load's consistent load vector at t (s) and axial state s (L(t)) to F (header comment).
/// A tip force or moment on a constrained DOF (a tip support) is dropped. Pre: F.size() ==
/// model.n_dofs(); accepts_distributed_load(model); the element lengths at s > 0
/// (InvalidArgument).
void add_distributed_load(const db::Model& model, const DistributedLoad& load, double t,
                          const db::AxialState& s, la::Vector& F);

/// Adds the model's load vector at time t (s) and axial state s to F (N, N·m per DOF; size
/// n_dofs()). Pre: F.size() == model.n_dofs(); the element lengths at s > 0 (InvalidArgument).
void add_load_vector(const db::Model& model, double t, const db::AxialState& s, la::Vector& F);

/// True when the model has a load vector to form (effect transverse_loads or transverse_field).
[[nodiscard]] bool has_load_vector(const db::Model& model) noexcept;

}  // namespace flexb::dyn
