// quadratic_eigen_near (linear_solvers.hpp): the eigenvalues of a quadratic pencil nearest a
// shift by shift-and-invert subspace iteration (Saad 2011, Numerical Methods for Large
// Eigenvalue Problems, 2nd ed., Sec. 5.2, 5.3). A stability sweep root-finds a coalescence
// of two eigenvalues; there only the two nearest the event matter, and their sum and product
// from the restriction of D to their invariant subspace are accurate where the QR solver's
// individual eigenvalues of the defective pair are not.
#include "contracts/contracts.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <string>

namespace flexb::la {

namespace {

constexpr int kMaxIterations = 60;
constexpr double kConverged = 1e-13;   // relative residual at which the basis is invariant
constexpr double kStagnation = 1e-10;  // below it, a residual that no longer halves is final

void require_pencil(const Matrix& m, const Matrix& c, const Matrix& k, const Complex sigma,
                    const Index count) {
  const Index n = m.rows();
  const auto square_of_size = [n](const Matrix& a) { return a.rows() == n && a.cols() == n; };
  if (n < 1 || !square_of_size(c) || !square_of_size(k) || m.cols() != n) {
    require(false, "quadratic_eigen_near", "rows of M", static_cast<double>(n),
            "square M, C, K of one size n ≥ 1 (C is " + std::to_string(c.rows()) + " × " +
                std::to_string(c.cols()) + ", K " + std::to_string(k.rows()) + " × " +
                std::to_string(k.cols()) + ")");
  }
  if (!m.allFinite() || !c.allFinite() || !k.allFinite()) {
    require(false, "quadratic_eigen_near", "max |entry| of M, C, K",
            std::max({max_abs(m), max_abs(c), max_abs(k)}), "finite entries only");
  }
  require(std::isfinite(sigma.real()) && std::isfinite(sigma.imag()), "quadratic_eigen_near",
          "|σ|", std::abs(sigma), "a finite shift");
  require(count >= 1 && count <= 2 * n, "quadratic_eigen_near", "count",
          static_cast<double>(count), "1 ≤ count ≤ 2n = " + std::to_string(2 * n));
}

/// An orthonormal basis of the columns of w (thin Householder QR).
ComplexMatrix orthonormal(const ComplexMatrix& w) {
  const Eigen::HouseholderQR<ComplexMatrix> qr(w);
  return qr.householderQ() * ComplexMatrix::Identity(w.rows(), w.cols());
}

/// The velocity scale ν of the state [x; ẋ/ν]: |σ|, so that a wanted eigenvector [x; λx/ν]
/// has parts of one size (at L = 1e-12 m a beam's λ is 1e24 /s, and unscaled the x part would
/// vanish from the basis in round-off); √(‖K‖/‖M‖) for a shift at the origin, else 1.
double velocity_scale(const Matrix& m, const Matrix& k, const Complex sigma) {
  const double frequency = std::sqrt(k.norm() / m.norm());
  const bool frequency_usable = std::isfinite(frequency) && frequency > 0.0;
  if (std::abs(sigma) > 0.0 && (!frequency_usable || std::abs(sigma) > 1e-8 * frequency)) {
    return std::abs(sigma);
  }
  return frequency_usable ? frequency : 1.0;
}

/// T = P⁻¹(D − σI)⁻¹P, P = diag(I, νI), applied to the columns [a; b] of z through the LU of
/// Q(σ). A similarity of (D − σI)⁻¹: the restriction h it gives has D's eigenvalues.
class ShiftedInverse {
public:
  ShiftedInverse(const Matrix& m, const Matrix& c, const Matrix& k, const Complex sigma)
      : sigma_(sigma), nu_(velocity_scale(m, k, sigma)), m_(m.cast<Complex>()),
        c_shifted_(c.cast<Complex>() + sigma * m_) {
    const ComplexMatrix q = sigma * sigma * m_ + sigma * c.cast<Complex>() + k.cast<Complex>();
    lu_.compute(q);
    const auto& u = lu_.matrixLU();
    const double largest = u.diagonal().cwiseAbs().maxCoeff();
    const double smallest = u.diagonal().cwiseAbs().minCoeff();
    singular_ = !(smallest > std::numeric_limits<double>::epsilon() * largest);
  }
  [[nodiscard]] bool singular() const { return singular_; }
  [[nodiscard]] ComplexMatrix operator()(const ComplexMatrix& z) const {
    const Index n = m_.rows();
    const auto a = z.topRows(n);
    const auto b = z.bottomRows(n);
    ComplexMatrix out(2 * n, z.cols());
    out.topRows(n) = -lu_.solve(nu_ * (m_ * b) + c_shifted_ * a);
    out.bottomRows(n) = (a + sigma_ * out.topRows(n)) / nu_;
    return out;
  }

private:
  Complex sigma_;
  double nu_;  // 1/s
  ComplexMatrix m_;
  ComplexMatrix c_shifted_;  // C + σM
  Eigen::PartialPivLU<ComplexMatrix> lu_;
  bool singular_ = false;
};

/// A fixed start basis (no randomness: the same input gives the same result).
ComplexMatrix start_basis(const Index rows, const Index count) {
  ComplexMatrix z(rows, count);
  for (Index j = 0; j < count; ++j) {
    for (Index i = 0; i < rows; ++i) {
      const auto x = static_cast<double>((i + 1) * (j + 2));
      z(i, j) = Complex(std::sin(0.7 * x + 0.3), std::cos(1.3 * x));
    }
  }
  return orthonormal(z);
}

}  // namespace

NearEigenResult quadratic_eigen_near(const Matrix& m, const Matrix& c, const Matrix& k,
                                     const Complex sigma, const Index count) {
  require_pencil(m, c, k, sigma, count);
  // The pencil S(λ²M + λC + K)S with S = diag(1/√|M_ii|) has the same eigenvalues and a
  // unit-independent scale (as the order reduction's D, red::state_matrix): a beam's deflection
  // and rotation DOFs differ by l², which would otherwise make Q(σ) look singular.
  Vector s = Vector::Ones(m.rows());
  for (Index i = 0; i < m.rows(); ++i) {
    if (m(i, i) != 0.0) {
      s(i) = 1.0 / std::sqrt(std::abs(m(i, i)));
    }
  }
  NearEigenResult result;
  const ShiftedInverse t(s.asDiagonal() * m * s.asDiagonal(), s.asDiagonal() * c * s.asDiagonal(),
                         s.asDiagonal() * k * s.asDiagonal(), sigma);
  if (t.singular()) {
    return result;  // σ is (to round-off) an eigenvalue: the inverse does not exist
  }
  ComplexMatrix z = start_basis(2 * m.rows(), count);
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 1; it <= kMaxIterations; ++it) {
    const ComplexMatrix w = t(z);
    const ComplexMatrix g = z.adjoint() * w;
    const double scale = w.norm();
    if (!(scale > 0.0) || !std::isfinite(scale)) {
      return result;
    }
    const double residual = (w - z * g).norm() / scale;
    if (residual <= kConverged || (residual <= kStagnation && residual > 0.5 * previous)) {
      const Eigen::FullPivLU<ComplexMatrix> g_lu(g);
      if (!g_lu.isInvertible()) {
        return result;
      }
      result.h = g_lu.inverse();
      result.h.diagonal().array() += sigma;
      result.iterations = it;
      result.status = Status::success;
      return result;
    }
    previous = residual;
    z = orthonormal(w);
  }
  result.status = Status::no_convergence;
  result.iterations = kMaxIterations;
  return result;
}

}  // namespace flexb::la
