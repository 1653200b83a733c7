// The fixed-band LU (src/linear_solvers/band_lu.hpp) against LAPACK itself: the kernels are
// dgbtf2's and dgbtrs's operations in the reference BLAS's order with the bandwidths fixed at
// compile time, so their factors, pivots and solutions must equal LAPACKE_dgbtrf's and
// LAPACKE_dgbtrs's bit for bit — any difference of order, of a skipped zero or of the fill-in
// bookkeeping shows as a difference in the last bit.
#include "linear_solvers/band_lu.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include "flexb_test_support.hpp"

#include <gtest/gtest.h>
#include <lapacke.h>

#include <cstring>
#include <random>
#include <vector>

namespace la = flexb::la;

namespace {

/// A random n×n matrix with bandwidths kl = ku = k in LAPACK's band storage (leading dimension
/// 2k + k + 1, the fill-in rows left as garbage: dgbtrf must not read them). kind 0: uniform in
/// [−1, 1] (pivots taken below the diagonal); 1: diagonally dominant (no interchange); 2: as 0
/// with every third column's diagonal and first subdiagonal zero (exactly zero candidates).
std::vector<double> band_storage(const la::Index n, const la::Index k, const int kind,
                                 std::mt19937_64& g) {
  const la::Index ld = 3 * k + 1;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> ab(static_cast<std::size_t>(ld * n), 12345.678);
  for (la::Index j = 0; j < n; ++j) {
    for (la::Index i = std::max<la::Index>(0, j - k); i <= std::min<la::Index>(n - 1, j + k);
         ++i) {
      double v = u(g);
      if (kind == 1 && i == j) {
        v += 4.0 * static_cast<double>(k);
      }
      if (kind == 2 && j % 3 == 0 && (i == j || i == j + 1)) {
        v = 0.0;
      }
      ab[static_cast<std::size_t>(2 * k + i - j + j * ld)] = v;
    }
  }
  return ab;
}

template <la::Index K>
void expect_equal_to_lapack(const la::Index n, const int kind, std::mt19937_64& g) {
  const std::vector<double> a = band_storage(n, K, kind, g);
  std::vector<double> mine = a;
  std::vector<double> lapack = a;
  std::vector<la::Index> piv(static_cast<std::size_t>(n));
  std::vector<lapack_int> ipiv(static_cast<std::size_t>(n));
  const la::Index info = la::detail::band_lu<K, K>(n, mine.data(), piv.data());
  const auto ni = static_cast<lapack_int>(n);
  const auto k = static_cast<lapack_int>(K);
  const lapack_int lapack_info = LAPACKE_dgbtrf_work(LAPACK_COL_MAJOR, ni, ni, k, k,
                                                     lapack.data(), 3 * k + 1, ipiv.data());
  ASSERT_EQ(info, lapack_info) << "n = " << n << ", k = " << K << ", kind " << kind;
  for (std::size_t j = 0; j < piv.size(); ++j) {
    ASSERT_EQ(piv[j] + 1, ipiv[j]) << "pivot of column " << j;
  }
  EXPECT_EQ(std::memcmp(mine.data(), lapack.data(), mine.size() * sizeof(double)), 0)
      << "factors differ: n = " << n << ", k = " << K << ", kind " << kind;
  if (info != 0) {
    return;  // singular: no solve
  }
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) {
    v = u(g);
  }
  x[static_cast<std::size_t>(n / 2)] = 0.0;  // a zero entry: the solves' skips are taken
  std::vector<double> y = x;
  la::detail::band_solve<K, K>(n, mine.data(), piv.data(), x.data());
  ASSERT_EQ(LAPACKE_dgbtrs_work(LAPACK_COL_MAJOR, 'N', ni, k, k, 1, lapack.data(), 3 * k + 1,
                                ipiv.data(), y.data(), ni),
            0);
  EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0)
      << "solutions differ: n = " << n << ", k = " << K << ", kind " << kind;
}

}  // namespace

// @req R-LA-4 NFR-INT-4
// Bandwidths 1, 3 (the planar beam), 7 (the spatial beam) and 8, n from k + 1 (the band fills
// the matrix) to 40 and 130 (the 64-element beam's size: many of the solve's blocks of
// columns held in registers, for every band), the three kinds of matrix above: the factors,
// the pivots, info and the solution equal LAPACK's bit for bit (memcmp; no tolerance — the
// same operations in the same order give the same doubles).
TEST(BandLu, FactorsPivotsAndSolutionsAreLapacksBitForBit) {
  std::mt19937_64 g(20261218);
  for (int kind = 0; kind < 3; ++kind) {
    for (la::Index n = 2; n <= 40; n += (n < 12 ? 1 : 7)) {
      expect_equal_to_lapack<1>(n, kind, g);
      expect_equal_to_lapack<3>(n, kind, g);
      if (n > 7) {
        expect_equal_to_lapack<7>(n, kind, g);
        expect_equal_to_lapack<8>(n, kind, g);
      }
    }
    expect_equal_to_lapack<1>(130, kind, g);
    expect_equal_to_lapack<3>(130, kind, g);
    expect_equal_to_lapack<7>(130, kind, g);
    expect_equal_to_lapack<8>(130, kind, g);
  }
}
