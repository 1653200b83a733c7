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

// Band storage (la::BandMatrix, LAPACK's general band layout with kl = ku = b): element
// matrices scattered at overlapping DOFs (a chain of 4×4 blocks, the first node clamped: DOFs
// −1) give the dense scatter_add's matrix entry for entry (EXPECT_EQ: each entry receives the
// same terms in the same order), zero outside the band, each column's band at the stated
// offset of data(); the band product equals the dense one to round-off (kRoundOff relative:
// the same terms, the dense product may sum them in another order); a resize to the same size
// keeps the storage and clears it; negative sizes and a vector of the wrong size throw.
// @req R-LA-1
TEST(LinearAlgebra, BandMatrixStoresTheBandOfAScatteredChain) {
  constexpr la::Index n = 12;  // 6 elements of 2 nodes, the first node clamped
  la::BandMatrix band(n, 3);
  la::Matrix dense = la::zeros(n, n);
  for (la::Index e = 0; e < 6; ++e) {
    const la::Matrix4 element = la::Matrix4::Random();
    const std::array<la::Index, 4> dofs =
        e == 0 ? std::array<la::Index, 4>{-1, -1, 0, 1}
               : std::array<la::Index, 4>{2 * e - 2, 2 * e - 1, 2 * e, 2 * e + 1};
    band.scatter_add(element, dofs);
    la::scatter_add(dense, element, dofs);
  }
  EXPECT_EQ(band.size(), n);
  EXPECT_EQ(band.bandwidth(), 3);
  EXPECT_EQ(band.ld(), 7);
  EXPECT_TRUE(band.to_dense() == dense);
  EXPECT_EQ(band(0, 5), 0.0);
  EXPECT_EQ(band(4, 6), dense(4, 6));
  EXPECT_EQ(band.data()[3 + 4 - 6 + 6 * 7], dense(4, 6));  // b + i − j + j·ld
  EXPECT_EQ(band.column(6)[4], dense(4, 6));
  const la::Vector x = la::Vector::Random(n);
  la::Vector y;
  band.multiply(x, y);
  EXPECT_LE((y - dense * x).norm(), kRoundOff * (dense.cwiseAbs() * x.cwiseAbs()).norm());
  const double* storage = band.data();
  band.resize(n, 3);
  EXPECT_EQ(band.data(), storage);
  EXPECT_EQ(la::max_abs(band.to_dense()), 0.0);
  EXPECT_THROW(la::BandMatrix(-1, 2), flexb::InvalidArgument);
  EXPECT_THROW(la::BandMatrix(3, -1), flexb::InvalidArgument);
  EXPECT_THROW(band.multiply(la::zeros(n + 1), y), flexb::InvalidArgument);
}
