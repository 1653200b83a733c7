#include "linear_solvers/linear_solvers.hpp"

#include "contracts/contracts.hpp"
#include "linear_solvers/equilibrate.hpp"

#include <algorithm>
#include <vector>

#include <lapacke.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>
#include <string>

namespace flexb::la {

std::string_view to_string(const Status status) {
  switch (status) {
    case Status::success:
      return "success";
    case Status::numerical_issue:
      return "numerical issue";
    case Status::no_convergence:
      return "no convergence";
  }
  return "unknown";
}

namespace {
// The messages are built only on failure: a check that passes allocates nothing (the
// time-stepping loop factorises and solves every step, NFR-INT-3).
void require_square_finite(const Matrix& a, const std::string_view where) {
  if (a.rows() != a.cols() || a.rows() < 1) {
    require(false, where, "cols", static_cast<double>(a.cols()),
            "a non-empty square matrix (rows = " + std::to_string(a.rows()) + ")");
  }
  if (!a.allFinite()) {
    require(false, where, "max |entry|", max_abs(a), "finite entries only");
  }
}
void require_rows(const Index rows, const Index n, const std::string_view where) {
  if (rows != n) {
    require(false, where, "rhs.rows()", static_cast<double>(rows),
            "as many rows as the matrix (" + std::to_string(n) + ")");
  }
}
constexpr double kSingularRcond = 1e-15;  // below this, κ exceeds 1/ε: the solve has no digits
}  // namespace

struct LuSolver::Impl {
  Eigen::PartialPivLU<Matrix> lu;  // of R A C (equilibrate.hpp)
  Eigen::VectorXi er;              // R = diag(2^er)
  Eigen::VectorXi ec;              // C = diag(2^ec)
  Matrix scaled;                   // R A C (storage reused by factor())
  double l1_norm = 0.0;            // ‖R A C‖₁ (for pivot_status)
};

LuSolver::LuSolver(const Matrix& a) : impl_(std::make_unique<Impl>()) { factor(a); }

void LuSolver::factor(const Matrix& a) {
  require_square_finite(a, "LuSolver");
  Impl& m = *impl_;
  detail::equilibration_exponents(a, m.er, m.ec);
  detail::scale(a, m.er, m.ec, m.scaled);
  m.l1_norm = m.scaled.cwiseAbs().colwise().sum().maxCoeff();
  m.lu.compute(m.scaled);
}

void LuSolver::solve(const Vector& b, Vector& x) const {
  require_rows(b.rows(), size(), "LuSolver::solve");
  const Impl& m = *impl_;
  x = b;
  detail::scale_vector(m.er, x);
  x = m.lu.solve(x);  // (alias-safe: P b into x, then the triangular solves in place)
  detail::scale_vector(m.ec, x);
}

Status LuSolver::pivot_status() const {
  const double smallest = impl_->lu.matrixLU().diagonal().cwiseAbs().minCoeff();
  const auto n = static_cast<double>(size());
  return smallest > kSingularRcond * impl_->l1_norm / n ? Status::success
                                                        : Status::numerical_issue;
}
LuSolver::~LuSolver() = default;
LuSolver::LuSolver(LuSolver&&) noexcept = default;
LuSolver& LuSolver::operator=(LuSolver&&) noexcept = default;

Status LuSolver::status() const {
  const double rc = impl_->lu.rcond();
  return (std::isfinite(rc) && rc >= kSingularRcond) ? Status::success : Status::numerical_issue;
}
Vector LuSolver::solve(const Vector& b) const {
  Vector x;
  solve(b, x);
  return x;
}
Matrix LuSolver::solve(const Matrix& b) const {
  require_rows(b.rows(), size(), "LuSolver::solve");
  const Impl& m = *impl_;
  Matrix x(b.rows(), b.cols());
  for (Index i = 0; i < b.rows(); ++i) {
    for (Index j = 0; j < b.cols(); ++j) {
      x(i, j) = std::ldexp(b(i, j), m.er(i));
    }
  }
  x = m.lu.solve(x);  // (alias-safe: P b into x, then the triangular solves in place)
  for (Index i = 0; i < x.rows(); ++i) {
    x.row(i) *= std::ldexp(1.0, m.ec(i));
  }
  return x;
}
double LuSolver::determinant() const {
  // det A = det(R A C) / (det R det C), the exponents summed (no overflow of the factors).
  const Impl& m = *impl_;
  return std::ldexp(m.lu.determinant(), -(m.er.sum() + m.ec.sum()));
}
double LuSolver::rcond() const { return impl_->lu.rcond(); }
Index LuSolver::size() const { return impl_->lu.rows(); }

struct CholeskySolver::Impl {
  Eigen::LLT<Matrix> llt;
};

CholeskySolver::CholeskySolver(const Matrix& a) : impl_(std::make_unique<Impl>()) {
  require_square_finite(a, "CholeskySolver");
  impl_->llt.compute(a);
}
CholeskySolver::~CholeskySolver() = default;
CholeskySolver::CholeskySolver(CholeskySolver&&) noexcept = default;
CholeskySolver& CholeskySolver::operator=(CholeskySolver&&) noexcept = default;

Status CholeskySolver::status() const {
  return impl_->llt.info() == Eigen::Success ? Status::success : Status::numerical_issue;
}
Vector CholeskySolver::solve(const Vector& b) const {
  require_rows(b.rows(), impl_->llt.rows(), "CholeskySolver::solve");
  return impl_->llt.solve(b);
}
Matrix CholeskySolver::solve(const Matrix& b) const {
  require_rows(b.rows(), impl_->llt.rows(), "CholeskySolver::solve");
  return impl_->llt.solve(b);
}

SymmetricEigenResult symmetric_generalized_eigen(const Matrix& k, const Matrix& m) {
  require_square_finite(k, "symmetric_generalized_eigen (K)");
  require_square_finite(m, "symmetric_generalized_eigen (M)");
  require(m.rows() == k.rows(), "symmetric_generalized_eigen", "M.rows()",
          static_cast<double>(m.rows()), "the size of K (" + std::to_string(k.rows()) + ")");
  SymmetricEigenResult result;
  const Eigen::LLT<Matrix> llt(m);
  if (llt.info() != Eigen::Success) {
    result.status = Status::numerical_issue;
    return result;
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(k, m);
  if (solver.info() != Eigen::Success) {
    result.status = Status::no_convergence;
    return result;
  }
  result.status = Status::success;
  result.eigenvalues = solver.eigenvalues();
  result.eigenvectors = solver.eigenvectors();
  return result;
}

SymmetricEigenResult gram_generalized_eigen(const Matrix& a, const Matrix& m) {
  require_square_finite(m, "gram_generalized_eigen (M)");
  if (a.rows() < 1 || a.cols() != m.rows() || !a.allFinite()) {
    require(false, "gram_generalized_eigen", "A.cols()", static_cast<double>(a.cols()),
            "the size of M (" + std::to_string(m.rows()) + "), at least one row, finite entries");
  }
  SymmetricEigenResult result;
  const Eigen::LLT<Matrix> llt(m);
  if (llt.info() != Eigen::Success) {
    result.status = Status::numerical_issue;
    return result;
  }
  Matrix bt = llt.matrixL().solve(a.transpose());  // L⁻¹Aᵀ, n×r (overwritten by dgesvd)
  // LAPACK's dgesvd (Householder bidiagonalisation, implicit QR; Anderson et al. 1999): full U,
  // no V. Each σ to ε σ_max absolutely, as any backward-stable SVD. (Eigen's BDCSVD gives the
  // same, but its templates tripled this module's compile time.)
  const Index n = m.rows();
  const Index k = std::min(n, bt.cols());  // singular values, descending
  Vector sigma(k);
  Matrix u(n, n);
  std::vector<double> superb(static_cast<std::size_t>(std::max<Index>(k - 1, 1)));
  double no_vt = 0.0;
  const lapack_int info = LAPACKE_dgesvd(
      LAPACK_COL_MAJOR, 'A', 'N', static_cast<lapack_int>(n), static_cast<lapack_int>(bt.cols()),
      bt.data(), static_cast<lapack_int>(n), sigma.data(), u.data(), static_cast<lapack_int>(n),
      &no_vt, 1, superb.data());
  if (info != 0) {
    result.status = info > 0 ? Status::no_convergence : Status::numerical_issue;
    return result;
  }
  result.eigenvalues = Vector::Zero(n);
  for (Index i = 0; i < k; ++i) {
    result.eigenvalues(n - 1 - i) = sigma(i) * sigma(i);
  }
  result.eigenvectors = llt.matrixU().solve(u.rowwise().reverse());
  result.status = Status::success;
  return result;
}

SemidefiniteFactor semidefinite_factor(const Matrix4& k) {
  if (!k.allFinite()) {
    require(false, "semidefinite_factor", "max |entry|", max_abs(k), "finite entries only");
  }
  constexpr double kNullTolerance = 1e-10;  // relative to λ_max: far above ε, far below the
                                            // smallest non-zero eigenvalue of an element
  const Eigen::SelfAdjointEigenSolver<Matrix4> eig(k);
  SemidefiniteFactor f;
  const double top = eig.eigenvalues().cwiseAbs().maxCoeff();
  if (eig.info() != Eigen::Success || eig.eigenvalues()(0) < -kNullTolerance * top) {
    return f;
  }
  f.status = Status::success;
  for (Index q = 3; q >= 0; --q) {  // descending: the non-zero rows first
    const double d = eig.eigenvalues()(q);
    if (d > kNullTolerance * top) {
      f.r.row(f.rank) = std::sqrt(d) * eig.eigenvectors().col(q).transpose();
      ++f.rank;
    }
  }
  return f;
}

namespace {

/// The largest |i − j| with k(i, j) ≠ 0 or m(i, j) ≠ 0 over the upper triangles.
Index half_bandwidth(const Matrix& k, const Matrix& m) {
  Index b = 0;
  for (Index j = 0; j < k.cols(); ++j) {
    for (Index i = 0; i < j - b; ++i) {
      if (k(i, j) != 0.0 || m(i, j) != 0.0) {
        b = j - i;
        break;
      }
    }
  }
  return b;
}

/// LAPACK's upper band storage of a: ab(b + i − j, j) = a(i, j), max(0, j − b) ≤ i ≤ j.
std::vector<double> upper_band(const Matrix& a, const Index b) {
  const Index n = a.cols();
  std::vector<double> ab(static_cast<std::size_t>((b + 1) * n), 0.0);
  for (Index j = 0; j < n; ++j) {
    for (Index i = std::max<Index>(0, j - b); i <= j; ++i) {
      ab[static_cast<std::size_t>((b + i - j) + j * (b + 1))] = a(i, j);
    }
  }
  return ab;
}

}  // namespace

SymmetricEigenvalues banded_generalized_eigenvalues(const Matrix& k, const Matrix& m) {
  require_square_finite(k, "banded_generalized_eigenvalues (K)");
  require_square_finite(m, "banded_generalized_eigenvalues (M)");
  require(m.rows() == k.rows(), "banded_generalized_eigenvalues", "M.rows()",
          static_cast<double>(m.rows()), "the size of K (" + std::to_string(k.rows()) + ")");
  const Index n = k.rows();
  const Index b = half_bandwidth(k, m);
  std::vector<double> ab = upper_band(k, b);
  std::vector<double> bb = upper_band(m, b);
  std::vector<double> w(static_cast<std::size_t>(n), 0.0);
  std::vector<double> work(static_cast<std::size_t>(3 * n), 0.0);
  double z = 0.0;  // not referenced: eigenvalues only
  const auto ni = static_cast<lapack_int>(n);
  const auto bi = static_cast<lapack_int>(b);
  const lapack_int info = LAPACKE_dsbgv_work(LAPACK_COL_MAJOR, 'N', 'U', ni, bi, bi, ab.data(),
                                             bi + 1, bb.data(), bi + 1, w.data(), &z, 1,
                                             work.data());
  SymmetricEigenvalues r;
  if (info != 0) {  // > n: M not positive definite; in (0, n]: no convergence
    r.status = info > ni ? Status::numerical_issue : Status::no_convergence;
    return r;
  }
  r.status = Status::success;
  r.eigenvalues = Eigen::Map<const Vector>(w.data(), n);
  return r;
}

namespace {

// Eigenvalues only: the Householder reduction to Hessenberg form by Eigen's
// HessenbergDecomposition (Golub & Van Loan 2013, Alg. 7.4.2), then LAPACK's (Anderson et al.
// 1999) double-shift QR dlahqr without the Schur form (wantt = wantz = false), which updates
// only the active window — Eigen's RealSchur forms the whole quasi-triangular T even when no
// vectors are wanted, about twice the work. Eigen's reduction rather than LAPACK's dgehrd: the
// blocked dgehrd spends its time in the reference BLAS's dgemv, dger and dgemm, and took 2.6 ms
// at n = 160 against Eigen's vectorised 1.1 ms (NFR-STAB-3; 47 % of the 40-element sweep was
// dgehrd). dlahqr rather than dhseqr: above n = 75 dhseqr switches to the multi-shift sweeps
// with aggressive early deflation, whose matrix products with a reference BLAS cost more than
// they save at the sizes here (2n ≤ a few hundred). LAPACK is compiled optimised whatever
// flexb's build (the test build runs the sweeps' eigenvalues under the sanitizers). The caller
// balances (balance() below).
extern "C" void dlahqr_(const lapack_int* wantt, const lapack_int* wantz, const lapack_int* n,
                        const lapack_int* ilo, const lapack_int* ihi, double* h,
                        const lapack_int* ldh, double* wr, double* wi, const lapack_int* iloz,
                        const lapack_int* ihiz, double* z, const lapack_int* ldz,
                        lapack_int* info);

GeneralEigenResult lapack_eigenvalues(const Matrix& a) {
  GeneralEigenResult result;
  const auto n = static_cast<lapack_int>(a.rows());
  Matrix h = Eigen::HessenbergDecomposition<Matrix>(a).matrixH();  // zero below the subdiagonal
  Vector wr(a.rows());
  Vector wi(a.rows());
  const lapack_int no = 0;
  const lapack_int one = 1;
  lapack_int info = 0;
  double no_z = 0.0;
  dlahqr_(&no, &no, &n, &one, &n, h.data(), &n, wr.data(), wi.data(), &one, &one, &no_z, &one,
          &info);
  if (info != 0) {
    result.status = info > 0 ? Status::no_convergence : Status::numerical_issue;
    return result;
  }
  result.status = Status::success;
  result.eigenvalues.resize(a.rows());
  for (Index i = 0; i < a.rows(); ++i) {
    result.eigenvalues(i) = Complex(wr(i), wi(i));
  }
  return result;
}

}  // namespace

GeneralEigenResult general_eigen(const Matrix& a, const bool compute_eigenvectors) {
  require_square_finite(a, "general_eigen");
  if (!compute_eigenvectors) {
    return lapack_eigenvalues(a);
  }
  GeneralEigenResult result;
  const Eigen::EigenSolver<Matrix> solver(a, compute_eigenvectors);
  if (solver.info() != Eigen::Success) {
    result.status = Status::no_convergence;
    return result;
  }
  result.status = Status::success;
  result.eigenvalues = solver.eigenvalues();
  if (compute_eigenvectors) {
    result.eigenvectors = solver.eigenvectors();
  }
  return result;
}

void balance(Matrix& a) {
  require_square_finite(a, "balance");
  constexpr double radix = 2.0;
  constexpr double radix2 = radix * radix;
  constexpr int kMaxSweeps = 100;  // converges in a few sweeps; the bound only guards a cycle
  const Index n = a.rows();
  bool done = false;
  for (int sweep = 0; sweep < kMaxSweeps && !done; ++sweep) {
    done = true;
    for (Index i = 0; i < n; ++i) {
      double c = 0.0;  // off-diagonal column and row norms (1-norms)
      double r = 0.0;
      const double* const column = a.data() + i * n;  // column-major storage (Eigen's default)
      const double* const row = a.data() + i;
      for (Index j = 0; j < n; ++j) {
        if (j != i) {
          c += std::abs(column[j]);
          r += std::abs(row[j * n]);
        }
      }
      if (c == 0.0 || r == 0.0) {
        continue;
      }
      const double s = c + r;
      double f = 1.0;
      while (c < r / radix) {
        f *= radix;
        c *= radix2;
      }
      while (c > r * radix) {
        f /= radix;
        c /= radix2;
      }
      if ((c + r) / f < 0.95 * s) {
        done = false;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
}

Matrix matrix_exponential(const Matrix& a) {
  require_square_finite(a, "matrix_exponential");
  return a.exp();
}

}  // namespace flexb::la
