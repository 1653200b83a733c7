// Time integration, internal: one step of the generalised-α family (Newmark is the member with
// α_m = α_f = 0). Not part of the module's interface (interfaces/time_integration.md).
#pragma once

#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "time_integration/time_integration.hpp"

#include <algorithm>
#include <string>

namespace flexb::integ::detail {

/// The generalised-α family's four parameters.
struct Family {
  double alpha_m = 0.0;
  double alpha_f = 0.0;
  double beta = 0.25;
  double gamma = 0.5;
};

/// (α_m, α_f, β, γ) of the options' method (Newmark: (0, 0, α, δ); Chung & Hulbert from ρ∞).
[[nodiscard]] Family family(const Options& o);

enum class StepResult { ok, singular, non_finite, system_failure };

/// The rows [first, last] of column j within the half-bandwidth b of an n×n matrix.
struct BandRows {
  la::Index first;
  la::Index last;
};
[[nodiscard]] inline BandRows band_rows(const la::Index j, const la::Index n, const la::Index b) {
  return {std::max<la::Index>(0, j - b), std::min<la::Index>(n - 1, j + b)};
}

/// One step of the family from (t, y, v, a) with step h into (y1, v1, a1).
/// Hot path (NFR-INT-1): every work array is sized once in the constructor; a step allocates
/// nothing (tests/time_integration/test_step_allocations.cpp). The LU factorisation of the
/// effective matrix is reused when the matrix is bitwise the one of the previous step (a
/// constant system with a constant step), so the result is the same to the last bit.
class Stepper {
public:
  Stepper(dyn::SystemMatrices initial, const dyn::SecondOrderSystem& system, const Family& f);

  /// out.t = s.t + h; out.y, out.v, out.a the step's result (unspecified unless ok).
  StepResult step(const State& s, double h, State& out);

  [[nodiscard]] const Family& parameters() const { return f_; }
  /// LU factorisations of the effective matrix so far (the reuse skips one).
  [[nodiscard]] long factorisations() const { return factorisations_; }
  /// After non_finite: which entry of the matrices, the right-hand side or the trial state,
  /// and its value.
  [[nodiscard]] std::string non_finite_detail(const State& trial) const;
  /// After system_failure: the system's reason.
  [[nodiscard]] const char* failure_reason() const { return failure_reason_; }
  /// The time at which the last step formed its matrices, t_n + (1 − α_f) h.
  [[nodiscard]] double t_eval() const { return t_eval_; }
  /// The energy measure Q = vᵀ M v + |yᵀ K_eq y| of a state with the matrices of the last step
  /// (twice the kinetic plus the magnitude of the stiffness energy; J for the planar beam).
  /// Allocates nothing.
  [[nodiscard]] double energy_measure(const la::Vector& y, const la::Vector& v);
  /// |yᵀ K_eq y| with the matrices of the last step (the stiffness part of energy_measure).
  [[nodiscard]] double stiffness_measure(const la::Vector& y);

private:
  /// S factorised unless it is bitwise the factorised one (the class comment).
  void refactor_if_changed();

  const dyn::SecondOrderSystem& system_;
  Family f_;
  dyn::SystemMatrices mats_;
  // The effective matrix's LU: band storage also when the band fills up to half of it at
  // n ≥ 32 (la::BandRule::half; the spatial beam's half-bandwidth 7 at 32 DOFs: LAPACK's
  // dgbtrf took 1.2 µs, Eigen's dense LU 3.3 µs). Smaller systems and those whose band fits
  // the n/4 rule (the planar beams', half-bandwidth 3) keep their storage.
  la::StepSolver lu_;
  la::Index band_;       // the system's half-bandwidth (dyn::SecondOrderSystem::bandwidth)
  // Band storage (NFR-INT-4): when the system forms its matrices banded and lu_ stores S
  // banded, M, C, K, S and the factorised S live in band storage only (bmats_, s_band_,
  // factored_band_; mats_ is then empty), so each column's band is contiguous and a step
  // touches (2b + 1)·n doubles per matrix, not n². Otherwise (the 4-element beam, the spatial
  // and nested systems) they are dense (mats_, s_matrix_, factored_). Same entries, same
  // operations in the same order: the same factors bit for bit.
  bool banded_ = false;
  dyn::BandedSystemMatrices bmats_;
  la::BandMatrix s_band_;
  la::BandMatrix factored_band_;
  la::Matrix s_matrix_;
  la::Matrix factored_;  // the matrix lu_ factorises
  bool has_factor_ = false;
  long factorisations_ = 0;
  double t_eval_ = 0.0;
  const char* failure_reason_ = "";
  la::Vector rhs_;
  la::Vector yp_;
  la::Vector vp_;
  la::Vector work_;       // C's weighted predictor w_f Ṽ + α_f Ẏ_n
  la::Vector y_work_;     // K's weighted predictor w_f Ỹ + α_f Y_n
  la::Vector mass_work_;  // α_m Ÿ_n (generalised-α)
  la::Vector measure_work_;
};

/// Eq. (42) with the matrices m already formed at t: false when M is singular or not finite.
[[nodiscard]] bool equilibrium_acceleration(const dyn::SystemMatrices& m, const la::Vector& y,
                                            const la::Vector& v, la::Vector& a);

}  // namespace flexb::integ::detail
