// Verification catalogue: the thesis's Chapter 4 runs as data, and how one is run.
// Secret (part of the catalogue's): which beam, profile, damping, initial state and step control
// each published run used, and how a run's history is reduced to the quantities the text
// reports (tip deflection, energy, invariant balances, step counts).
//
// Used by chapter4.cpp (flexb verify), verification/integration (the tests), bench/ and the
// `flexb run` command (which turns a scene into a BeamCase).
#pragma once

#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "time_integration/time_integration.hpp"
#include "verification_catalogue/beam_data.hpp"
#include "verification_catalogue/check.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace flexb::verify {

enum class InitialKind {
  tip_load,      ///< the static shape of a tip load at L(t_start), scaled to tip_deflection
  similarity_1,  ///< the first similarity mode S_1 of the FE model (parabolic profile)
};

/// One planar beam run.
struct BeamCase {
  std::string id;                 ///< e.g. "TC1"
  double rho_A = kYuhYoungRhoA;   ///< kg/m
  double EI = kYuhYoungEI;        ///< N·m²
  int elements = 4;
  kin::AxialProfile profile = kin::polynomial(1.0, 0.0, 0.0);
  db::Cause cause = db::Cause::root_force;
  double tip_mass = 0.0;          ///< kg
  db::DampingSpec damping;        ///< none unless set
  InitialKind initial = InitialKind::tip_load;
  double tip_deflection = 0.024;  ///< m (tip_load); the largest nodal component (similarity_1)
  double t_start = 0.0;           ///< s
  double t_end = 1.0;             ///< s
};

/// The model of a case (effects implied by its values).
[[nodiscard]] db::Model make_model(const BeamCase& c);

/// The exact solution of the FE equations for L = η√t (acceleration field, no damping). With
/// slopes scaled by the element length, z = [y_i, l θ_i], and τ = ln L, the equations
/// M Ÿ + C_eq Ẏ + K_eq Y = 0 have constant coefficients: with g = L̇/L, Y = D z
/// (D = diag(1, 1/l) per node), P the projector on the slope DOFs,
///   g² M D z'' + [M D (ġ − 2g²P) + g C D] z' + [(g² − ġ) M D P − g C D P + K D] z = 0,
/// and for the parabolic profile ġ = −2g², so that after division by g² (all terms scale
/// alike) the first-order generator G of w = [z; z'] does not depend on L. Then
/// w(τ) = exp(G (τ − τ_0)) w_0 (a matrix exponential).
struct SimilarityExact {
  la::Matrix generator;  ///< G (2n × 2n), per unit τ
  la::Vector w0;         ///< [z; z'] at L0
  double L0 = 1.0;       ///< m
  la::Index tip = 0;     ///< index of the tip deflection in z
};
/// G at protruding length L for the model of `elements` elements and the parameter η.
[[nodiscard]] la::Matrix similarity_generator(int elements, double rho_A, double EI, double eta,
                                              double L);
/// The exact solution started at L0 from Y0 with Ẏ = 0.
[[nodiscard]] SimilarityExact similarity_exact(int elements, double rho_A, double EI, double eta,
                                               double L0, const la::Vector& y0);
/// The exact tip deflection at each length in Ls (ascending, ≥ L0), m.
[[nodiscard]] std::vector<double> similarity_exact_tip(const SimilarityExact& e,
                                                       const std::vector<double>& Ls);

/// The initial state (Y, Ẏ) of a case: Ẏ = 0.
[[nodiscard]] la::Vector initial_deflection(const BeamCase& c, const db::Model& model);

/// What the run reports at each history row.
struct RunRow {
  const integ::Sample& sample;
  double L;       ///< m
  double tip_y;   ///< m
  double energy;  ///< J, (4.5)
};
using RowObserver = std::function<void(const RunRow&)>;

/// A finished run's reductions.
struct RunResult {
  integ::Summary summary;
  double tip_start = 0.0;      ///< m
  double max_tip_deviation = 0.0;  ///< max |y_tip(t) − y_tip(t_start)|, m
  double max_abs_tip = 0.0;    ///< m
  std::vector<double> tip_crossings;  ///< times of the tip's zero crossings (for periods), s
};

/// A balance over a run's rows (the invariants of Sec. 2.2): max |LHS − RHS| and the range of
/// the reference side; relative() = max_difference / range (+inf for a constant reference).
struct BalanceGap {
  double max_difference = 0.0;
  double lo = HUGE_VAL;
  double hi = -HUGE_VAL;
  void add(const double lhs, const double reference) {
    max_difference = std::max(max_difference, std::abs(lhs - reference));
    lo = std::min(lo, reference);
    hi = std::max(hi, reference);
  }
  [[nodiscard]] double relative() const { return hi > lo ? max_difference / (hi - lo) : HUGE_VAL; }
};

/// The options of the thesis's jerk-adaptive Newmark (App. C: α = 1/4, δ = 1/2, Δt_0 = 1e-6 s,
/// J_cr = 1e-5) over [t_start, t_end] of the case.
[[nodiscard]] integ::Options thesis_options(const BeamCase& c);

/// Runs a case; every accepted state (or every output_interval) is offered to observer.
[[nodiscard]] RunResult run_case(const BeamCase& c, const integ::Options& options,
                                 const RowObserver& observer = {});

/// The tip deflection of a run sampled at t_start + k·interval (k = 0, 1, … while ≤ t_end),
/// by cubic Hermite interpolation between accepted states from Y and Ẏ (error O(h⁴) in the
/// step h, below the integrator's O(h²)), and the run's summary.
struct TipSamples {
  std::vector<double> tip;  ///< m
  integ::Summary summary;
};
/// Pre: interval finite > 0 (InvalidArgument).
[[nodiscard]] TipSamples sampled_tip(const BeamCase& c, const integ::Options& options,
                                     double interval);

/// A converged reference of the sampled tip deflection: Richardson extrapolation
/// (4 y_{h/2} − y_h)/3 of constant-step average-acceleration Newmark runs (a symmetric method:
/// its error expands in h², so the extrapolation is O(h⁴) once h is in the asymptotic range),
/// with its error estimated by the extrapolation from (2h, h). Pre: h finite > 0 and interval an
/// integer multiple of h (the samples then fall on steps).
struct TipReference {
  std::vector<double> tip;      ///< m
  double error_estimate = 0.0;  ///< max |R(h) − R(2h)|, m
};
[[nodiscard]] TipReference converged_tip_reference(const BeamCase& c, double h, double interval);

/// max_k |a_k − b_k| over the common length.
[[nodiscard]] double max_difference(const std::vector<double>& a, const std::vector<double>& b);

/// The work of a step control at a given accuracy (NFR-INT-2): run(p) for the parameters p in
/// order (tolerances or steps, from coarse to fine) until the max tip error against the
/// reference falls to ≤ target; the steps at exactly the target error are interpolated
/// linearly in (log error, log steps) between that run and the one before (for a second-order
/// method log steps is close to linear in log error, slope −1/2).
struct WorkAtError {
  bool bracketed = false;  ///< two runs bracket the target (otherwise steps is 0)
  double steps = 0.0;      ///< interpolated steps at the target error
  double parameter_coarse = 0.0;  ///< the bracketing parameters, their steps and errors
  double parameter_fine = 0.0;
  long steps_coarse = 0;
  long steps_fine = 0;
  double error_coarse = 0.0;  ///< m
  double error_fine = 0.0;    ///< m
};
[[nodiscard]] WorkAtError work_at_error(const std::function<TipSamples(double)>& run,
                                        const std::vector<double>& parameters,
                                        const std::vector<double>& reference, double target);

/// Yuh & Young's test cases 1–4 (Table 4.1): L = L0 + vt + at²/2, 1.4 s, root force, their
/// modal damping (5.13) when damped, 0.024 m initial tip deflection (Sec. 6.7.2).
/// Pre: 1 ≤ k ≤ 4.
[[nodiscard]] BeamCase yuh_young_test_case(int k, bool damped, int elements = 4);
/// Simulations 1, 3, 5, 7 (Table 4.2): L = L0 + (c/τ)(t − τ/(2π) sin 2πt/τ) over one τ.
/// Pre: k ∈ {1, 3, 5, 7}.
[[nodiscard]] BeamCase yuh_young_simulation(int k, bool damped, int elements = 4);

/// The Chapter 4 checks that need whole damped runs: App. C Table 1 (steps and Δt_min of eight
/// runs; their accuracy against a converged reference, with the undamped step counts), Table 4.3
/// (the perturbation's late-amplitude reduction, a documented disagreement) and the 4-element
/// beam's energy conservation over 10⁴ steps (R-INT-5). Part of checks_of_chapter(4) and so of
/// all_checks(), after chapter4_checks().
[[nodiscard]] std::vector<Check> chapter4_long_checks();

/// x to `digits` significant digits in printf's %g form ("38.8", "0.015"), for a check's text.
/// Pre: 1 ≤ digits ≤ 17 (assertion).
[[nodiscard]] std::string significant(double x, int digits);

}  // namespace flexb::verify
