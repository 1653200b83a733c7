// Module: linear solvers.
// Secret: which factorisations and eigen-solvers are used (Eigen's partial-pivot LU, LLᵀ,
// GeneralizedSelfAdjointEigenSolver, SelfAdjointEigenSolver, EigenSolver, the Padé
// matrix exponential; LAPACK's banded LU gbtrf, the symmetric banded eigen-solver sbgv and the
// SVD gesvd through LAPACKE, Eigen's Hessenberg reduction and LAPACK's QR lahqr for eigenvalues
// only; shift-and-invert subspace iteration with Eigen's complex LU for the eigenvalues of a
// quadratic pencil nearest a shift) and how their numerical failure is detected.
//
// After Eigen: numerical failure is a returned Status, misuse (wrong dimensions, non-finite
// input) is an InvalidArgument exception naming the offending value.
#pragma once

#include "linear_algebra/linear_algebra.hpp"

#include <memory>
#include <string_view>

namespace flexb::la {

enum class Status {
  success,          ///< the result is valid
  numerical_issue,  ///< singular / not positive definite (the result is not valid)
  no_convergence,   ///< an iterative eigen-solver did not converge
};

[[nodiscard]] std::string_view to_string(Status status);

/// LU factorisation with partial pivoting of a square matrix A (n ≥ 1, finite entries).
class LuSolver {
public:
  explicit LuSolver(const Matrix& a);
  ~LuSolver();
  LuSolver(const LuSolver&) = delete;
  LuSolver& operator=(const LuSolver&) = delete;
  LuSolver(LuSolver&& other) noexcept;
  LuSolver& operator=(LuSolver&& other) noexcept;

  /// success unless A is exactly singular or its reciprocal condition estimate < 1e-15.
  [[nodiscard]] Status status() const;
  /// x with A x = b. Pre: b.size() == n.
  [[nodiscard]] Vector solve(const Vector& b) const;
  /// X with A X = B. Pre: B.rows() == n.
  [[nodiscard]] Matrix solve(const Matrix& b) const;
  /// Re-factorises with a new A (the constructor's pre-conditions), reusing the storage: no
  /// heap allocation when A has the size of the previous matrix (for time-stepping loops).
  void factor(const Matrix& a);
  /// x with A x = b, written into x (no heap allocation when x already has size n).
  /// Pre: b.size() == n.
  void solve(const Vector& b, Vector& x) const;
  /// A cheap (O(n), allocation-free) sufficient test of numerical singularity:
  /// numerical_issue when min_i |u_ii| ≤ 1e-15·‖A‖₁/n. With partial pivoting |l_ij| ≤ 1, so
  /// ‖A⁻¹‖₁ ≥ 1/(n·min|u_ii|) and then rcond() < 1e-15 for certain (status() would say so
  /// too). success does not prove rcond() ≥ 1e-15; status() is the full test.
  [[nodiscard]] Status pivot_status() const;
  [[nodiscard]] double determinant() const;
  /// Estimate of 1/κ₁(A).
  [[nodiscard]] double rcond() const;
  [[nodiscard]] Index size() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// How a StepSolver stores and factorises its matrix.
enum class StepStorage {
  dense_small,  ///< n ≤ kStepSmallDense: a fixed-loop partial-pivot LU (no library overhead)
  dense,        ///< Eigen's blocked partial-pivot LU
  banded,       ///< LAPACK's gbtrf/gbtrs (partial pivoting within the band)
};

/// Largest n factorised by the fixed-loop kernel.
inline constexpr Index kStepSmallDense = 16;

/// When a StepSolver of n > kStepSmallDense stores its matrix banded (kl, ku its bandwidths).
enum class BandRule {
  quarter,  ///< kl + ku + 1 ≤ n/4
  half,     ///< as quarter, or n ≥ 2 kStepSmallDense and kl + ku + 1 ≤ n/2
};

/// LU factorisation with partial pivoting for a sequence of n×n systems (time stepping): the
/// storage is sized once; factor() picks, from the matrix's bandwidth, LAPACK's banded LU
/// (n > kStepSmallDense and the band rule: kl + ku + 1 ≤ n/4, or with BandRule::half also
/// ≤ n/2 for n ≥ 32), the fixed-loop dense kernel (n ≤ kStepSmallDense) or Eigen's dense LU. No heap allocation after the first factor() unless the
/// bandwidth grows. Move-only.
class StepSolver {
public:
  /// Pre: n ≥ 1 (InvalidArgument).
  explicit StepSolver(Index n, BandRule rule = BandRule::quarter);
  ~StepSolver();
  StepSolver(const StepSolver&) = delete;
  StepSolver& operator=(const StepSolver&) = delete;
  StepSolver(StepSolver&& other) noexcept;
  StepSolver& operator=(StepSolver&& other) noexcept;

  /// Factorises A. Pre: A n×n, finite (InvalidArgument, as LuSolver).
  void factor(const Matrix& a);
  /// As factor(A) for an A known to be zero outside the band −kl ≤ j − i ≤ ku (the caller's
  /// guarantee, not checked): no scan for the band; finiteness checked within it.
  /// Pre: 0 ≤ kl, ku < n (InvalidArgument).
  void factor(const Matrix& a, Index kl, Index ku);
  /// As factor(A, b, b) for the matrix A in band storage (half-bandwidth b = a.bandwidth(),
  /// clamped to n − 1), without its dense form: the same factors bit for bit. Band storage
  /// keeps the n columns' bands contiguous ((2b + 1)·n doubles instead of n²), so forming and
  /// copying the matrix touches b/n of the memory (NFR-INT-4). A matrix the storage rule gives
  /// a dense kernel, or one that needs equilibration, is expanded into dense storage (an
  /// allocation: the time-stepping path asks storage_for first).
  /// Pre: a.size() == n (InvalidArgument); finite within the band (InvalidArgument).
  void factor(const BandMatrix& a);
  /// The storage factor() would choose for a matrix of bandwidths kl, ku (without
  /// equilibration): dense_small for n ≤ kStepSmallDense, banded by the BandRule, else dense.
  [[nodiscard]] StepStorage storage_for(Index kl, Index ku) const;
  /// As LuSolver::pivot_status: numerical_issue when min|u_ii| ≤ 1e-15·‖A‖₁/n.
  [[nodiscard]] Status pivot_status() const;
  /// x with A x = b (no allocation when x has size n). Pre: b.size() == n (InvalidArgument).
  void solve(const Vector& b, Vector& x) const;
  [[nodiscard]] StepStorage storage() const;
  /// Lower and upper bandwidth of the last matrix factorised (entries ≠ 0); found only when
  /// n > kStepSmallDense (0 otherwise).
  [[nodiscard]] Index lower_bandwidth() const;
  [[nodiscard]] Index upper_bandwidth() const;
  [[nodiscard]] Index size() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Cholesky factorisation LLᵀ of a symmetric positive definite A.
class CholeskySolver {
public:
  explicit CholeskySolver(const Matrix& a);
  ~CholeskySolver();
  CholeskySolver(const CholeskySolver&) = delete;
  CholeskySolver& operator=(const CholeskySolver&) = delete;
  CholeskySolver(CholeskySolver&& other) noexcept;
  CholeskySolver& operator=(CholeskySolver&& other) noexcept;

  /// numerical_issue when A is not (numerically) positive definite.
  [[nodiscard]] Status status() const;
  [[nodiscard]] Vector solve(const Vector& b) const;
  [[nodiscard]] Matrix solve(const Matrix& b) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct SymmetricEigenResult {
  Status status = Status::numerical_issue;
  Vector eigenvalues;   ///< ascending
  Matrix eigenvectors;  ///< columns, M-orthonormal: Φᵀ M Φ = I
};

/// K φ = λ M φ with K symmetric, M symmetric positive definite (only their lower triangles are
/// read). status numerical_issue when M is not positive definite.
[[nodiscard]] SymmetricEigenResult symmetric_generalized_eigen(const Matrix& k, const Matrix& m);

/// K φ = λ M φ with K = AᵀA given by its factor A (r×n, any r ≥ 1) and M symmetric positive
/// definite (lower triangle read): λ_i = σ_i² for the singular values σ_i of L⁻¹Aᵀ (M = LLᵀ),
/// φ_i = L⁻ᵀu_i from its left singular vectors (Golub & Van Loan 2013, Sec. 8.7). An eigenvalue
/// carries an error of order ε σ_max σ_i instead of the ε λ_max of K's eigen-solve, so the low
/// eigenvalues of a stiff pencil (λ_max/λ_1 ~ 10¹⁴) keep their digits. Eigenvalues ascending,
/// the n − r beyond A's rank zero; eigenvectors M-orthonormal. status numerical_issue when M is
/// not positive definite, no_convergence when the SVD fails.
[[nodiscard]] SymmetricEigenResult gram_generalized_eigen(const Matrix& a, const Matrix& m);

/// A factor R of a symmetric positive semi-definite 4×4 K (one element's stiffness): RᵀR = K on
/// K's range, from K's eigen-decomposition; the rows of the eigenvalues ≤ 10⁻¹⁰ λ_max (K's null
/// space, the element's rigid-body modes) are exactly zero, so that R maps a rigid-body motion
/// to zero to round-off of R itself, not of K's entries. rank: the non-zero rows (they come
/// first). status numerical_issue when an eigenvalue is < −10⁻¹⁰ λ_max (K indefinite).
struct SemidefiniteFactor {
  Status status = Status::numerical_issue;
  Matrix4 r = Matrix4::Zero();
  int rank = 0;
};
[[nodiscard]] SemidefiniteFactor semidefinite_factor(const Matrix4& k);

struct SymmetricEigenvalues {
  Status status = Status::numerical_issue;
  Vector eigenvalues;  ///< ascending
};

/// The eigenvalues of K φ = λ M φ alone, for banded K and M (K symmetric, M symmetric positive
/// definite; only their upper triangles are read), by LAPACK's dsbgv on band storage: O(n b²)
/// work for the half-bandwidth b (the largest |i − j| with K(i, j) or M(i, j) ≠ 0), where the
/// dense solver takes O(n³). status numerical_issue when M is not positive definite,
/// no_convergence when the tridiagonal QR iteration fails.
[[nodiscard]] SymmetricEigenvalues banded_generalized_eigenvalues(const Matrix& k, const Matrix& m);

struct GeneralEigenResult {
  Status status = Status::numerical_issue;
  ComplexVector eigenvalues;   ///< in the solver's order (unsorted)
  ComplexMatrix eigenvectors;  ///< columns; empty unless requested
};

/// A v = λ v for a real square A (real Schur form, then back-substitution when vectors wanted;
/// eigenvalues only: Eigen's Hessenberg reduction and LAPACK's dlahqr).
[[nodiscard]] GeneralEigenResult general_eigen(const Matrix& a, bool compute_eigenvectors);

/// The eigenvalues of the quadratic pencil (λ²M + λC + K) x = 0 nearest a shift, as a small
/// matrix: D = [0 I; −M⁻¹K −M⁻¹C] (5.4) restricted to the invariant subspace of its `count`
/// eigenvalues nearest σ. The eigenvalues of h are those λ, and its trace and determinant are
/// their sum and product, accurate to the residual of the subspace even where two of them
/// coalesce (a defective double λ, whose eigenvalues a QR solver gives only to O(√ε)).
struct NearEigenResult {
  Status status = Status::numerical_issue;
  ComplexMatrix h;     ///< count × count, the restriction of D (same units as λ: 1/s)
  int iterations = 0;  ///< subspace iterations made
};

/// Subspace iteration with (D − σI)⁻¹ (Saad 2011, Sec. 5.2 and 5.3), applied through the LU of
/// the n × n pencil Q(σ) = σ²M + σC + K: (D − σI)[x; y] = [a; b] is
/// x = −Q(σ)⁻¹(M b + (C + σM) a), y = a + σ x, so M⁻¹ is never formed; the pencil is Jacobi
/// scaled by diag(1/√|M_ii|) and the state is [x; y/ν] with ν = |σ| (similarities that keep
/// the eigenvalues and make them independent of the units, down to L = 1e-12 m). Converged when the
/// relative residual ‖T Z − Z G‖ / ‖T Z‖ of the orthonormal basis Z (G = Zᴴ T Z, T = (D − σI)⁻¹)
/// is ≤ 1e-13, or ≤ 1e-10 and no longer halving; then h = σI + G⁻¹. Its speed is the ratio
/// |λ_count − σ| / |λ_count+1 − σ| per iteration. status numerical_issue when Q(σ) is singular
/// (σ an eigenvalue) or G is, no_convergence after 60 iterations.
/// Pre: M, C, K square, of one size n ≥ 1, finite; σ finite; 1 ≤ count ≤ 2n (InvalidArgument).
[[nodiscard]] NearEigenResult quadratic_eigen_near(const Matrix& m, const Matrix& c,
                                                   const Matrix& k, Complex sigma, Index count);

/// Balances A in place for its eigenvalues: A ← S⁻¹ A S with S diagonal of powers of 2
/// (Parlett & Reinsch 1969; LAPACK's gebal without permutations), so that row and column norms
/// (off the diagonal) agree within a factor 2. The eigenvalues are unchanged (S is exact in
/// binary arithmetic); an eigenvector v of the balanced matrix is S v of the original.
/// A row or column that is zero off the diagonal is left as it is. Pre: A square, finite.
void balance(Matrix& a);

/// exp(A) for a real square A (scaling and squaring with a Padé approximant).
[[nodiscard]] Matrix matrix_exponential(const Matrix& a);

}  // namespace flexb::la
