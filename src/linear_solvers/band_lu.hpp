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
#include <array>
#include <cstddef>
#include <cmath>
#include <utility>

namespace flexb::la::detail {

/// Column j of band_lu (below): its fill-in rows cleared, the pivot, the interchange, the
/// multipliers and the update of the columns right of it; ju the last column touched so far,
/// info as band_lu's. kInterior: j + kl + ku < n, so that every trip count but those that
/// follow ju is fixed at compile time (no bound checked per entry; the loops unrolled) and the
/// first ku columns right of j are always updated (ju ≥ j + ku there). The operations and their
/// order are the same either way.
template <Index KL, Index KU, bool kInterior>
inline void band_lu_column(const Index n, double* ab, Index* piv, const Index j, Index& ju,
                           Index& info) {
  constexpr Index kv = KU + KL;
  constexpr Index ld = 2 * KL + KU + 1;
  constexpr Index s = ld - 1;  // stride along a row of A in the band storage
  double* cj = ab + j * ld;
  if (kInterior || j + kv < n) {
    std::fill_n(ab + (j + kv) * ld, KL, 0.0);  // the fill-in rows of column j + kv
  }
  const Index km = kInterior ? KL : std::min(KL, n - 1 - j);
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
    return;
  }
  ju = std::max(ju, std::min(j + KU + p, n - 1));
  const Index fixed = kInterior ? KU : 0;  // columns right of j surely within ju
  if (p != 0) {  // dswap of rows j and j + p over the columns j … ju (≤ kl + ku + 1)
    for (Index k = 0; k <= fixed; ++k) {
      std::swap(cj[kv + p + k * s], cj[kv + k * s]);
    }
    for (Index k = fixed + 1; k <= KL + KU && k <= ju - j; ++k) {
      std::swap(cj[kv + p + k * s], cj[kv + k * s]);
    }
  }
  if (km > 0) {
    const double inv = 1.0 / cj[kv];  // dscal
    for (Index i = 1; i <= KL && i <= km; ++i) {
      cj[kv + i] *= inv;
    }
    const auto update = [&](const Index k) {  // dger: A(j+1.., j+k) −= l·u(j, j+k)
      double* ck = cj + k * s;                // row j of column j + k is ck[kv]
      const double y = ck[kv];
      if (y != 0.0) {
        const double t = -y;
        for (Index i = 1; i <= KL && i <= km; ++i) {
          ck[kv + i] += cj[kv + i] * t;
        }
      }
    };
    for (Index k = 1; k <= fixed; ++k) {
      update(k);
    }
    for (Index k = fixed + 1; k <= KL + KU && k <= ju - j; ++k) {
      update(k);
    }
  }
}

/// dgbtf2 on the n columns of ab (leading dimension 2KL + KU + 1); piv[j] the row (0-based)
/// interchanged with row j. Returns 0, or j + 1 for the first exactly zero pivot u_jj (as
/// LAPACK's info).
template <Index KL, Index KU>
Index band_lu(const Index n, double* ab, Index* piv) {
  constexpr Index kv = KU + KL;
  constexpr Index ld = 2 * KL + KU + 1;
  for (Index j = KU + 1; j < std::min(kv, n); ++j) {  // the fill-in rows of the first columns
    for (Index i = kv - j; i < KL; ++i) {
      ab[i + j * ld] = 0.0;
    }
  }
  Index info = 0;
  Index ju = 0;  // the last column the factorisation so far has touched
  Index j = 0;
  for (; j + kv < n; ++j) {
    band_lu_column<KL, KU, true>(n, ab, piv, j, ju, info);
  }
  for (; j < n; ++j) {
    band_lu_column<KL, KU, false>(n, ab, piv, j, ju, info);
  }
  return info;
}

// The solve's columns of full band hold the entries of x that a column changes in registers,
// a window of W slots that a block of W columns rotates through (every slot index fixed at
// compile time): each entry's update is otherwise stored and loaded again by the next column,
// a store-to-load delay on the chain of dependent updates that the solve is (NFR-INT-4). The
// operations and their order are those of the loops below them.

/// L y = P b, column j of a block (slot S of the window w holds x[j], slot (S + i) mod W
/// x[j + i]); then x[j] stored and its slot loaded with x[j + W].
template <Index KL, Index KU, std::size_t S>
inline void forward_slot(const Index j, const double* ab, const Index* piv, double* x,
                         std::array<double, KL + 1>& w) {
  constexpr std::size_t kW = KL + 1;
  constexpr Index kd = KU + KL;
  constexpr Index ld = 2 * KL + KU + 1;
  const Index p = piv[j] - j;  // 0 … kl
  [&]<std::size_t... Q>(std::index_sequence<Q...> /*q*/) {
    ((p == static_cast<Index>(Q + 1) ? std::swap(w[S], w[(S + Q + 1) % kW]) : void()), ...);
  }(std::make_index_sequence<KL>{});
  if (w[S] != 0.0) {
    const double t = -w[S];
    const double* cj = ab + j * ld;
    [&]<std::size_t... I>(std::index_sequence<I...> /*i*/) {
      ((w[(S + I + 1) % kW] += cj[kd + static_cast<Index>(I + 1)] * t), ...);
    }(std::make_index_sequence<KL>{});
  }
  x[j] = w[S];
  w[S] = x[j + static_cast<Index>(kW)];
}

/// U x = y, column j of a block (slot S holds x[j], slot (S + d) mod W x[j − d]); then x[j]
/// stored and its slot loaded with x[j − W].
template <Index KL, Index KU, std::size_t S>
inline void backward_slot(const Index j, const double* ab, double* x,
                          std::array<double, KL + KU + 1>& w) {
  constexpr std::size_t kW = KL + KU + 1;
  constexpr Index kd = KU + KL;
  constexpr Index ld = 2 * KL + KU + 1;
  if (w[S] != 0.0) {
    const double* cj = ab + j * ld;
    w[S] /= cj[kd];
    const double t = w[S];
    [&]<std::size_t... D>(std::index_sequence<D...> /*d*/) {
      ((w[(S + D + 1) % kW] -= t * cj[kd - static_cast<Index>(D + 1)]), ...);
    }(std::make_index_sequence<kd>{});
  }
  x[j] = w[S];
  w[S] = x[j - static_cast<Index>(kW)];
}

/// x ← A⁻¹x with the factors of band_lu (dgbtrs, 'N', one right-hand side).
template <Index KL, Index KU>
void band_solve(const Index n, const double* ab, const Index* piv, double* x) {
  constexpr Index kd = KU + KL;
  constexpr Index ld = 2 * KL + KU + 1;
  Index j = 0;
  constexpr Index kWf = KL + 1;
  if (2 * kWf <= n) {  // whole blocks while their loads stay within x
    std::array<double, KL + 1> w{};
    std::copy_n(x, kWf, w.begin());
    for (; j + 2 * kWf <= n; j += kWf) {
      [&]<std::size_t... S>(std::index_sequence<S...> /*s*/) {
        (forward_slot<KL, KU, S>(j + static_cast<Index>(S), ab, piv, x, w), ...);
      }(std::make_index_sequence<KL + 1>{});
    }
    std::copy(w.begin(), w.end(), x + j);
  }
  for (; j + 1 < n; ++j) {  // L y = P b, column by column (dger)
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
  j = n - 1;
  constexpr Index kWb = kd + 1;
  if (2 * kWb <= n) {
    std::array<double, KL + KU + 1> w{};
    for (Index d = 0; d < kWb; ++d) {
      w[static_cast<std::size_t>(d)] = x[j - d];
    }
    for (; j + 1 >= 2 * kWb; j -= kWb) {
      [&]<std::size_t... S>(std::index_sequence<S...> /*s*/) {
        (backward_slot<KL, KU, S>(j - static_cast<Index>(S), ab, x, w), ...);
      }(std::make_index_sequence<KL + KU + 1>{});
    }
    for (Index d = 0; d < kWb; ++d) {
      x[j - d] = w[static_cast<std::size_t>(d)];
    }
  }
  for (; j >= 0; --j) {  // U x = y, bandwidth kl + ku (dtbsv)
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
