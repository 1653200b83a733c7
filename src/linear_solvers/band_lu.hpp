// Internal to the linear solvers: LAPACK's unblocked banded LU (dgbtf2) and its solve (dgbtrs
// with one right-hand side: the row interchanges and L by columns, then dtbsv's U) with the
// bandwidths kl, ku fixed at compile time (Anderson et al., LAPACK Users' Guide, 3rd ed., 1999;
// the reference implementation's loops). LAPACK's dgbtrf is dgbtf2 for these bands (its
// block size from ilaenv is 1 while ku ≤ 64), and each of dgbtf2's BLAS calls (idamax, dswap,
// dscal, dger; dtbsv in the solve) is a call per column whose overhead costs more than its
// arithmetic when kl = 3 (NFR-INT-4). Here the operations are the reference BLAS's in their
// order — the same skips of zero multipliers, a·x + (−y) written as a + x·(−y) — so that the
// factors, the pivots and the solution equal LAPACK's bit for bit (tested against LAPACKE).
// The storage is LAPACK's: AB(kl + ku + i − j, j) = A(i, j), leading dimension 2kl + ku + 1.
#pragma once

#include "linear_algebra/linear_algebra.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace flexb::la::detail {

/// dgbtf2 on the n columns of ab (leading dimension 2KL + KU + 1); piv[j] the row (0-based)
/// interchanged with row j. Returns 0, or j + 1 for the first exactly zero pivot u_jj (as
/// LAPACK's info).
template <Index KL, Index KU>
Index band_lu(const Index n, double* ab, Index* piv) {
  constexpr Index kv = KU + KL;
  constexpr Index ld = 2 * KL + KU + 1;
  constexpr Index s = ld - 1;  // stride along a row of A in the band storage
  for (Index j = KU + 1; j < std::min(kv, n); ++j) {  // the fill-in rows of the first columns
    for (Index i = kv - j; i < KL; ++i) {
      ab[i + j * ld] = 0.0;
    }
  }
  Index info = 0;
  Index ju = 0;  // the last column the factorisation so far has touched
  for (Index j = 0; j < n; ++j) {
    double* cj = ab + j * ld;
    if (j + kv < n) {
      std::fill_n(ab + (j + kv) * ld, KL, 0.0);  // the fill-in rows of column j + kv
    }
    const Index km = std::min(KL, n - 1 - j);
    Index p = 0;  // idamax: the first of the largest |a_ij|, i = j … j + km
    double best = std::abs(cj[kv]);
    for (Index i = 1; i <= KL && i <= km; ++i) {
      if (std::abs(cj[kv + i]) > best) {
        best = std::abs(cj[kv + i]);
        p = i;
      }
    }
    piv[j] = j + p;
    if (cj[kv + p] == 0.0) {
      info = info == 0 ? j + 1 : info;
      continue;
    }
    ju = std::max(ju, std::min(j + KU + p, n - 1));
    if (p != 0) {  // dswap of rows j and j + p over the columns j … ju (≤ kl + ku + 1)
      for (Index k = 0; k <= KL + KU && k <= ju - j; ++k) {
        std::swap(cj[kv + p + k * s], cj[kv + k * s]);
      }
    }
    if (km > 0) {
      const double inv = 1.0 / cj[kv];  // dscal
      for (Index i = 1; i <= KL && i <= km; ++i) {
        cj[kv + i] *= inv;
      }
      for (Index k = 1; k <= KL + KU && k <= ju - j; ++k) {  // dger: A(j+1.., j+k) −= l·u(j, j+k)
        double* ck = cj + k * s;             // row j of column j + k is ck[kv]
        const double y = ck[kv];
        if (y != 0.0) {
          const double t = -y;
          for (Index i = 1; i <= KL && i <= km; ++i) {
            ck[kv + i] += cj[kv + i] * t;
          }
        }
      }
    }
  }
  return info;
}

/// x ← A⁻¹x with the factors of band_lu (dgbtrs, 'N', one right-hand side).
template <Index KL, Index KU>
void band_solve(const Index n, const double* ab, const Index* piv, double* x) {
  constexpr Index kd = KU + KL;
  constexpr Index ld = 2 * KL + KU + 1;
  for (Index j = 0; j + 1 < n; ++j) {  // L y = P b, column by column (dger)
    const Index lm = std::min(KL, n - 1 - j);
    if (piv[j] != j) {
      std::swap(x[j], x[piv[j]]);
    }
    if (x[j] != 0.0) {
      const double t = -x[j];
      const double* cj = ab + j * ld;
      for (Index i = 1; i <= KL && i <= lm; ++i) {
        x[j + i] += cj[kd + i] * t;
      }
    }
  }
  for (Index j = n - 1; j >= 0; --j) {  // U x = y, bandwidth kl + ku (dtbsv)
    if (x[j] != 0.0) {
      const double* cj = ab + j * ld;
      x[j] /= cj[kd];
      const double t = x[j];
      for (Index d = 1; d <= kd && d <= j; ++d) {  // x[i], i = j − d, down to max(0, j − kd)
        x[j - d] -= t * cj[kd - d];
      }
    }
  }
}

}  // namespace flexb::la::detail
