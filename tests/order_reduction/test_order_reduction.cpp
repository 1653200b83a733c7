// Driver test of the order reduction module. Test plan: (1) a single DOF m ÿ + c ẏ + k y = 0,
// whose two eigenvalues (−c ± √(c² − 4mk))/(2m) are known in closed form, under- and
// over-damped; (2) a 2-DOF gyroscopic system with non-symmetric C and K whose eigenvalues are
// checked against the defining identity det(λ²M + λC + K) = 0 (evaluated independently) and
// against D's relation to (A, B): A D + B = 0; (3) a singular M returns the failure status;
// (4) misuse (sizes, non-finite entries) throws with the argument named.
#include "order_reduction/order_reduction.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <utility>
#include <vector>

namespace la = flexb::la;
namespace red = flexb::red;
using flexb::testing::kSolverRoundOff;

namespace {
std::vector<la::Complex> eigenvalues_of(const la::Matrix& d) {
  const la::GeneralEigenResult r = la::general_eigen(d, false);
  EXPECT_EQ(r.status, la::Status::success);
  std::vector<la::Complex> v(r.eigenvalues.data(), r.eigenvalues.data() + r.eigenvalues.size());
  std::sort(v.begin(), v.end(), [](const la::Complex& a, const la::Complex& b) {
    return a.real() < b.real() || (a.real() == b.real() && a.imag() < b.imag());
  });
  return v;
}
la::Matrix one(const double value) { return la::Matrix::Constant(1, 1, value); }
}  // namespace

// @req R-STAB-1
TEST(OrderReduction, SingleDofEigenvaluesInClosedForm) {
  const double m = 2.0;
  const double k = 8.0;
  for (const double c : {0.4, 12.0}) {  // under-damped (complex pair) and over-damped (two real)
    la::Matrix d;
    ASSERT_EQ(red::state_matrix(one(m), one(c), one(k), d), la::Status::success);
    ASSERT_EQ(d.rows(), 2);
    const la::Complex disc = std::sqrt(la::Complex(c * c - 4.0 * m * k, 0.0));
    std::vector<la::Complex> expected{(-c - disc) / (2.0 * m), (-c + disc) / (2.0 * m)};
    std::sort(expected.begin(), expected.end(), [](const la::Complex& a, const la::Complex& b) {
      return a.real() < b.real() || (a.real() == b.real() && a.imag() < b.imag());
    });
    const std::vector<la::Complex> got = eigenvalues_of(d);
    for (std::size_t i = 0; i < 2; ++i) {
      // Round-off of a 2×2 eigen-solve of O(1)-scaled entries.
      EXPECT_LE(std::abs(got[i] - expected[i]), kSolverRoundOff * std::abs(expected[i]));
    }
  }
}

// @req R-STAB-1
TEST(OrderReduction, EigenvaluesAreRootsOfTheQuadraticEigenproblem) {
  la::Matrix M(2, 2);
  M << 2.0, 0.5, 0.5, 1.0;
  la::Matrix C(2, 2);  // symmetric dissipation plus a skew (gyroscopic) part
  C << 0.3, 1.2, -1.0, 0.1;
  la::Matrix K(2, 2);  // non-symmetric (circulatory) stiffness
  K << 6.0, -1.5, 0.7, 3.0;
  la::Matrix d;
  // The matrices move into the system (a copy here trips GCC 12's false -Wmaybe-uninitialized
  // inside Eigen's DenseStorage at -O1) and are read back from it below.
  const flexb::dyn::SystemMatrices system{std::move(M), std::move(C), std::move(K), la::zeros(2)};
  ASSERT_EQ(red::state_matrix(system, d), la::Status::success);
  const std::vector<la::Complex> lambdas = eigenvalues_of(d);
  ASSERT_EQ(lambdas.size(), 4U);
  for (const la::Complex& lambda : lambdas) {
    const la::ComplexMatrix q = lambda * lambda * system.M.cast<la::Complex>() +
                                lambda * system.C.cast<la::Complex>() + system.K.cast<la::Complex>();
    const la::Complex det = q(0, 0) * q(1, 1) - q(0, 1) * q(1, 0);
    // |det| relative to the size of its terms |λ|⁴ det M (round-off of the eigen-solve).
    EXPECT_LE(std::abs(det), kSolverRoundOff * std::pow(std::abs(lambda), 4) * 2.0);
  }
  const red::FirstOrderForm f = red::first_order_form(system.M, system.C, system.K);
  EXPECT_LE(la::max_abs(f.A * d + f.B), kSolverRoundOff);  // −A⁻¹B = D  (5.4)
}

// @req R-STAB-1
TEST(OrderReduction, SingularMassIsAReturnedStatus) {
  la::Matrix d;
  EXPECT_EQ(red::state_matrix(la::zeros(2, 2), la::identity(2), la::identity(2), d),
            la::Status::numerical_issue);
}

// @req R-STAB-1 R-ERR-1
TEST(OrderReduction, MisuseThrowsNamingTheArgument) {
  la::Matrix d;
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)red::state_matrix(la::identity(2), la::identity(3), la::identity(2), d); },
      "C.rows()"));
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)red::first_order_form(la::zeros(0, 0), la::zeros(0, 0), la::zeros(0, 0)); },
      "M.rows()"));
  la::Matrix bad = la::identity(2);
  bad(1, 0) = NAN;
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)red::state_matrix(la::identity(2), la::identity(2), bad, d); }, "K entries"));
}
