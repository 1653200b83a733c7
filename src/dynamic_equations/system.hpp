// Module: dynamic equations — the abstract second-order system every analysis consumes.
//
//   M(t) Ÿ + C(t) Ẏ + K(t) Y = F(t)                                  (Eq. 3.32, 4.1)
//
// with the constrained DOFs already removed. Time integration (App. C) and the frozen-instant
// stability analysis (Ch. 5) see a model only through this interface.
#pragma once

#include "contracts/contracts.hpp"
#include "linear_algebra/linear_algebra.hpp"

namespace flexb::dyn {

/// The system matrices at one instant. Units: M in kg (or kg·m for rotation DOFs, consistently
/// with the DOF), C in kg/s, K in N/m; F in N.
struct SystemMatrices {
  la::Matrix M;  ///< mass, symmetric positive definite
  la::Matrix C;  ///< equivalent damping C_eq = Ṁ + C2 − C2ᵀ (+ C_p)       (3.30), (4.1)
  la::Matrix K;  ///< equivalent stiffness K_eq = K + Ċ2 − K1 − K2         (3.31)
  la::Vector F;  ///< load vector (zero for the planar beam without loads)
  /// Set by the system that formed M, C and K: every entry with |i − j| > band is zero, so that
  /// the next forming clears the band only (NFR-INT-4; a dense clear of three n×n matrices was a
  /// fifth of a 64-element step). −1 (the default): not known, the next forming clears all.
  /// A caller that writes outside the band sets it to −1.
  la::Index band = -1;
};

/// The system matrices at one instant in band storage (la::BandMatrix of the system's
/// half-bandwidth, SecondOrderSystem::bandwidth()): the same M, C, K, F as SystemMatrices, each
/// column's band contiguous (NFR-INT-4: a dense n×n matrix of a fine mesh is mostly zeros, and
/// its columns' bands lie n doubles apart).
struct BandedSystemMatrices {
  la::BandMatrix M;  ///< mass
  la::BandMatrix C;  ///< equivalent damping
  la::BandMatrix K;  ///< equivalent stiffness
  la::Vector F;      ///< load vector
};

/// Whether forming the matrices at one instant succeeded. A numerical failure of a sub-problem
/// behind a term (e.g. the eigen-solve behind C_p) is this value, never an exception.
enum class FormStatus {
  formed,             ///< M, C, K and F at t are in out
  numerical_failure,  ///< a sub-problem failed; out is unspecified
};

/// The outcome of SecondOrderSystem::matrices: the status and, when not formed, which part of
/// the system failed and why (static text, so that a step allocates nothing).
struct FormResult {
  FormStatus status = FormStatus::formed;
  const char* reason = "";  ///< e.g. "the eigen-solve for the Rayleigh damping C_p failed"
  [[nodiscard]] bool formed() const noexcept { return status == FormStatus::formed; }
};

/// A linear second-order system with time-dependent coefficients.
class SecondOrderSystem {
public:
  SecondOrderSystem() = default;
  SecondOrderSystem(const SecondOrderSystem&) = default;
  SecondOrderSystem& operator=(const SecondOrderSystem&) = default;
  SecondOrderSystem(SecondOrderSystem&&) = default;
  SecondOrderSystem& operator=(SecondOrderSystem&&) = default;
  virtual ~SecondOrderSystem() = default;

  /// Number of unconstrained DOFs n ≥ 1.
  [[nodiscard]] virtual la::Index n_dofs() const = 0;
  /// Writes M, C, K (n×n) and F (n) at time t into out, reusing out's storage (no allocation
  /// once out has the right size). Pre: t within the model's valid time range (InvalidArgument).
  /// A numerical failure while forming them is the returned status, not an exception.
  [[nodiscard]] virtual FormResult matrices(double t, SystemMatrices& out) const = 0;
  /// A half-bandwidth b of M, C and K: their entries with |i − j| > b are zero at every t
  /// (a structural property; default n − 1, a full matrix). Lets a solver use band storage.
  [[nodiscard]] virtual la::Index bandwidth() const { return n_dofs() - 1; }
  /// Whether banded_matrices() forms the matrices (default false: only matrices()).
  [[nodiscard]] virtual bool forms_banded() const { return false; }
  /// As matrices(t, out), into band storage of half-bandwidth bandwidth() (the entries equal
  /// to matrices()'s bit for bit). Pre: forms_banded() (InvalidArgument: the default) and t as
  /// matrices().
  [[nodiscard]] virtual FormResult banded_matrices(double t, BandedSystemMatrices& out) const {
    (void)out;
    require(false, "SecondOrderSystem::banded_matrices", "t", t,
            "a system that forms banded matrices (forms_banded() true)");
    return {};
  }
};

}  // namespace flexb::dyn
