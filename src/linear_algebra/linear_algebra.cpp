#include "linear_algebra/linear_algebra.hpp"

#include "contracts/contracts.hpp"

#include <algorithm>

namespace flexb::la {

Matrix zeros(const Index rows, const Index cols) {
  require(rows >= 0 && cols >= 0, "la::zeros", "rows*cols",
          static_cast<double>(rows * cols), "non-negative dimensions");
  return Matrix::Zero(rows, cols);
}

Vector zeros(const Index size) {
  require(size >= 0, "la::zeros", "size", static_cast<double>(size), "a size >= 0");
  return Vector::Zero(size);
}

Matrix identity(const Index size) {
  require(size >= 0, "la::identity", "size", static_cast<double>(size), "a size >= 0");
  return Matrix::Identity(size, size);
}

double max_abs(const Matrix& a) { return a.size() == 0 ? 0.0 : a.cwiseAbs().maxCoeff(); }

namespace {
void require_square(const Matrix& a, const std::string_view where) {
  require(a.rows() == a.cols(), where, "cols", static_cast<double>(a.cols()),
          "a square matrix (cols == rows == " + std::to_string(a.rows()) + ")");
}
}  // namespace

bool is_symmetric(const Matrix& a, const double rel_tol) {
  require_square(a, "la::is_symmetric");
  return max_abs(a - a.transpose()) <= rel_tol * std::max(1.0, max_abs(a));
}

bool is_skew_symmetric(const Matrix& a, const double rel_tol) {
  require_square(a, "la::is_skew_symmetric");
  return max_abs(a + a.transpose()) <= rel_tol * std::max(1.0, max_abs(a));
}

Matrix symmetric_part(const Matrix& a) {
  require_square(a, "la::symmetric_part");
  return 0.5 * (a + a.transpose());
}

void scatter_add(Matrix& global, const Matrix4& element, const std::array<Index, 4>& dofs) {
  for (std::size_t r = 0; r < 4; ++r) {
    const Index gr = dofs.at(r);
    if (gr < 0) {
      continue;
    }
    FLEXB_ASSERT(gr < global.rows());
    for (std::size_t c = 0; c < 4; ++c) {
      const Index gc = dofs.at(c);
      if (gc < 0) {
        continue;
      }
      FLEXB_ASSERT(gc < global.cols());
      global(gr, gc) += element(static_cast<Index>(r), static_cast<Index>(c));
    }
  }
}

BandMatrix::BandMatrix(const Index n, const Index b) { resize(n, b); }

void BandMatrix::resize(const Index n, const Index b) {
  require(n >= 0, "la::BandMatrix", "n", static_cast<double>(n), "a size >= 0");
  require(b >= 0, "la::BandMatrix", "b", static_cast<double>(b), "a half-bandwidth >= 0");
  n_ = n;
  b_ = b;
  data_.assign(static_cast<std::size_t>((2 * b + 1) * n), 0.0);
}

void BandMatrix::set_zero() { std::fill(data_.begin(), data_.end(), 0.0); }

double BandMatrix::operator()(const Index i, const Index j) const {
  FLEXB_ASSERT(i >= 0 && i < n_ && j >= 0 && j < n_);
  return (i - j > b_ || j - i > b_) ? 0.0 : column(j)[i];
}

Matrix BandMatrix::to_dense() const {
  Matrix a = Matrix::Zero(n_, n_);
  for (Index j = 0; j < n_; ++j) {
    for (Index i = std::max<Index>(0, j - b_); i <= std::min<Index>(n_ - 1, j + b_); ++i) {
      a(i, j) = column(j)[i];
    }
  }
  return a;
}

void BandMatrix::multiply(const Vector& x, Vector& y) const {
  if (x.size() != n_) {  // (the message built only on failure: a step calls this)
    require(false, "la::BandMatrix::multiply", "x.size()", static_cast<double>(x.size()),
            "the matrix's size n = " + std::to_string(n_));
  }
  y.resize(n_);
  y.setZero();
  double* out = y.data();
  for (Index j = 0; j < n_; ++j) {
    const double* col = column(j);
    const double xj = x(j);
    for (Index i = std::max<Index>(0, j - b_); i <= std::min<Index>(n_ - 1, j + b_); ++i) {
      out[i] += col[i] * xj;
    }
  }
}

void BandMatrix::scatter_add(const Matrix4& element, const std::array<Index, 4>& dofs) {
  const Index d0 = dofs[0];
  if (d0 >= 0 && dofs[1] == d0 + 1 && dofs[2] == d0 + 2 && dofs[3] == d0 + 3) {
    // Consecutive free DOFs (every element but those at a constraint): a 4×4 block.
    FLEXB_ASSERT(d0 + 3 < n_ && b_ >= 3);
    for (Index c = 0; c < 4; ++c) {
      Eigen::Map<Vector4>(column(d0 + c) + d0) += element.col(c);
    }
    return;
  }
  for (std::size_t c = 0; c < 4; ++c) {
    const Index gc = dofs.at(c);
    if (gc < 0) {
      continue;
    }
    FLEXB_ASSERT(gc < n_);
    double* col = column(gc);
    for (std::size_t r = 0; r < 4; ++r) {
      const Index gr = dofs.at(r);
      if (gr < 0) {
        continue;
      }
      FLEXB_ASSERT(gr < n_ && gr - gc <= b_ && gc - gr <= b_);
      col[gr] += element(static_cast<Index>(r), static_cast<Index>(c));
    }
  }
}

}  // namespace flexb::la
