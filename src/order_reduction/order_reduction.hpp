// Module: order reduction (behaviour-hiding, see module-guide/MG.md).
// Secret: how the second-order system M Ÿ + C Ẏ + K Y = 0 of a frozen instant is written as a
// first-order system Ż = D Z, and how D is formed without inverting M.
//
// Thesis Sec. 5.1, Eqs. (5.1)–(5.4), with the state vector Z = {Ẏ; Y} (the OCR prints both
// halves as {Y}; the first row of (5.1), M Ẏ − M Ẏ = 0, fixes the upper half as Ẏ):
//   A Ż + B Z = 0,  A = [0 M; M C],  B = [−M 0; 0 K]                         (5.1), (5.2)
//   Ż = D Z,        D = −A⁻¹B = [−M⁻¹C  −M⁻¹K; I  0]                         (5.3), (5.4)
// M⁻¹C and M⁻¹K are formed by one LU factorisation of M and two solves (never M⁻¹ itself).
// An eigenvalue λ of D is a root of det(λ²M + λC + K) = 0; its eigenvector is {λΦ; Φ}.
#pragma once

#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "linear_solvers/linear_solvers.hpp"

namespace flexb::red {

/// The pair (A, B) of the first-order form (5.1)–(5.2), each 2n×2n.
struct FirstOrderForm {
  la::Matrix A;
  la::Matrix B;
};

/// A and B of (5.2) from M, C, K (n×n each).
/// Pre: M, C, K square, of one size n ≥ 1, finite (InvalidArgument naming the argument).
[[nodiscard]] FirstOrderForm first_order_form(const la::Matrix& M, const la::Matrix& C,
                                              const la::Matrix& K);

/// D of (5.4) written into d (resized to 2n×2n). Returns Status::numerical_issue (d then
/// unspecified) when M is singular to working precision, success otherwise.
/// Pre: as first_order_form().
[[nodiscard]] la::Status state_matrix(const la::Matrix& M, const la::Matrix& C,
                                      const la::Matrix& K, la::Matrix& d);

/// D of (5.4) from the system matrices of one instant (F is not used: the eigen-analysis is of
/// the homogeneous system). Same status and pre-conditions as above.
[[nodiscard]] la::Status state_matrix(const dyn::SystemMatrices& system, la::Matrix& d);

}  // namespace flexb::red
