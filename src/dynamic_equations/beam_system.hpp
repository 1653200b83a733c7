// Module: dynamic equations — the planar beam's system equations (3.32), (4.1).
// Secret: how the element matrices are assembled into the system matrices M, C_eq, K_eq at an
// instant, which terms are formed for the model's effects, and how the constrained DOFs are
// removed.
//
//   M Ÿ + C_eq Ẏ + K_eq Y = F,   C_eq = Ṁ + C2 − C2ᵀ (+ C_p),   K_eq = K + Ċ2 − K1 − K2,
//   F = the transverse loads and field of the model (loads.hpp), formed only when present,
//   and a caller's distributed and tip load (DistributedLoad), only when one is given,
//   plus, with a prescribed rotation about Z (Ch. 6), R_eq = Σ r_eq (6.59), and K_eq gains
//   Σ (k5 − k3) (elem::planar_rotation_terms): only for the rotation effect.
// Only the terms of the model's effects are formed: K2 only for the axial_load effect where
// L̈ ≠ 0; m̂ only for the tip_mass effect; C_p only for physical_damping. assemble() returns
// which terms it formed (FormedTerms), so a test can check it through the model.
#pragma once

#include "data_base/data_base.hpp"
#include "dynamic_equations/loads.hpp"
#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <array>
#include <vector>

namespace flexb::dyn {

/// What one assembly formed.
struct FormedTerms {
  int elements = 0;           ///< elements evaluated (m, k, k1, c2, ṁ, ċ2 for each)
  int k2_elements = 0;        ///< elements whose k2 was formed
  int tip_mass_elements = 0;  ///< elements that received m̂ (in m(2,2) or in k2)
  int rotation_elements = 0;  ///< elements whose rotation terms k3, k5, r_eq were formed
  bool damping = false;       ///< C_p was formed
  la::Status status = la::Status::success;  ///< of the eigen-solve behind C_p (if formed)
  double alpha_c = 0.0;       ///< α_c used (1/s), 0 without damping
  double beta_c = 0.0;        ///< β_c used (s), 0 without damping
};

/// The assembled parts of the system equations (each n×n), for invariants and checks.
struct SystemParts {
  la::Matrix M;       ///< Σ m (with m̂)
  la::Matrix K;       ///< Σ k (structural stiffness)
  la::Matrix K1;      ///< Σ k1
  la::Matrix K2;      ///< Σ k2 (zero unless formed)
  la::Matrix C2;      ///< Σ c2
  la::Matrix M_dot;   ///< Σ ṁ
  la::Matrix C2_dot;  ///< Σ ċ2
  la::Matrix C_p;     ///< α_c M + β_c K (zero unless formed)
};

/// Natural frequencies of the stationary beam (K φ = ω² M φ, L̇ = L̈ = 0, constrained DOFs
/// removed, tip mass included when the effect is on). With a prescribed rotation, the rate is
/// frozen (db::Model::frozen_rotation) and K gains Σ (k5 − k3): the frequencies in the rotating
/// frame. The Rayleigh damping's ω1, ω2 are those of the beam at rest (no rotation terms).
struct ModalResult {
  la::Status status = la::Status::numerical_issue;
  la::Vector omega;   ///< rad/s, ascending
  la::Matrix modes;   ///< columns φ_i over the free DOFs, M-orthonormal
};

/// The natural frequencies of model at protruding length L (m). Pre: L finite > 0 and every
/// element length > 0 at L (InvalidArgument). status numerical_issue when M is not positive
/// definite or an eigenvalue is negative. Without rotation, from 24 elements on, the pencil is
/// solved factored (K = AᵀA from the element stiffnesses in the DOFs [y, l θ],
/// la::gram_generalized_eigen), so ω1 keeps its digits on fine meshes (round-off ~ε n², not ε n⁴).
[[nodiscard]] ModalResult natural_frequencies(const db::Model& model, double L);

/// The natural frequencies alone (ModalResult::modes empty), from the banded eigen-solver
/// (la::banded_generalized_eigenvalues: O(n b²) work, not O(n³)); equal to natural_frequencies'
/// to round-off. Pre and status as natural_frequencies.
[[nodiscard]] ModalResult natural_frequency_values(const db::Model& model, double L);

/// The planar beam of a Model as a SecondOrderSystem.
class BeamSystem final : public SecondOrderSystem {
public:
  explicit BeamSystem(db::Model model);
  /// The same beam with a caller's distributed and tip load (loads.hpp), added to F by
  /// matrices(t) only (the frozen-instant assemble() leaves F as without it); an empty load
  /// costs nothing. Pre: load.present() only when accepts_distributed_load(model)
  /// (InvalidArgument).
  BeamSystem(db::Model model, DistributedLoad load);

  [[nodiscard]] const db::Model& model() const noexcept { return model_; }
  /// Free DOFs (constrained removed).
  [[nodiscard]] la::Index n_dofs() const override { return model_.n_dofs(); }
  /// M, C_eq (+C_p), K_eq, F at t (axial state from the model's motion; F from loads.hpp,
  /// zero without loads and field; assemble() leaves F = 0). Pre: the model has a motion
  /// (InvalidArgument). FormStatus::numerical_failure when the eigen-solve behind C_p fails
  /// (M not positive definite, or fewer than two free DOFs for the two modal ratios).
  [[nodiscard]] FormResult matrices(double t, SystemMatrices& out) const override;
  /// The largest distance |i − j| of two free DOFs of one element (the assembly's band).
  [[nodiscard]] la::Index bandwidth() const override { return bandwidth_; }
  /// True: banded_matrices() assembles into band storage directly.
  [[nodiscard]] bool forms_banded() const override { return true; }
  /// As matrices(t), M, C, K assembled into band storage of half-bandwidth bandwidth() (the
  /// same sums in the same order: bit for bit matrices()'s entries). Pre and status as
  /// matrices().
  [[nodiscard]] FormResult banded_matrices(double t, BandedSystemMatrices& out) const override;

  /// As matrices(), at a given axial state (frozen instant), over the free DOFs; a rotation is
  /// frozen at the model's frozen_rotation() (F then holds its r_eq at ω̇ = 0).
  FormedTerms assemble(const db::AxialState& s, SystemMatrices& out) const;
  /// As assemble(), with the rotation state r (ω_z, ω̇_z) instead of the frozen one; r is used
  /// only with the model's rotation effect.
  FormedTerms assemble(const db::AxialState& s, const db::RotationState& r,
                       SystemMatrices& out) const;
  /// The same over all 2·n_nodes unconstrained DOFs (rows of constrained DOFs kept, e.g.
  /// the root row for the transverse momentum balance (4.7)). C_p uses the free model's ω1, ω2.
  FormedTerms assemble_unconstrained(const db::AxialState& s, SystemMatrices& out) const;
  /// The individual assembled matrices, over the free (constrained = true) or all DOFs (the
  /// rotation terms are not among them).
  FormedTerms assemble_parts(const db::AxialState& s, bool constrained, SystemParts& out) const;

private:
  /// matrices() (dense) or banded_matrices() (banded): exactly one of the two is given.
  FormResult form(double t, SystemMatrices* dense, BandedSystemMatrices* banded) const;
  /// As assemble(s, r, ·) into band storage over the free DOFs.
  FormedTerms assemble_banded(const db::AxialState& s, const db::RotationState& r,
                              BandedSystemMatrices& out) const;
  FormedTerms assemble_impl(const db::AxialState& s, const db::RotationState& r,
                            bool constrained, SystemMatrices* sys, SystemParts* parts) const;
  /// The system matrices alone (assemble_impl without parts), over the DOFs dofs.
  void assemble_system(const db::AxialState& s, const db::RotationState& r,
                       const std::vector<std::array<la::Index, 4>>& dofs, FormedTerms& formed,
                       SystemMatrices& sys) const;
  /// The per-element DOFs: free_dofs_ (constrained) or all unconstrained DOFs.
  [[nodiscard]] const std::vector<std::array<la::Index, 4>>& dofs_of(bool constrained) const {
    return constrained ? free_dofs_ : all_dofs_;
  }
  db::Model model_;
  DistributedLoad load_;                             // the caller's load; empty: none
  std::vector<std::array<la::Index, 4>> free_dofs_;  // per element, −1 = constrained
  std::vector<std::array<la::Index, 4>> all_dofs_;   // per element, over every DOF
  la::Index bandwidth_ = 0;                          // max |i − j| over each element's free DOFs
  // {L_ref, ω1(L_ref), ω2(L_ref)} when the model's frequencies scale exactly as 1/L² (no tip
  // mass, every element length ∝ L) and damping is on; L_ref = 0: solve at each L.
  std::array<double, 3> omega_reference_{0.0, 0.0, 0.0};
};

}  // namespace flexb::dyn
