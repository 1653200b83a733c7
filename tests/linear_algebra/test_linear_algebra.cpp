// Driver test of the linear algebra module. Test plan: identities on random inputs (Eigen's
// style) — symmetric/skew parts reconstruct the matrix; scatter-add against an explicit sum;
// each pre-condition violated once.
#include "linear_algebra/linear_algebra.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

namespace la = flexb::la;
using flexb::testing::kRoundOff;

// @req R-LA-1
TEST(LinearAlgebra, SymmetricAndSkewPartsOfRandomMatrix) {
  const la::Matrix a = la::Matrix::Random(7, 7);
  const la::Matrix s = la::symmetric_part(a);
  const la::Matrix w = a - s;
  EXPECT_TRUE(la::is_symmetric(s, kRoundOff));
  EXPECT_TRUE(la::is_skew_symmetric(w, kRoundOff));
  EXPECT_FALSE(la::is_symmetric(a, kRoundOff));
  EXPECT_FALSE(la::is_skew_symmetric(a, kRoundOff));
  EXPECT_LE(la::max_abs(s + w - a), kRoundOff);
}

// @req R-LA-1
TEST(LinearAlgebra, ConstructorsAndMaxAbs) {
  EXPECT_EQ(la::zeros(3, 2).rows(), 3);
  EXPECT_EQ(la::max_abs(la::zeros(3, 2)), 0.0);
  EXPECT_EQ(la::zeros(4).size(), 4);
  EXPECT_EQ(la::max_abs(la::identity(5)), 1.0);
  EXPECT_EQ(la::max_abs(la::Matrix()), 0.0);
  EXPECT_THROW((void)la::zeros(-1), flexb::InvalidArgument);
  EXPECT_THROW((void)la::zeros(-1, 2), flexb::InvalidArgument);
  EXPECT_THROW((void)la::identity(-2), flexb::InvalidArgument);
  EXPECT_THROW((void)la::is_symmetric(la::zeros(2, 3), kRoundOff), flexb::InvalidArgument);
  EXPECT_THROW((void)la::is_skew_symmetric(la::zeros(2, 3), kRoundOff), flexb::InvalidArgument);
  EXPECT_THROW((void)la::symmetric_part(la::zeros(2, 3)), flexb::InvalidArgument);
}

// @req R-LA-1
TEST(LinearAlgebra, ScatterAddSkipsConstrainedDofs) {
  la::Matrix global = la::zeros(4, 4);
  const la::Matrix4 e = la::Matrix4::Random();
  // Element between nodes 0 and 1; node 0 clamped (DOFs -1), node 1 → global DOFs 0, 1.
  la::scatter_add(global, e, {-1, -1, 0, 1});
  la::scatter_add(global, e, {0, 1, 2, 3});
  la::Matrix expected = la::zeros(4, 4);
  expected.block(0, 0, 2, 2) += e.block(2, 2, 2, 2);
  expected += e;
  EXPECT_LE(la::max_abs(global - expected), kRoundOff);
}
