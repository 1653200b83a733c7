// Driver test of the linear solvers module. Test plan (Eigen's style): random well-conditioned
// inputs, solve and multiply back; eigen-decompositions reconstruct the matrix; singular and
// indefinite inputs return a failure status; wrong dimensions and non-finite entries throw.
#include "linear_solvers/linear_solvers.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/LU>  // determinant of the small restriction h

namespace la = flexb::la;
using flexb::testing::kSolverRoundOff;
using flexb::testing::kRoundOff;

namespace {
la::Matrix random_spd(const la::Index n) {
  const la::Matrix r = la::Matrix::Random(n, n);
  return r * r.transpose() + static_cast<double>(n) * la::identity(n);
}
}  // namespace

// A matrix singular only by the scale of its unknowns, as a beam's M at L = 1e-6 m (slopes l²
// below deflections): D A D with A well conditioned and D = diag(1, 1e-7, 1, 1e-7, …). The
// equilibrated LU judges R (D A D) C, whose condition is A's: status success, and the solution
// of (D A D) x = D b is D⁻¹ A⁻¹ b componentwise to round-off (kSolverRoundOff relative: the
// power-of-two scaling is exact); the determinant is det A · det D² (relative round-off).
// @req R-LA-2 R-HARD-3
TEST(LinearSolvers, LuSolverEquilibratesTheScaleOfTheUnknowns) {
  const la::Index n = 8;
  const la::Matrix a = la::Matrix::Random(n, n) + 9.0 * la::identity(n);
  la::Vector d(n);
  for (la::Index i = 0; i < n; ++i) {
    d(i) = i % 2 == 0 ? 1.0 : 1e-7;
  }
  const la::Matrix scaled = d.asDiagonal() * a * d.asDiagonal();
  const la::Vector b = la::Vector::Random(n);
  const la::LuSolver lu(scaled);
  EXPECT_EQ(lu.status(), la::Status::success);
  EXPECT_EQ(lu.pivot_status(), la::Status::success);
  const la::Vector expected = la::LuSolver(a).solve(b).cwiseQuotient(d);
  const la::Vector got = lu.solve(la::Vector(d.cwiseProduct(b)));
  for (la::Index i = 0; i < n; ++i) {
    EXPECT_LE(std::abs(got(i) - expected(i)), kSolverRoundOff * std::abs(expected(i))) << i;
  }
  const double det_expected = la::LuSolver(a).determinant() * std::pow(d.prod(), 2);
  EXPECT_LE(std::abs(lu.determinant() / det_expected - 1.0), kSolverRoundOff);
}

// @req R-LA-2
TEST(LinearSolvers, LuSolveMultipliesBack) {
  const la::Matrix a = la::Matrix::Random(9, 9) + 9.0 * la::identity(9);
  const la::Vector b = la::Vector::Random(9);
  la::LuSolver lu(a);
  ASSERT_EQ(lu.status(), la::Status::success);
  EXPECT_LE((a * lu.solve(b) - b).norm(), kSolverRoundOff * b.norm());
  const la::Matrix bb = la::Matrix::Random(9, 3);
  EXPECT_LE(la::max_abs(a * lu.solve(bb) - bb), kSolverRoundOff);
  EXPECT_GT(lu.rcond(), 0.01);
  EXPECT_EQ(lu.size(), 9);
  la::Matrix d(2, 2);
  d << 3.0, 1.0, 4.0, 2.0;  // det = 2
  EXPECT_NEAR(la::LuSolver(d).determinant(), 2.0, kSolverRoundOff);
  la::LuSolver moved(std::move(lu));
  EXPECT_EQ(moved.size(), 9);
}

// @req R-LA-2
TEST(LinearSolvers, LuReportsSingularMatrix) {
  la::Matrix a = la::Matrix::Random(4, 4);
  a.col(3) = a.col(0) + a.col(1);  // exactly dependent columns
  a.row(2) = a.row(0);
  const la::LuSolver lu(a);
  EXPECT_EQ(lu.status(), la::Status::numerical_issue);
  EXPECT_EQ(la::to_string(lu.status()), "numerical issue");
}

// @req R-LA-2 R-ERR-1
TEST(LinearSolvers, MisuseThrows) {
  EXPECT_THROW(la::LuSolver(la::zeros(2, 3)), flexb::InvalidArgument);
  la::Matrix bad = la::identity(2);
  bad(0, 1) = NAN;
  EXPECT_THROW(la::LuSolver{bad}, flexb::InvalidArgument);
  const la::LuSolver lu(la::identity(3));
  EXPECT_THROW((void)lu.solve(la::zeros(2)), flexb::InvalidArgument);
  EXPECT_THROW((void)lu.solve(la::zeros(2, 2)), flexb::InvalidArgument);
  EXPECT_THROW((void)la::symmetric_generalized_eigen(la::identity(2), la::identity(3)),
               flexb::InvalidArgument);
  EXPECT_THROW((void)la::general_eigen(la::zeros(0, 0), false), flexb::InvalidArgument);
}

// @req R-LA-2
TEST(LinearSolvers, CholeskySolveAndIndefinite) {
  const la::Matrix a = random_spd(8);
  const la::Vector b = la::Vector::Random(8);
  la::CholeskySolver llt(a);
  ASSERT_EQ(llt.status(), la::Status::success);
  EXPECT_LE((a * llt.solve(b) - b).norm(), kSolverRoundOff * b.norm());
  const la::Matrix bb = la::Matrix::Random(8, 2);
  EXPECT_LE(la::max_abs(a * llt.solve(bb) - bb), kSolverRoundOff * 10);
  la::CholeskySolver moved(std::move(llt));
  EXPECT_EQ(moved.status(), la::Status::success);
  EXPECT_THROW((void)moved.solve(la::zeros(3)), flexb::InvalidArgument);
  la::Matrix indefinite = la::identity(3);
  indefinite(1, 1) = -1.0;
  EXPECT_EQ(la::CholeskySolver(indefinite).status(), la::Status::numerical_issue);
}

// @req R-LA-3
TEST(LinearSolvers, GeneralizedSymmetricEigenReconstructs) {
  const la::Matrix k = random_spd(6);
  const la::Matrix m = random_spd(6);
  const auto r = la::symmetric_generalized_eigen(k, m);
  ASSERT_EQ(r.status, la::Status::success);
  for (la::Index i = 1; i < 6; ++i) {
    EXPECT_LE(r.eigenvalues(i - 1), r.eigenvalues(i));  // ascending
  }
  const la::Matrix& phi = r.eigenvectors;
  EXPECT_LE(la::max_abs(phi.transpose() * m * phi - la::identity(6)), kSolverRoundOff);
  EXPECT_LE(la::max_abs(k * phi - m * phi * r.eigenvalues.asDiagonal()),
            kSolverRoundOff * la::max_abs(k));
  la::Matrix not_pd = m;
  not_pd(0, 0) = -1.0;
  EXPECT_EQ(la::symmetric_generalized_eigen(k, not_pd).status, la::Status::numerical_issue);
}

// The factored solver (K = AᵀA given by A) gives the dense solver's eigenvalues and
// M-orthonormal eigenvectors on a random pair (A 9×6, M SPD; tolerance: eigen-solve round-off
// relative to the largest eigenvalue); a factor of fewer rows than columns (rank 3 of 6) gives
// three zero eigenvalues first. M not positive definite: numerical_issue; A's column count
// differing from M's size: InvalidArgument.
// @req R-LA-3
TEST(LinearSolvers, GramEigenEqualsTheDenseSolvers) {
  const la::Matrix a = la::Matrix::Random(9, 6);
  const la::Matrix m = random_spd(6);
  const la::Matrix k = a.transpose() * a;
  const auto dense = la::symmetric_generalized_eigen(k, m);
  const auto gram = la::gram_generalized_eigen(a, m);
  ASSERT_EQ(gram.status, la::Status::success);
  const double scale = dense.eigenvalues.cwiseAbs().maxCoeff();
  for (la::Index i = 0; i < 6; ++i) {
    EXPECT_NEAR(gram.eigenvalues(i), dense.eigenvalues(i), kSolverRoundOff * scale) << i;
  }
  const la::Matrix& phi = gram.eigenvectors;
  EXPECT_LE(la::max_abs(phi.transpose() * m * phi - la::identity(6)), kSolverRoundOff);
  EXPECT_LE(la::max_abs(k * phi - m * phi * gram.eigenvalues.asDiagonal()),
            kSolverRoundOff * la::max_abs(k));
  const la::Matrix low = la::Matrix::Random(3, 6);  // rank 3: λ1 = λ2 = λ3 = 0
  const auto deficient = la::gram_generalized_eigen(low, m);
  ASSERT_EQ(deficient.status, la::Status::success);
  ASSERT_EQ(deficient.eigenvalues.size(), 6);
  for (la::Index i = 0; i < 3; ++i) {
    EXPECT_EQ(deficient.eigenvalues(i), 0.0) << i;
    EXPECT_GT(deficient.eigenvalues(i + 3), 0.0) << i;
  }
  EXPECT_LE(la::max_abs(low * deficient.eigenvectors.leftCols(3)), kSolverRoundOff);
  la::Matrix not_pd = m;
  not_pd(0, 0) = -1.0;
  EXPECT_EQ(la::gram_generalized_eigen(a, not_pd).status, la::Status::numerical_issue);
  EXPECT_THROW((void)la::gram_generalized_eigen(a, la::identity(5)), flexb::InvalidArgument);
}

// semidefinite_factor of the Hermite element's bending stiffness pattern (rank 2: the rigid-body
// translation and rotation are its null space) gives RᵀR = K to round-off, two non-zero rows and
// R·(rigid-body mode) = 0 to round-off; an indefinite K is numerical_issue, a non-finite entry an
// InvalidArgument.
// @req R-LA-3
TEST(LinearSolvers, SemidefiniteFactorOfAnElementStiffness) {
  la::Matrix4 k;
  k << 12, 6, -12, 6, 6, 4, -6, 2, -12, -6, 12, -6, 6, 2, -6, 4;
  const la::SemidefiniteFactor f = la::semidefinite_factor(k);
  ASSERT_EQ(f.status, la::Status::success);
  EXPECT_EQ(f.rank, 2);
  EXPECT_LE(la::max_abs(f.r.transpose() * f.r - k), kRoundOff * 12.0);
  EXPECT_EQ(f.r.bottomRows(2).cwiseAbs().maxCoeff(), 0.0);
  const la::Vector4 translation(1.0, 0.0, 1.0, 0.0);
  const la::Vector4 rotation(0.0, 1.0, 1.0, 1.0);  // y = x, θ = 1 with the slopes scaled by l
  EXPECT_LE((f.r * translation).cwiseAbs().maxCoeff(), kRoundOff);
  EXPECT_LE((f.r * rotation).cwiseAbs().maxCoeff(), kRoundOff);
  la::Matrix4 indefinite = la::Matrix4::Identity();
  indefinite(2, 2) = -1.0;
  EXPECT_EQ(la::semidefinite_factor(indefinite).status, la::Status::numerical_issue);
  la::Matrix4 bad = k;
  bad(0, 0) = NAN;
  EXPECT_THROW((void)la::semidefinite_factor(bad), flexb::InvalidArgument);
}

// The banded eigenvalue solver (LAPACK dsbgv) gives the dense solver's eigenvalues on banded
// pairs of several half-bandwidths (0: diagonal; 3: the planar beam's; 5), each K symmetric and
// M positive definite (a banded random SPD: the band of R Rᵀ + n I with R banded). Tolerance:
// eigen-solve round-off relative to the largest eigenvalue. A non-positive-definite M is the
// status numerical_issue, sizes that differ an InvalidArgument.
// @req R-LA-3
TEST(LinearSolvers, BandedEigenvaluesEqualTheDenseSolvers) {
  const la::Index n = 14;
  const auto banded_spd = [n](const la::Index b) {
    la::Matrix r = la::Matrix::Random(n, n);
    for (la::Index i = 0; i < n; ++i) {
      for (la::Index j = 0; j < n; ++j) {
        if (j < i || j - i > b) {
          r(i, j) = 0.0;  // upper triangular with b super-diagonals: R Rᵀ has half-band b
        }
      }
    }
    return la::Matrix(r * r.transpose() + static_cast<double>(n) * la::identity(n));
  };
  for (const la::Index b : {0, 3, 5}) {
    const la::Matrix k = banded_spd(b);
    const la::Matrix m = banded_spd(b);
    const auto dense = la::symmetric_generalized_eigen(k, m);
    const auto banded = la::banded_generalized_eigenvalues(k, m);
    ASSERT_EQ(banded.status, la::Status::success) << "b = " << b;
    ASSERT_EQ(banded.eigenvalues.size(), n);
    const double scale = dense.eigenvalues.cwiseAbs().maxCoeff();
    for (la::Index i = 0; i < n; ++i) {
      EXPECT_NEAR(banded.eigenvalues(i), dense.eigenvalues(i), kSolverRoundOff * scale)
          << "b = " << b << ", i = " << i;
    }
  }
  la::Matrix not_pd = banded_spd(3);
  not_pd(0, 0) = -1.0;
  EXPECT_EQ(la::banded_generalized_eigenvalues(banded_spd(3), not_pd).status,
            la::Status::numerical_issue);
  EXPECT_THROW((void)la::banded_generalized_eigenvalues(banded_spd(3), la::identity(3)),
               flexb::InvalidArgument);
}

// @req R-LA-3
TEST(LinearSolvers, GeneralEigenOfRotationAndRandom) {
  la::Matrix rot(2, 2);
  rot << 0.0, -2.0, 2.0, 0.0;  // eigenvalues ±2i
  const auto r = la::general_eigen(rot, false);
  ASSERT_EQ(r.status, la::Status::success);
  EXPECT_NEAR(std::abs(r.eigenvalues(0).imag()), 2.0, kSolverRoundOff);
  EXPECT_NEAR(r.eigenvalues(0).real(), 0.0, kSolverRoundOff);
  EXPECT_EQ(r.eigenvectors.size(), 0);
  const la::Matrix a = la::Matrix::Random(7, 7);
  const auto v = la::general_eigen(a, true);
  ASSERT_EQ(v.status, la::Status::success);
  const la::ComplexMatrix ac = a.cast<la::Complex>();
  EXPECT_LE((ac * v.eigenvectors - v.eigenvectors * v.eigenvalues.asDiagonal()).norm(),
            kSolverRoundOff * 10);
}

// Balancing (Parlett–Reinsch) is a similarity by powers of 2: the eigenvalues stay, the
// off-diagonal row and column norms come within the factor 2 of the algorithm (±2 slack for the
// last power-of-4 step), and a zero column is left alone.
// @req R-STAB-1 R-LA-3
TEST(LinearSolvers, BalanceKeepsEigenvaluesAndEqualisesNorms) {
  const auto widely_scaled = [] {  // as D of (5.4); built twice (no copy: GCC 12's false
    la::Matrix m(3, 3);             // -Wmaybe-uninitialized on an Eigen copy at -O1)
    m << 1.0, 1e6, 1e-3, 1e-6, 2.0, 1e3, 1e2, 1e-4, 3.0;
    return m;
  };
  const la::Matrix a = widely_scaled();
  la::Matrix b = widely_scaled();
  la::balance(b);
  for (la::Index i = 0; i < 3; ++i) {
    EXPECT_EQ(b(i, i), a(i, i));  // a diagonal similarity keeps the diagonal
    const double c = b.col(i).cwiseAbs().sum() - std::abs(b(i, i));
    const double r = b.row(i).cwiseAbs().sum() - std::abs(b(i, i));
    EXPECT_LE(std::max(c / r, r / c), 4.0) << i;
  }
  const auto ea = la::general_eigen(a, false);
  const auto eb = la::general_eigen(b, false);
  ASSERT_EQ(ea.status, la::Status::success);
  ASSERT_EQ(eb.status, la::Status::success);
  // The characteristic polynomial is unchanged: each eigenvalue of b is one of a.
  for (la::Index i = 0; i < 3; ++i) {
    double nearest = HUGE_VAL;
    for (la::Index j = 0; j < 3; ++j) {
      nearest = std::min(nearest, std::abs(eb.eigenvalues(i) - ea.eigenvalues(j)));
    }
    EXPECT_LE(nearest, 1e-6 * std::abs(eb.eigenvalues(i)));  // a's own solve: ε‖a‖ ≈ 1e-10
  }
  la::Matrix z = la::Matrix::Identity(2, 2);
  z(0, 1) = 5.0;  // column 0 is zero off the diagonal: nothing to balance
  la::balance(z);
  EXPECT_EQ(z(0, 0), 1.0);
  EXPECT_EQ(z(0, 1), 5.0);
  EXPECT_EQ(z(1, 0), 0.0);
  EXPECT_EQ(z(1, 1), 1.0);
  la::Matrix bad = la::Matrix::Zero(2, 3);
  EXPECT_THROW(la::balance(bad), flexb::InvalidArgument);
}

// @req R-LA-3
TEST(LinearSolvers, MatrixExponentialOfRotationGenerator) {
  // exp([[0, −θ], [θ, 0]]) is the rotation by θ (closed form).
  const double theta = 0.7;
  la::Matrix g(2, 2);
  g << 0.0, -theta, theta, 0.0;
  const la::Matrix e = la::matrix_exponential(g);
  EXPECT_NEAR(e(0, 0), std::cos(theta), kSolverRoundOff);
  EXPECT_NEAR(e(1, 0), std::sin(theta), kSolverRoundOff);
  EXPECT_NEAR(e(0, 1), -std::sin(theta), kSolverRoundOff);
}

namespace {
/// A random matrix with lower bandwidth kl and upper bandwidth ku, diagonally dominant (well
/// conditioned), and a dense solve of it with Eigen's LU (LuSolver) for comparison.
la::Matrix random_banded(const la::Index n, const la::Index kl, const la::Index ku) {
  la::Matrix a = la::Matrix::Random(n, n);
  for (la::Index j = 0; j < n; ++j) {
    for (la::Index i = 0; i < n; ++i) {
      if (i - j > kl || j - i > ku) {
        a(i, j) = 0.0;
      }
    }
  }
  return a + static_cast<double>(kl + ku + 1) * la::identity(n);
}
}  // namespace

// The step solver's three kernels against Eigen's dense LU (LuSolver) on the same matrix:
// random banded matrices (kl = ku = 3, the planar beam's; kl = 2, ku = 5 unsymmetric) of
// n = 8 (fixed-loop kernel), 40 and 128 (LAPACK's gbtrf), and a full random n = 24 (Eigen's
// blocked LU), each refactorised with a second matrix of the same size. Expected: the solutions
// agree to round-off — ‖x_step − x_dense‖ ≤ 1e-10‖x_dense‖ (kSolverRoundOff: both are backward
// stable partial-pivot LUs of an O(1)-conditioned matrix) — and A x = b multiplies back.
// @req R-LA-4 R-LA-2
TEST(LinearSolvers, StepSolverAgreesWithDenseLuForEveryStorage) {
  struct Case {
    la::Index n, kl, ku;
    la::StepStorage storage;
  };
  for (const Case c : {Case{8, 3, 3, la::StepStorage::dense_small},
                       Case{40, 3, 3, la::StepStorage::banded},
                       Case{128, 2, 5, la::StepStorage::banded},
                       Case{24, 23, 23, la::StepStorage::dense}}) {
    la::StepSolver solver(c.n);
    for (int pass = 0; pass < 2; ++pass) {
      const la::Matrix a = random_banded(c.n, c.kl, c.ku);
      const la::Vector b = la::Vector::Random(c.n);
      solver.factor(a);
      ASSERT_EQ(solver.storage(), c.storage) << "n = " << c.n;
      ASSERT_EQ(solver.pivot_status(), la::Status::success);
      la::Vector x;
      solver.solve(b, x);
      const la::Vector x_dense = la::LuSolver(a).solve(b);
      EXPECT_LE((x - x_dense).norm(), kSolverRoundOff * x_dense.norm()) << "n = " << c.n;
      EXPECT_LE((a * x - b).norm(), kSolverRoundOff * b.norm()) << "n = " << c.n;
      if (c.storage == la::StepStorage::banded) {
        EXPECT_EQ(solver.lower_bandwidth(), c.kl);
        EXPECT_EQ(solver.upper_bandwidth(), c.ku);
      }
    }
    EXPECT_EQ(solver.size(), c.n);
  }
}

// The band rule (BandRule::half, the time step's): a matrix whose band fills more than a
// quarter but at most half of it is stored banded from n = 32 (kl = ku = 7, the spatial beam's
// 32 DOFs; kl = 3, ku = 9 unsymmetric at n = 48), while the default rule and a smaller n keep
// Eigen's dense LU (n = 24, kl = ku = 5) and a band within n/4 is banded under both (n = 40,
// kl = ku = 3). Expected: as the test above — the solution equals the dense LU's to
// kSolverRoundOff relative (both backward-stable partial-pivot LUs of an O(1)-conditioned
// matrix), and the default rule's storage is the one it was.
// @req R-LA-4 NFR-SPAT-3
TEST(LinearSolvers, StepSolverHalfBandRuleStoresWiderBandsBanded) {
  struct Case {
    la::Index n, kl, ku;
    la::StepStorage half, quarter;
  };
  for (const Case c : {Case{32, 7, 7, la::StepStorage::banded, la::StepStorage::dense},
                       Case{48, 3, 9, la::StepStorage::banded, la::StepStorage::dense},
                       Case{24, 5, 5, la::StepStorage::dense, la::StepStorage::dense},
                       Case{40, 3, 3, la::StepStorage::banded, la::StepStorage::banded}}) {
    la::StepSolver half(c.n, la::BandRule::half);
    la::StepSolver quarter(c.n);
    const la::Matrix a = random_banded(c.n, c.kl, c.ku);
    const la::Vector b = la::Vector::Random(c.n);
    half.factor(a, c.kl, c.ku);
    quarter.factor(a, c.kl, c.ku);
    EXPECT_EQ(half.storage(), c.half) << "n = " << c.n;
    EXPECT_EQ(quarter.storage(), c.quarter) << "n = " << c.n;
    ASSERT_EQ(half.pivot_status(), la::Status::success);
    la::Vector x;
    half.solve(b, x);
    const la::Vector x_dense = la::LuSolver(a).solve(b);
    EXPECT_LE((x - x_dense).norm(), kSolverRoundOff * x_dense.norm()) << "n = " << c.n;
  }
}

// Singular matrices through each kernel: an exactly zero column (gbtrf's info > 0, a zero
// pivot of the fixed-loop kernel) and an exactly zero row (singular whatever the scaling) give
// numerical_issue from pivot_status; a column 1e-17 times the others is singular only by its
// scale (unscaled, its pivot fails the test): equilibrated, it passes, and x solves to
// kSolverRoundOff relative per component (the scaled matrix is well conditioned, the scaling
// exact); misuse throws
// InvalidArgument; a moved solver works.
// @req R-LA-4 R-LA-2 R-ERR-1 R-HARD-3
TEST(LinearSolvers, StepSolverReportsSingularMatricesAndMisuse) {
  for (const la::Index n : {la::Index{6}, la::Index{40}, la::Index{20}}) {
    const la::Index band = n == 20 ? 19 : 2;  // n = 20: dense (Eigen)
    la::StepSolver solver(n);
    la::Matrix a = random_banded(n, band, band);
    a.col(n / 2).setZero();
    solver.factor(a);
    EXPECT_EQ(solver.pivot_status(), la::Status::numerical_issue) << "n = " << n;
    a = random_banded(n, band, band);
    a.row(n / 2).setZero();  // a zero row keeps its factor 1 in the equilibration
    solver.factor(a);
    EXPECT_EQ(solver.pivot_status(), la::Status::numerical_issue) << "n = " << n;
    a = random_banded(n, band, band);
    a.col(1) *= 1e-17;
    la::Vector x_true = la::Vector::LinSpaced(n, 1.0, 2.0);
    x_true(1) *= 1e17;  // its column's share of b is O(1), as the others'
    const la::Vector b = a * x_true;
    solver.factor(a);
    EXPECT_EQ(solver.pivot_status(), la::Status::success) << "n = " << n;
    la::Vector x;
    solver.solve(b, x);
    for (la::Index i = 0; i < n; ++i) {
      EXPECT_LE(std::abs(x(i) - x_true(i)), kSolverRoundOff * std::abs(x_true(i))) << n << ", " << i;
    }
  }
  EXPECT_THROW(la::StepSolver(0), flexb::InvalidArgument);
  la::StepSolver solver(3);
  EXPECT_THROW(solver.factor(la::identity(4)), flexb::InvalidArgument);
  la::Matrix bad = la::identity(3);
  bad(2, 0) = INFINITY;
  EXPECT_THROW(solver.factor(bad), flexb::InvalidArgument);
  solver.factor(la::identity(3));
  la::Vector x;
  EXPECT_THROW(solver.solve(la::zeros(2), x), flexb::InvalidArgument);
  la::StepSolver moved(std::move(solver));
  moved.solve(la::Vector::Ones(3), x);
  EXPECT_EQ(x, la::Vector::Ones(3));
}

namespace {
/// The band of a (half-bandwidth b) in band storage.
la::BandMatrix band_of(const la::Matrix& a, const la::Index b) {
  la::BandMatrix s(a.rows(), b);
  for (la::Index j = 0; j < a.cols(); ++j) {
    for (la::Index i = std::max<la::Index>(0, j - b); i <= std::min<la::Index>(a.rows() - 1, j + b);
         ++i) {
      s.column(j)[i] = a(i, j);
    }
  }
  return s;
}
}  // namespace

// factor(BandMatrix) (the step's matrix formed in band storage, NFR-INT-4) against
// factor(A, b, b) of the same matrix dense: the same entries reach the same kernel, so the
// solutions are equal bit for bit (EXPECT_EQ, no tolerance) — banded storage (n = 40, b = 3
// fixed kernel; n = 64, b = 10 LAPACK's gbtrf under the half rule), the dense kernels the
// storage rule picks for a band that fills the matrix (n = 8: fixed loops; n = 24, b = 5:
// Eigen), a column 1e-17 times the others (equilibrated, then solved as R A C) and an exactly
// zero column (numerical_issue). storage_for names the storage factor() takes. A band matrix of
// another size and a NaN entry (band or dense form, a column before the last) throw
// InvalidArgument.
// @req R-LA-4 NFR-INT-4
TEST(LinearSolvers, StepSolverFactorsBandStorageAsTheDenseMatrix) {
  struct Case {
    la::Index n, b;
    la::StepStorage storage;
    double column_scale;
  };
  for (const Case c : {Case{40, 3, la::StepStorage::banded, 1.0},
                       Case{64, 10, la::StepStorage::banded, 1.0},
                       Case{8, 3, la::StepStorage::dense_small, 1.0},
                       Case{24, 5, la::StepStorage::dense, 1.0},
                       Case{40, 3, la::StepStorage::banded, 1e-17},
                       Case{40, 3, la::StepStorage::banded, 0.0}}) {
    la::StepSolver from_band(c.n, la::BandRule::half);
    la::StepSolver from_dense(c.n, la::BandRule::half);
    EXPECT_EQ(from_band.storage_for(c.b, c.b), c.storage) << "n = " << c.n;
    la::Matrix a = random_banded(c.n, c.b, c.b);
    a.col(1) *= c.column_scale;
    const la::Vector rhs = la::Vector::Random(c.n);
    from_band.factor(band_of(a, c.b));
    from_dense.factor(a, c.b, c.b);
    EXPECT_EQ(from_band.storage(), from_dense.storage());
    EXPECT_EQ(from_band.pivot_status(), from_dense.pivot_status());
    EXPECT_EQ(from_band.pivot_status() == la::Status::success, c.column_scale != 0.0);
    if (c.column_scale == 0.0) {
      continue;
    }
    la::Vector x_band;
    la::Vector x_dense;
    from_band.solve(rhs, x_band);
    from_dense.solve(rhs, x_dense);
    EXPECT_EQ(x_band, x_dense) << "n = " << c.n << ", b = " << c.b;
  }
  la::StepSolver solver(40);
  EXPECT_THROW(solver.factor(la::BandMatrix(39, 3)), flexb::InvalidArgument);
  la::BandMatrix bad = band_of(random_banded(40, 3, 3), 3);
  bad.column(5)[6] = NAN;  // not in the last column: a later column's norm must not hide it
  EXPECT_THROW(solver.factor(bad), flexb::InvalidArgument);
  EXPECT_THROW(solver.factor(bad.to_dense(), 3, 3), flexb::InvalidArgument);
}

namespace {
// D = [0 I; −M⁻¹K −M⁻¹C] (5.4), formed densely, for comparison with the shift-and-invert path.
la::Matrix state_matrix(const la::Matrix& m, const la::Matrix& c, const la::Matrix& k) {
  const la::Index n = m.rows();
  la::Matrix d = la::zeros(2 * n, 2 * n);
  d.topRightCorner(n, n) = la::identity(n);
  const la::LuSolver lu(m);
  d.bottomLeftCorner(n, n) = -lu.solve(k);
  d.bottomRightCorner(n, n) = -lu.solve(c);
  return d;
}

// The sum and product of the count eigenvalues of D nearest sigma, from the dense QR.
std::pair<la::Complex, la::Complex> nearest_sum_product(const la::Matrix& d, const la::Complex sigma,
                                                        const la::Index count) {
  const auto e = la::general_eigen(d, false);
  std::vector<la::Complex> v(e.eigenvalues.data(), e.eigenvalues.data() + e.eigenvalues.size());
  std::sort(v.begin(), v.end(), [&](const la::Complex a, const la::Complex b) {
    return std::abs(a - sigma) < std::abs(b - sigma);
  });
  la::Complex sum = 0.0;
  la::Complex product = 1.0;
  for (la::Index i = 0; i < count; ++i) {
    sum += v[static_cast<std::size_t>(i)];
    product *= v[static_cast<std::size_t>(i)];
  }
  return {sum, product};
}
}  // namespace

// Identity on random pencils (Eigen's style): M symmetric positive definite, C and K general,
// n = 6. For shifts beside each eigenvalue of D and at their real parts, and each count of 1 to
// 3 whose nearest eigenvalues are set apart from the next (distance ratio ≤ 0.5, so that the
// iteration converges and the set is unambiguous), h's trace and determinant are the sum and
// product of the eigenvalues of D nearest σ. Tolerance 1e-10 relative: the QR eigenvalues of
// the reference carry ε‖D‖ times their condition (‖D‖ ≈ 10).
// @req R-LA-5
TEST(QuadraticEigenNear, TraceAndDeterminantAreTheNearestEigenvaluesOfD) {
  const la::Index n = 6;
  const la::Matrix m = random_spd(n);
  const la::Matrix c = la::Matrix::Random(n, n);
  const la::Matrix k = random_spd(n) + la::Matrix::Random(n, n);
  const la::Matrix d = state_matrix(m, c, k);
  const auto e = la::general_eigen(d, false);
  ASSERT_EQ(e.status, la::Status::success);
  int compared = 0;
  for (la::Index i = 0; i < e.eigenvalues.size(); ++i) {
    const la::Complex l = e.eigenvalues(i);
    for (const la::Complex sigma : {l + la::Complex(0.01, 0.02), la::Complex(l.real(), 0.0)}) {
      std::vector<double> dist;
      for (la::Index j = 0; j < e.eigenvalues.size(); ++j) {
        dist.push_back(std::abs(e.eigenvalues(j) - sigma));
      }
      std::sort(dist.begin(), dist.end());
      for (la::Index count = 1; count <= 3; ++count) {
        if (dist[static_cast<std::size_t>(count - 1)] > 0.5 * dist[static_cast<std::size_t>(count)]) {
          continue;
        }
        const la::NearEigenResult r = la::quadratic_eigen_near(m, c, k, sigma, count);
        ASSERT_EQ(r.status, la::Status::success) << sigma << " " << count;
        ASSERT_EQ(r.h.rows(), count);
        EXPECT_GE(r.iterations, 1);
        const auto [sum, product] = nearest_sum_product(d, sigma, count);
        const la::Complex det = r.h.determinant();
        EXPECT_LE(std::abs(r.h.trace() - sum), 1e-10 * std::max(1.0, std::abs(sum))) << sigma;
        EXPECT_LE(std::abs(det - product), 1e-10 * std::max(1.0, std::abs(product))) << sigma;
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 12);  // every eigenvalue at least once (12 of D)
}

// A critically damped mode (ω = 3 rad/s: c = 2ω, k = ω², a defective double λ = −ω) beside an
// oscillatory one, both rotated by an orthogonal Q so that no matrix is diagonal (M = I). Near
// σ = −ω + 0.05 the two nearest eigenvalues are the defective pair: tr h = −2ω and
// tr(h)² − 4 det h = (λa − λb)² = 0 within 64 ε ω² (the residual-limited sum and product; the
// pair itself is O(√ε) sensitive, 1e-8 apart in the QR of D).
// @req R-LA-5
TEST(QuadraticEigenNear, DefectivePairKeepsItsSymmetricFunctions) {
  const double omega = 3.0;
  la::Matrix q(2, 2);
  q << 0.6, -0.8, 0.8, 0.6;
  la::Matrix c0 = la::zeros(2, 2);
  la::Matrix k0 = la::zeros(2, 2);
  c0(0, 0) = 2.0 * omega;
  k0(0, 0) = omega * omega;
  c0(1, 1) = 0.1;
  k0(1, 1) = 100.0;
  const la::Matrix c = q.transpose() * c0 * q;
  const la::Matrix k = q.transpose() * k0 * q;
  const la::NearEigenResult r =
      la::quadratic_eigen_near(la::identity(2), c, k, la::Complex(-omega + 0.05, 0.0), 2);
  ASSERT_EQ(r.status, la::Status::success);
  const la::Complex tr = r.h.trace();
  const la::Complex indicator = tr * tr - 4.0 * r.h.determinant();
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_NEAR(tr.real(), -2.0 * omega, 64.0 * eps * omega);
  EXPECT_LE(std::abs(indicator), 64.0 * eps * omega * omega);
}

// Failures are a status: a shift that is an eigenvalue (M = I, C = 0, K = diag(4, 9): λ = ±2i,
// ±3i; σ = 2i makes σ²M + K singular) is numerical_issue; a shift at the same distance from
// every eigenvalue (K = I: λ = ±i, each double; σ = 0) leaves one vector turning for ever,
// no_convergence. Each pre-condition violated throws.
// @req R-LA-5
TEST(QuadraticEigenNear, FailuresAreStatusesAndMisuseThrows) {
  la::Matrix k = la::zeros(2, 2);
  k(0, 0) = 4.0;
  k(1, 1) = 9.0;
  const la::Matrix zero = la::zeros(2, 2);
  EXPECT_EQ(la::quadratic_eigen_near(la::identity(2), zero, k, la::Complex(0.0, 2.0), 1).status,
            la::Status::numerical_issue);
  const la::NearEigenResult turning =
      la::quadratic_eigen_near(la::identity(2), zero, la::identity(2), la::Complex(0.0, 0.0), 1);
  EXPECT_EQ(turning.status, la::Status::no_convergence);
  EXPECT_EQ(turning.iterations, 60);
  const la::Matrix i2 = la::identity(2);
  EXPECT_THROW((void)la::quadratic_eigen_near(i2, la::identity(3), i2, 0.0, 1),
               flexb::InvalidArgument);
  EXPECT_THROW((void)la::quadratic_eigen_near(la::zeros(0, 0), la::zeros(0, 0), la::zeros(0, 0),
                                              0.0, 1),
               flexb::InvalidArgument);
  la::Matrix nan = i2;
  nan(1, 0) = std::nan("");
  EXPECT_THROW((void)la::quadratic_eigen_near(i2, nan, i2, 0.0, 1), flexb::InvalidArgument);
  EXPECT_THROW((void)la::quadratic_eigen_near(i2, i2, i2, la::Complex(HUGE_VAL, 0.0), 1),
               flexb::InvalidArgument);
  EXPECT_THROW((void)la::quadratic_eigen_near(i2, i2, i2, 0.0, 0), flexb::InvalidArgument);
  EXPECT_THROW((void)la::quadratic_eigen_near(i2, i2, i2, 0.0, 5), flexb::InvalidArgument);
}
