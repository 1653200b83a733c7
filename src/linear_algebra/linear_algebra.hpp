// Module: linear algebra.
// Secret: how matrices and vectors are stored and which library does the arithmetic (Eigen 3.4).
//
// Every other module names these types and never includes an Eigen header (tools/check-eigen-hidden
// enforces it). Element matrices are fixed-size (Matrix4, Matrix8: no heap allocation); system
// matrices are dense and dynamic (the systems are small: tens of DOFs). Indices are 0-based.
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstddef>
#include <vector>

namespace flexb::la {

using Index = Eigen::Index;
using Matrix = Eigen::MatrixXd;          ///< dense, dynamic size, column-major
using Vector = Eigen::VectorXd;
using ComplexMatrix = Eigen::MatrixXcd;
using ComplexVector = Eigen::VectorXcd;
using Complex = std::complex<double>;
using Matrix4 = Eigen::Matrix4d;         ///< one planar element, DOFs [y1, θ1, y2, θ2]
using Vector4 = Eigen::Vector4d;
using Matrix8 = Eigen::Matrix<double, 8, 8>;  ///< one spatial element (Ch. 6)
using Vector8 = Eigen::Matrix<double, 8, 1>;

/// n×m matrix of zeros.
[[nodiscard]] Matrix zeros(Index rows, Index cols);
/// n-vector of zeros.
[[nodiscard]] Vector zeros(Index size);
/// n×n identity.
[[nodiscard]] Matrix identity(Index size);

/// max |A − Aᵀ| ≤ rel_tol · max(1, max |A|). Pre: A square.
[[nodiscard]] bool is_symmetric(const Matrix& a, double rel_tol);
/// max |A + Aᵀ| ≤ rel_tol · max(1, max |A|). Pre: A square.
[[nodiscard]] bool is_skew_symmetric(const Matrix& a, double rel_tol);
/// Largest absolute entry (0 for an empty matrix).
[[nodiscard]] double max_abs(const Matrix& a);
/// Symmetric part (A + Aᵀ)/2. Pre: A square.
[[nodiscard]] Matrix symmetric_part(const Matrix& a);

/// Scatter-add a 4×4 element matrix into a global matrix at the DOFs dofs[0..3]; a DOF < 0 is
/// constrained and skipped. Pre: every non-negative DOF < a.rows().
void scatter_add(Matrix& global, const Matrix4& element, const std::array<Index, 4>& dofs);

/// A square n×n matrix that is zero where |i − j| > b, in band storage: A(i, j) for
/// |i − j| ≤ b at data()[b + i − j + j·ld()], ld() = 2b + 1, column by column (LAPACK's general
/// band layout with kl = ku = b; Anderson et al., LAPACK Users' Guide, 1999, Sec. 5.3.2). The
/// slots of the storage outside the matrix (i < 0 or i ≥ n) hold zero. A column's band is
/// contiguous: the n columns' bands take (2b + 1)·n doubles, where the dense matrix takes n².
class BandMatrix {
public:
  BandMatrix() = default;
  /// n×n of half-bandwidth b, all zero. Pre: n ≥ 0, 0 ≤ b (InvalidArgument).
  BandMatrix(Index n, Index b);
  /// As the constructor, reusing the storage (no allocation when (2b + 1)·n does not grow).
  void resize(Index n, Index b);
  /// Every entry 0 (the storage kept).
  void set_zero();
  [[nodiscard]] Index size() const noexcept { return n_; }
  [[nodiscard]] Index bandwidth() const noexcept { return b_; }
  [[nodiscard]] Index ld() const noexcept { return 2 * b_ + 1; }
  /// Column j such that column(j)[i] = A(i, j) for max(0, j − b) ≤ i ≤ min(n − 1, j + b).
  [[nodiscard]] double* column(const Index j) noexcept { return data_.data() + j * 2 * b_ + b_; }
  [[nodiscard]] const double* column(const Index j) const noexcept {
    return data_.data() + j * 2 * b_ + b_;
  }
  /// The storage, (2b + 1)·n doubles (storage_size()).
  [[nodiscard]] const double* data() const noexcept { return data_.data(); }
  [[nodiscard]] double* data() noexcept { return data_.data(); }
  [[nodiscard]] Index storage_size() const noexcept { return ld() * n_; }
  /// A(i, j) (0 outside the band). Pre: 0 ≤ i, j < n (FLEXB_ASSERT).
  [[nodiscard]] double operator()(Index i, Index j) const;
  /// The dense n×n matrix.
  [[nodiscard]] Matrix to_dense() const;
  /// y = A x over the band, column by column (no allocation when y has size n). Pre: x.size()
  /// == n (InvalidArgument).
  void multiply(const Vector& x, Vector& y) const;
  /// Adds a 4×4 element matrix at the DOFs dofs[0..3] (a DOF < 0 skipped), as scatter_add.
  /// Pre: every non-negative DOF < n, every pair within the band (FLEXB_ASSERT).
  void scatter_add(const Matrix4& element, const std::array<Index, 4>& dofs);

private:
  Index n_ = 0;
  Index b_ = 0;
  std::vector<double> data_;
};

}  // namespace flexb::la
