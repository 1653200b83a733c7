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

}  // namespace flexb::la
