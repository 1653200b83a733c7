// Driver test of the linear solvers module. Test plan (Eigen's style): random well-conditioned
// inputs, solve and multiply back; eigen-decompositions reconstruct the matrix; singular and
// indefinite inputs return a failure status; wrong dimensions and non-finite entries throw.
#include "linear_solvers/linear_solvers.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <cmath>

namespace la = flexb::la;
using flexb::testing::kSolverRoundOff;

namespace {
la::Matrix random_spd(const la::Index n) {
  const la::Matrix r = la::Matrix::Random(n, n);
  return r * r.transpose() + static_cast<double>(n) * la::identity(n);
}
}  // namespace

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
