// Module: linear solvers — the LU factorisation for sequences of systems (StepSolver, see
// linear_solvers.hpp). Three kernels behind one interface:
//   - banded: LAPACK's dgbtrf/dgbtrs (Anderson et al., LAPACK Users' Guide, 3rd ed., 1999) on
//     the band storage AB(kl + ku + i − j, j) = A(i, j), leading dimension 2kl + ku + 1 (the
//     fill-in of the row interchanges needs kl more rows);
//   - dense_small: the unblocked right-looking LU with partial pivoting (LAPACK's getf2) on
//     plain loops, for the small systems where a library call costs more than the arithmetic;
//   - dense: Eigen's blocked PartialPivLU.
// All three pivot by rows within the column (|l_ij| ≤ 1), so pivot_status's bound holds for
// each. A matrix that fails that test is equilibrated (equilibrate.hpp: power-of-two row and
// column factors, exact) and factorised again, and the test judges the scaled factors: a
// matrix the test passes unscaled is factorised as it is (its factors bit for bit those of
// the kernel alone, no cost added to the step), one that is singular only through the scale of
// its DOFs (a beam of micrometres: slopes l² below deflections) is solved as R A C.
#include "linear_solvers/linear_solvers.hpp"

#include "contracts/contracts.hpp"
#include "linear_solvers/band_lu.hpp"
#include "linear_solvers/equilibrate.hpp"

#include <Eigen/LU>
#include <lapacke.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace flexb::la {

namespace {

constexpr double kStepSingularRcond = 1e-15;  // as LuSolver's kSingularRcond (linear_solvers.cpp)

/// The lower and upper bandwidth of a: the largest i − j and j − i with a(i, j) ≠ 0.
std::pair<Index, Index> bandwidths(const Matrix& a) {
  const Index n = a.rows();
  Index kl = 0;
  Index ku = 0;
  for (Index j = 0; j < n; ++j) {
    const double* col = a.data() + j * n;
    for (Index i = 0; i < j - ku; ++i) {  // above the current upper band
      if (col[i] != 0.0) {
        ku = j - i;
        break;
      }
    }
    for (Index i = n - 1; i > j + kl; --i) {  // below the current lower band
      if (col[i] != 0.0) {
        kl = i - j;
        break;
      }
    }
  }
  return {kl, ku};
}

/// In-place LU with partial pivoting of the N×N column-major a (LAPACK getf2, right-looking,
/// column K at a time); piv[k] the row exchanged with k. A zero pivot column is left as it is
/// (pivot_status reports it). One instance per size N ≤ kStepSmallDense, each loop's trip count
/// fixed and the loops unrolled (NFR-INT-5): the operations and their order are getf2's, the
/// same for every N, so the factors are those of the loops over a run-time n to the last bit.
template <Index N, Index K>
inline void small_lu_column(double* a, Index* piv) {
  if constexpr (K < N) {
    double* ck = a + K * N;
    Index p = K;
    double best = std::abs(ck[K]);
#pragma GCC unroll 16
    for (Index i = K + 1; i < N; ++i) {
      if (std::abs(ck[i]) > best) {
        best = std::abs(ck[i]);
        p = i;
      }
    }
    piv[K] = p;
    if (p != K) {
#pragma GCC unroll 16
      for (Index j = 0; j < N; ++j) {
        std::swap(a[j * N + K], a[j * N + p]);
      }
    }
    if (best != 0.0) {
      const double inv = 1.0 / ck[K];
#pragma GCC unroll 16
      for (Index i = K + 1; i < N; ++i) {
        ck[i] *= inv;
      }
#pragma GCC unroll 16
      for (Index j = K + 1; j < N; ++j) {
        double* cj = a + j * N;
        const double akj = cj[K];
#pragma GCC unroll 16
        for (Index i = K + 1; i < N; ++i) {
          cj[i] -= ck[i] * akj;
        }
      }
    }
    small_lu_column<N, K + 1>(a, piv);
  }
}
template <Index N>
void small_lu_n(double* a, Index* piv) {
  small_lu_column<N, 0>(a, piv);
}
/// x ← A⁻¹x with the factors of small_lu_n (the row interchanges, then L y = P b, U x = y).
template <Index N>
void small_solve_n(const double* a, const Index* piv, double* x) {
#pragma GCC unroll 16
  for (Index k = 0; k < N; ++k) {
    std::swap(x[k], x[piv[k]]);
  }
#pragma GCC unroll 16
  for (Index j = 0; j < N; ++j) {  // L y = P b, unit diagonal, column by column
    const double xj = x[j];
    const double* cj = a + j * N;
#pragma GCC unroll 16
    for (Index i = j + 1; i < N; ++i) {
      x[i] -= cj[i] * xj;
    }
  }
#pragma GCC unroll 16
  for (Index j = N - 1; j >= 0; --j) {  // U x = y
    const double* cj = a + j * N;
    x[j] /= cj[j];
    const double xj = x[j];
#pragma GCC unroll 16
    for (Index i = 0; i < j; ++i) {
      x[i] -= cj[i] * xj;
    }
  }
}
using SmallLu = void (*)(double*, Index*);
using SmallSolve = void (*)(const double*, const Index*, double*);
template <Index... N>
constexpr std::array<SmallLu, sizeof...(N)> lu_table(std::integer_sequence<Index, N...> /*sizes*/) {
  return {&small_lu_n<N + 1>...};
}
template <Index... N>
constexpr std::array<SmallSolve, sizeof...(N)> solve_table(std::integer_sequence<Index, N...> /*sizes*/) {
  return {&small_solve_n<N + 1>...};
}
constexpr auto kSmallLu = lu_table(std::make_integer_sequence<Index, kStepSmallDense>{});
constexpr auto kSmallSolve = solve_table(std::make_integer_sequence<Index, kStepSmallDense>{});

/// The fixed-band kernels (band_lu.hpp) for kl = ku = 1 … kFixedBands: the bands of the
/// planar beam (3), of the spatial one (7) and of the nested beams; other bands go to LAPACK.
constexpr Index kFixedBands = 8;
using BandLu = Index (*)(Index, double*, Index*);
using BandSolve = void (*)(Index, const double*, const Index*, double*);
template <Index... K>
constexpr std::array<BandLu, sizeof...(K)> band_lu_table(std::integer_sequence<Index, K...> /*k*/) {
  return {&detail::band_lu<K + 1, K + 1>...};
}
template <Index... K>
constexpr std::array<BandSolve, sizeof...(K)> band_solve_table(
    std::integer_sequence<Index, K...> /*k*/) {
  return {&detail::band_solve<K + 1, K + 1>...};
}
constexpr auto kBandLu = band_lu_table(std::make_integer_sequence<Index, kFixedBands>{});
constexpr auto kBandSolve = band_solve_table(std::make_integer_sequence<Index, kFixedBands>{});

/// The rows of column j within a band of half-bandwidth b: max(0, j − b) … min(n − 1, j + b).
struct ColumnRows {
  Index first;
  Index last;
};
ColumnRows column_rows(const Index j, const Index n, const Index b) {
  return {std::max<Index>(0, j - b), std::min<Index>(n - 1, j + b)};
}

/// ‖A‖₁ over the band of a (half-bandwidth B, fixed: a full column's loop of 2B + 1 entries
/// unrolled, NFR-INT-4): each column's |a_ij| summed in the order of i, the largest sum kept
/// (a NaN sum is kept), as StepSolver::factor's loop for any band.
template <Index B>
double band_l1_norm(const BandMatrix& a) {
  const Index n = a.size();
  double l1 = 0.0;
  for (Index j = 0; j < n; ++j) {
    const double* col = a.column(j);
    const ColumnRows r = column_rows(j, n, B);
    double sum = 0.0;
    if (r.first == j - B && r.last == j + B) {
      for (Index i = j - B; i <= j + B; ++i) {
        sum += std::abs(col[i]);
      }
    } else {
      for (Index i = r.first; i <= r.last; ++i) {
        sum += std::abs(col[i]);
      }
    }
    // (a select, not a branch: which column's sum is the largest is no pattern to predict)
    l1 = !(sum <= l1) && !std::isnan(l1) ? sum : l1;
  }
  return l1;
}

/// A (half-bandwidth B, fixed) to LAPACK's band storage AB(2B + i − j, j), leading dimension
/// 3B + 1 (the fill-in rows not set: dgbtrf sets them), as factor_banded's loop for any band.
template <Index B>
void to_lapack_band(const BandMatrix& a, double* band) {
  const Index n = a.size();
  constexpr Index ld = 3 * B + 1;
  for (Index j = 0; j < n; ++j) {
    const double* col = a.column(j);
    double* dst = band + (2 * B - j + j * ld);
    const ColumnRows r = column_rows(j, n, B);
    if (r.first == j - B && r.last == j + B) {
      for (Index i = j - B; i <= j + B; ++i) {
        dst[i] = col[i];
      }
    } else {
      for (Index i = r.first; i <= r.last; ++i) {
        dst[i] = col[i];
      }
    }
  }
}

using BandNorm = double (*)(const BandMatrix&);
using BandCopy = void (*)(const BandMatrix&, double*);
template <Index... K>
constexpr std::array<BandNorm, sizeof...(K)> band_norm_table(
    std::integer_sequence<Index, K...> /*k*/) {
  return {&band_l1_norm<K + 1>...};
}
template <Index... K>
constexpr std::array<BandCopy, sizeof...(K)> band_copy_table(
    std::integer_sequence<Index, K...> /*k*/) {
  return {&to_lapack_band<K + 1>...};
}
constexpr auto kBandNorm = band_norm_table(std::make_integer_sequence<Index, kFixedBands>{});
constexpr auto kBandCopy = band_copy_table(std::make_integer_sequence<Index, kFixedBands>{});

}  // namespace

struct StepSolver::Impl {
  Index n = 0;
  BandRule rule = BandRule::quarter;
  StepStorage storage = StepStorage::dense_small;
  Index kl = 0;
  Index ku = 0;
  double l1_norm = 0.0;
  Matrix dense;                     // dense_small: the factors
  std::vector<Index> small_piv;     // dense_small: the row interchanges
  Eigen::PartialPivLU<Matrix> lu;   // dense
  std::vector<double> band;         // banded: AB, (2kl + ku + 1) × n
  std::vector<lapack_int> band_piv; // banded: ipiv (1-based, LAPACK's)
  std::vector<Index> fixed_piv;     // banded, fixed kernel: the row interchanges (0-based)
  bool fixed_band = false;          // banded: factorised by the fixed-band kernel
  bool band_singular = false;       // banded: gbtrf returned info > 0 (an exactly zero u_ii)
  bool equilibrated = false;        // the factors are of R A C (file comment)
  bool pivots_ok = false;           // pivots_pass() of the factors kept
  Eigen::VectorXi er;               // R = diag(2^er)
  Eigen::VectorXi ec;               // C = diag(2^ec)
  Matrix scaled;                    // R A C

  Matrix expanded;                  // factor(BandMatrix) on a dense kernel: the dense form

  [[nodiscard]] lapack_int ldab() const { return static_cast<lapack_int>(2 * kl + ku + 1); }
  [[nodiscard]] StepStorage storage_for(Index lower, Index upper) const;
  void factor_banded(const Matrix& a);
  /// factor_banded of a matrix in band storage (kl = ku = its bandwidth, set).
  void factor_banded(const BandMatrix& a);
  /// The band storage AB filled, then the factorisation (fixed kernel or LAPACK).
  void factor_band_storage();
  /// The storage for n, kl, ku (already set), then the factorisation.
  void factor_with(const Matrix& a);
  /// min |u_ii| > 1e-15·‖A‖₁/n and no exactly zero pivot (pivot_status).
  [[nodiscard]] bool pivots_pass() const;
  /// factor_with(a), and when the pivots fail, the same of R A C (file comment).
  void factor_equilibrated_if_needed(const Matrix& a);
};

void StepSolver::Impl::factor_banded(const Matrix& a) {
  const auto ld = static_cast<Index>(ldab());
  // No reallocation unless the band grew; no clearing: dgbtrf references only the band's rows
  // kl+1 … 2kl+ku+1 within the matrix and sets the fill-in rows 1 … kl itself (LAPACK's dgbtrf,
  // argument AB: "rows 1 to KL of the array need not be set"), so each factorisation's result
  // is independent of what an earlier one left there.
  band.resize(static_cast<std::size_t>(ld * n));
  for (Index j = 0; j < n; ++j) {
    const Index i0 = std::max<Index>(0, j - ku);
    const Index i1 = std::min<Index>(n - 1, j + kl);
    for (Index i = i0; i <= i1; ++i) {
      band[static_cast<std::size_t>(kl + ku + i - j + j * ld)] = a(i, j);
    }
  }
  factor_band_storage();
}

void StepSolver::Impl::factor_banded(const BandMatrix& a) {
  const auto ld = static_cast<Index>(ldab());
  band.resize(static_cast<std::size_t>(ld * n));  // (not cleared: factor_banded(Matrix))
  if (kl == ku && kl == a.bandwidth() && kl >= 1 && kl <= kFixedBands) {
    kBandCopy[static_cast<std::size_t>(kl - 1)](a, band.data());  // the loop below, unrolled
    factor_band_storage();
    return;
  }
  for (Index j = 0; j < n; ++j) {  // A(i, j) = a.column(j)[i] to AB(kl + ku + i − j, j)
    const Index i0 = std::max<Index>(0, j - ku);
    const Index i1 = std::min<Index>(n - 1, j + kl);
    const double* col = a.column(j);
    double* dst = band.data() + (kl + ku - j + j * ld);
    for (Index i = i0; i <= i1; ++i) {
      dst[i] = col[i];
    }
  }
  factor_band_storage();
}

void StepSolver::Impl::factor_band_storage() {
  fixed_band = kl == ku && kl >= 1 && kl <= kFixedBands;
  if (fixed_band) {  // LAPACK's operations without a call per column (band_lu.hpp)
    band_singular =
        kBandLu[static_cast<std::size_t>(kl - 1)](n, band.data(), fixed_piv.data()) > 0;
    return;
  }
  const auto ni = static_cast<lapack_int>(n);
  const lapack_int info = LAPACKE_dgbtrf_work(LAPACK_COL_MAJOR, ni, ni,
                                              static_cast<lapack_int>(kl),
                                              static_cast<lapack_int>(ku), band.data(), ldab(),
                                              band_piv.data());
  FLEXB_ASSERT(info >= 0);  // info < 0: an illegal argument, a programming error
  band_singular = info > 0;
}

StepSolver::StepSolver(const Index n, const BandRule rule) : impl_(std::make_unique<Impl>()) {
  require(n >= 1, "StepSolver", "n", static_cast<double>(n), "a size >= 1");
  impl_->n = n;
  impl_->rule = rule;
  impl_->band_piv.resize(static_cast<std::size_t>(n));
  impl_->fixed_piv.resize(static_cast<std::size_t>(n));
  if (n <= kStepSmallDense) {
    impl_->dense = Matrix::Zero(n, n);
    impl_->small_piv.resize(static_cast<std::size_t>(n));
  }
}
StepSolver::~StepSolver() = default;
StepSolver::StepSolver(StepSolver&&) noexcept = default;
StepSolver& StepSolver::operator=(StepSolver&&) noexcept = default;

namespace {
void require_square_of(const Matrix& a, const Index n) {
  if (a.rows() != n || a.cols() != n) {
    require(false, "StepSolver::factor", "A.rows()", static_cast<double>(a.rows()),
            "an n x n matrix, n = " + std::to_string(n) + " (cols = " +
                std::to_string(a.cols()) + ")");
  }
}
void require_finite_entries(const Matrix& a) {
  require(false, "StepSolver::factor", "max |entry|", max_abs(a), "finite entries only");
}
}  // namespace

StepStorage StepSolver::Impl::storage_for(const Index lower, const Index upper) const {
  if (n <= kStepSmallDense) {
    return StepStorage::dense_small;
  }
  if (4 * (lower + upper + 1) <= n ||
      (rule == BandRule::half && n >= 2 * kStepSmallDense && 2 * (lower + upper + 1) <= n)) {
    return StepStorage::banded;
  }
  return StepStorage::dense;
}

void StepSolver::Impl::factor_with(const Matrix& a) {
  storage = storage_for(kl, ku);
  switch (storage) {
    case StepStorage::dense_small:
      dense = a;
      kSmallLu[static_cast<std::size_t>(n - 1)](dense.data(), small_piv.data());
      break;
    case StepStorage::banded:
      factor_banded(a);
      break;
    case StepStorage::dense:
      lu.compute(a);
      break;
  }
}

StepStorage StepSolver::storage_for(const Index kl, const Index ku) const {
  return impl_->storage_for(kl, ku);
}

void StepSolver::factor(const BandMatrix& a) {
  Impl& m = *impl_;
  if (a.size() != m.n) {
    require(false, "StepSolver::factor", "A.size()", static_cast<double>(a.size()),
            "an n x n matrix, n = " + std::to_string(m.n));
  }
  const Index b = std::min<Index>(a.bandwidth(), m.n - 1);
  if (m.storage_for(b, b) != StepStorage::banded) {  // a dense kernel: the dense form
    m.expanded = a.to_dense();
    factor(m.expanded, b, b);
    return;
  }
  m.kl = b;
  m.ku = b;
  m.l1_norm = 0.0;
  if (b == a.bandwidth() && b >= 1 && b <= kFixedBands) {
    m.l1_norm = kBandNorm[static_cast<std::size_t>(b - 1)](a);  // the loop below, unrolled
  } else {
    for (Index j = 0; j < m.n; ++j) {  // ‖A‖₁ over the band, as factor(A, kl, ku)
      const double* col = a.column(j);
      double sum = 0.0;
      for (Index i = std::max<Index>(0, j - b); i <= std::min<Index>(m.n - 1, j + b); ++i) {
        sum += std::abs(col[i]);
      }
      if (!(sum <= m.l1_norm) && !std::isnan(m.l1_norm)) {  // (a NaN sum is kept)
        m.l1_norm = sum;
      }
    }
  }
  if (!std::isfinite(m.l1_norm) && !a.to_dense().allFinite()) {
    require(false, "StepSolver::factor", "max |entry|", max_abs(a.to_dense()),
            "finite entries only");
  }
  m.equilibrated = false;
  m.storage = StepStorage::banded;
  m.factor_banded(a);
  m.pivots_ok = m.pivots_pass();
  if (!m.pivots_ok) {  // equilibration (rare): as factor(A, kl, ku) of the dense form
    m.expanded = a.to_dense();
    m.factor_equilibrated_if_needed(m.expanded);
  }
}

void StepSolver::factor(const Matrix& a) {
  Impl& m = *impl_;
  require_square_of(a, m.n);
  if (!a.allFinite()) {
    require_finite_entries(a);
  }
  m.l1_norm = a.cwiseAbs().colwise().sum().maxCoeff();
  m.kl = 0;
  m.ku = 0;
  if (m.n > kStepSmallDense) {
    std::tie(m.kl, m.ku) = bandwidths(a);
  }
  m.factor_equilibrated_if_needed(a);
}

void StepSolver::factor(const Matrix& a, const Index kl, const Index ku) {
  Impl& m = *impl_;
  require_square_of(a, m.n);
  if (kl < 0 || kl >= m.n || ku < 0 || ku >= m.n) {  // (the message built only on failure)
    require(false, "StepSolver::factor", "kl + ku", static_cast<double>(kl + ku),
            "0 <= kl, ku < n = " + std::to_string(m.n));
  }
  m.kl = kl;
  m.ku = ku;
  m.l1_norm = 0.0;
  for (Index j = 0; j < m.n; ++j) {  // ‖A‖₁ over the band
    const double* col = a.data() + j * m.n;
    double sum = 0.0;
    for (Index i = std::max<Index>(0, j - ku); i <= std::min<Index>(m.n - 1, j + kl); ++i) {
      sum += std::abs(col[i]);
    }
    if (!(sum <= m.l1_norm) && !std::isnan(m.l1_norm)) {  // (a NaN sum is kept)
      m.l1_norm = sum;
    }
  }
  if (!std::isfinite(m.l1_norm) && !a.allFinite()) {  // (a finite A whose norm overflows passes)
    require_finite_entries(a);
  }
  m.factor_equilibrated_if_needed(a);
}

void StepSolver::Impl::factor_equilibrated_if_needed(const Matrix& a) {
  equilibrated = false;
  factor_with(a);
  pivots_ok = pivots_pass();
  if (pivots_ok) {
    return;
  }
  detail::equilibration_exponents(a, er, ec);
  detail::scale(a, er, ec, scaled);
  l1_norm = scaled.cwiseAbs().colwise().sum().maxCoeff();
  equilibrated = true;
  factor_with(scaled);
  pivots_ok = pivots_pass();
}

Status StepSolver::pivot_status() const {
  return impl_->pivots_ok ? Status::success : Status::numerical_issue;
}

bool StepSolver::Impl::pivots_pass() const {
  const Impl& m = *this;
  double smallest = HUGE_VAL;
  switch (m.storage) {
    case StepStorage::dense_small:
      smallest = m.dense.diagonal().cwiseAbs().minCoeff();
      break;
    case StepStorage::dense:
      smallest = m.lu.matrixLU().diagonal().cwiseAbs().minCoeff();
      break;
    case StepStorage::banded: {
      const auto ld = static_cast<Index>(m.ldab());
      for (Index j = 0; j < m.n; ++j) {  // u_jj is row kl + ku of AB
        smallest = std::min(smallest,
                            std::abs(m.band[static_cast<std::size_t>(m.kl + m.ku + j * ld)]));
      }
      break;
    }
  }
  return !m.band_singular && smallest > kStepSingularRcond * m.l1_norm / static_cast<double>(m.n);
}

void StepSolver::solve(const Vector& b, Vector& x) const {
  const Impl& m = *impl_;
  if (b.rows() != m.n) {
    require(false, "StepSolver::solve", "rhs.rows()", static_cast<double>(b.rows()),
            "as many rows as the matrix (" + std::to_string(m.n) + ")");
  }
  x = b;
  if (m.equilibrated) {
    detail::scale_vector(m.er, x);
  }
  switch (m.storage) {
    case StepStorage::dense_small:
      kSmallSolve[static_cast<std::size_t>(m.n - 1)](m.dense.data(), m.small_piv.data(),
                                                     x.data());
      break;
    case StepStorage::dense:
      x = m.lu.solve(x);  // (alias-safe: P b into x, then the triangular solves in place)
      break;
    case StepStorage::banded: {
      if (m.fixed_band) {
        kBandSolve[static_cast<std::size_t>(m.kl - 1)](m.n, m.band.data(), m.fixed_piv.data(),
                                                       x.data());
        break;
      }
      const auto ni = static_cast<lapack_int>(m.n);
      [[maybe_unused]] const lapack_int info = LAPACKE_dgbtrs_work(
          LAPACK_COL_MAJOR, 'N', ni, static_cast<lapack_int>(m.kl), static_cast<lapack_int>(m.ku),
          1, m.band.data(), m.ldab(), m.band_piv.data(), x.data(), ni);
      FLEXB_ASSERT(info == 0);
      break;
    }
  }
  if (m.equilibrated) {
    detail::scale_vector(m.ec, x);
  }
}

StepStorage StepSolver::storage() const { return impl_->storage; }
Index StepSolver::lower_bandwidth() const { return impl_->kl; }
Index StepSolver::upper_bandwidth() const { return impl_->ku; }
Index StepSolver::size() const { return impl_->n; }

}  // namespace flexb::la
