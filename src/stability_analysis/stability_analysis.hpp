// Module: stability analysis (behaviour-hiding; a module of its own beyond the thesis's thirteen,
// see module-guide/MG.md). Secret: how the eigenvalues of the frozen system are followed along a
// sweep of the non-dimensional velocity U (branch continuity, step refinement where matching is
// ambiguous), how they are numbered, and how critical values are located and classified.
//
// Thesis Ch. 5: the frozen system M Ÿ + C_eq Ẏ + K_eq Y = 0 at a value U of the swept parameter
// is reduced to Ż = D Z (order_reduction, Eqs. 5.1–5.4); its 2n eigenvalues λ (5.6) are followed
// as U varies. Numbering (Sec. 5.1, 5.2.4): at the start of the sweep the eigenvalues are paired
// by ascending frequency; pair i carries labels 2i−1 (Im λ > 0) and 2i (Im λ < 0), (5.7). Labels
// follow their branch by continuity. Where a complex pair turns into two real eigenvalues the
// one nearer to zero takes the smaller label (so U1 is where eigenvalue 1 vanishes, U2 where
// eigenvalue 2 does, Sec. 5.2.1). The mode a label belongs to is the label it last formed a
// complex pair with (Sec. 5.2.4: after U1,3 the first and third eigenvalues form one mode).
//
// Critical values (each root-found, never read off the sweep):
//   divergence  — an eigenvalue through zero: a simple root of det K_eq(U) (Jacobi-scaled);
//   coalescence — two real eigenvalues meet and leave as a complex pair or the reverse, or two
//                 eigenvalues on the imaginary axis collide and leave it (conservative
//                 gyroscopic systems): a simple root of  c(U) = Re (λa − λb)²  for the two
//                 eigenvalues of the coalescing cluster. (λa − λb)² is a symmetric function of
//                 the cluster, analytic through the defective point and computed to O(ε),
//                 whereas λa and λb themselves are only O(√ε) accurate there;
//   hopf        — a complex pair's real part changes sign: a root of Re λ.
// Each critical value carries the phase-portrait class of its mode just below and just above it
// (Sec. 5.2.1: centre, stable/unstable focus, stable/unstable node, inflected node, saddle).
#pragma once

#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <functional>
#include <string>
#include <vector>

namespace flexb::stab {

/// A one-parameter family of frozen systems: writes M, C_eq, K_eq (and F, unused) of the
/// frozen instant at the swept value U (non-dimensional) into out. It may throw
/// InvalidArgument for a U outside its range.
using FrozenFamily = std::function<void(double U, dyn::SystemMatrices& out)>;

enum class EventType { divergence, coalescence, hopf };

/// Phase-portrait class of one mode (a pair of eigenvalues), Sec. 5.2.1 (after Thompson 1987).
enum class PhasePortrait {
  centre,                   ///< complex pair, Re λ = 0
  stable_focus,             ///< complex pair, Re λ < 0
  unstable_focus,           ///< complex pair, Re λ > 0
  stable_node,              ///< two distinct real λ < 0
  unstable_node,            ///< two distinct real λ > 0
  stable_inflected_node,    ///< a double real λ < 0 (defective)
  unstable_inflected_node,  ///< a double real λ > 0 (defective)
  saddle,                   ///< two real λ of opposite sign
  degenerate,               ///< a real λ = 0 (exactly at a divergence)
};

/// How critical values are named. eigenvalue: U_k where eigenvalue k vanishes, U_{a,b} where
/// eigenvalues a and b coalesce (beams, Sec. 5.2). mode: U_i where mode i diverges, U_{i,j}
/// where modes i and j coalesce (pipes supported at both ends, Sec. 5.6.1).
enum class Labelling { eigenvalue, mode };

[[nodiscard]] const char* to_string(EventType type);
[[nodiscard]] const char* to_string(PhasePortrait portrait);

/// The eigenvalues of D (5.4) of one frozen system, in the solver's order.
struct FrozenSpectrum {
  la::Status status = la::Status::numerical_issue;
  la::ComplexVector eigenvalues;  ///< 2n values, rad/s (1/s for real ones)
};

/// Eigen-analysis of one frozen instant (order reduction, then the real eigen-solver).
/// status numerical_issue when M is singular, no_convergence when the eigen-solver fails.
[[nodiscard]] FrozenSpectrum frozen_eigenvalues(const dyn::SystemMatrices& system);

/// Classification of the pair (a, b); values within tol of each other count as double, real
/// parts within tol of zero as zero. Pre: tol ≥ 0.
[[nodiscard]] PhasePortrait classify(la::Complex a, la::Complex b, double tol);

struct SweepOptions {
  double U_begin = 0.0;      ///< start of the sweep (labels are assigned here)
  double U_end = 40.0;       ///< end; may be below U_begin (a sweep from the other side)
  double step = 0.05;        ///< initial and largest step |ΔU| > 0
  double min_step = 1e-7;    ///< smallest refined step > 0 (matching is accepted there)
  double ambiguity = 0.25;   ///< a match is unambiguous when d_match ≤ ambiguity·d_next, in (0, 1)
  double tolerance = 1e-12;  ///< relative tolerance of each root-found critical value, in (0, 1e-6]
  Labelling labelling = Labelling::eigenvalue;
  /// Number of lowest modes (pairs of labels 2i−1, 2i) whose branches are checked for
  /// ambiguous matching and searched for coalescence and Hopf events; 0: every mode. The
  /// thesis follows the first three (Figs. 5.1–5.3). Higher, heavily damped modes crowd near
  /// −1/β_c (Rayleigh damping) where their real/complex status is at round-off level.
  /// Divergences (det K_eq = 0) are found whatever the label. ≥ 0.
  int modes = 3;
};

/// The tracked eigenvalue loci: lambda[k](j) is the eigenvalue labelled j + 1 at U[k].
struct Loci {
  std::vector<double> U;
  std::vector<la::ComplexVector> lambda;
};

struct CriticalValue {
  std::string label;        ///< "U1", "U1,2", … (see Labelling); repeated events share it
  /// Unique in the result: the label, primed for its second, third … occurrence in ascending U
  /// (U1,2, U1,2′, U1,2″), as the thesis's tables number repeated events.
  std::string name;
  double U = 0.0;           ///< the critical value, root-found
  EventType type = EventType::divergence;
  int first = 0;            ///< 1-based label of the (first) eigenvalue involved
  int second = 0;           ///< 1-based label of its partner in the event (or in its mode)
  la::Complex eigenvalue;   ///< the eigenvalue at U (0, the double real value, or iω)
  PhasePortrait before = PhasePortrait::centre;  ///< the mode just below U
  PhasePortrait after = PhasePortrait::centre;   ///< the mode just above U
};

struct StabilityResult {
  la::Status status = la::Status::numerical_issue;
  std::string message;     ///< empty on success; otherwise what failed and at which U
  Loci loci;
  std::vector<CriticalValue> critical;  ///< ascending in U
  /// Eigen-analyses of D made by the sweep (tracker, locator and classification together): the
  /// sweep's cost in a count that does not depend on the machine's load.
  long eigen_solves = 0;
  /// Evaluations of a critical value's indicator by the eigenvalues nearest a shift alone
  /// (la::quadratic_eigen_near) instead of an eigen-analysis of D.
  long near_solves = 0;
};

/// Sweeps U from options.U_begin to options.U_end, tracks every eigenvalue branch and locates,
/// root-finds and classifies every critical value crossed.
/// Pre: finite U_begin ≠ U_end, step > 0, 0 < min_step ≤ step, ambiguity in (0, 1),
/// tolerance in (0, 1e-6] (InvalidArgument naming the option).
[[nodiscard]] StabilityResult analyse(const FrozenFamily& family, const SweepOptions& options);

/// Static (Euler) stability, Sec. 5.2.4: every U in [U_lo, U_hi] where K_eq is singular, from
/// the sign changes of det K_eq on n_samples + 1 equally spaced points, each root-found to
/// the relative tolerance. Ascending. Pre: U_lo < U_hi finite, n_samples ≥ 1, tolerance in
/// (0, 1e-6].
[[nodiscard]] std::vector<double> static_critical_values(const FrozenFamily& family, double U_lo,
                                                         double U_hi, int n_samples,
                                                         double tolerance);

/// Re-locates a critical value known approximately (e.g. from a coarser model) in
/// [near.U − half_width, near.U + half_width]: the same indicator as analyse() on the cluster
/// of eigenvalues nearest near.eigenvalue, root-found to the relative tolerance. Returns a copy
/// of near with U and eigenvalue updated; status numerical_issue when no sign change of the
/// indicator is found in the window. Pre: half_width > 0, tolerance in (0, 1e-6].
struct Refined {
  la::Status status = la::Status::numerical_issue;
  CriticalValue value;
};
[[nodiscard]] Refined refine(const FrozenFamily& family, const CriticalValue& near,
                             double half_width, double tolerance);

}  // namespace flexb::stab
