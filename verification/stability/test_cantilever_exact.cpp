// The cantilever pipe's exact flutter velocity (Gregory & Païdoussis 1966): the non-dimensional
// equation η'''' + u²η'' + 2√β u η̇' + η̈ = 0 on ξ ∈ [0, 1] with η(0) = η'(0) = 0,
// η''(1) = η'''(1) = 0. With η = Σ A_j e^{i z_j ξ} e^{iωτ} the z_j are the roots of
// z⁴ − u²z² − 2√β u ω z − ω² = 0, and the boundary conditions give det F(u, ω) = 0. At the
// flutter threshold ω is real, so (u, ω) solves two real equations, Re F = Im F = 0 (Newton,
// started from the FE model's Hopf crossing). The FE model (same non-dimensional units:
// EI = 1, M + m = 1, L = 1) must converge to it; Table 5.14's 12.79 for β = 0.6 is shown to be
// the β ≈ 0.7 value.
#include "stability_analysis/families.hpp"
#include "stability_analysis/stability_analysis.hpp"

#include "flexb_test_support.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <cmath>
#include <complex>
#include <cstdio>

namespace stab = flexb::stab;
namespace la = flexb::la;

namespace {
using Cx = std::complex<double>;

Cx characteristic(const double u, const double w, const double beta) {
  la::Matrix c = la::zeros(4, 4);  // companion matrix of z⁴ + a2 z² + a1 z + a0
  c(1, 0) = 1.0;
  c(2, 1) = 1.0;
  c(3, 2) = 1.0;
  c(0, 3) = w * w;                        // −a0
  c(1, 3) = 2.0 * std::sqrt(beta) * u * w;  // −a1
  c(2, 3) = u * u;                        // −a2
  const la::GeneralEigenResult r = la::general_eigen(c, false);
  Cx z[4];
  for (int j = 0; j < 4; ++j) {
    z[j] = r.eigenvalues(j);
  }
  Cx a[4][4];
  for (int j = 0; j < 4; ++j) {
    const Cx e = std::exp(Cx(0.0, 1.0) * z[j]);
    a[0][j] = 1.0;
    a[1][j] = z[j];
    a[2][j] = z[j] * z[j] * e;
    a[3][j] = z[j] * z[j] * z[j] * e;
  }
  // 4×4 determinant by cofactors, divided by the Vandermonde product (removes the spurious zero
  // where two roots z_j coincide).
  const auto det3 = [&](const int r1, const int r2, const int r3, const int c1, const int c2,
                        const int c3) {
    return a[r1][c1] * (a[r2][c2] * a[r3][c3] - a[r2][c3] * a[r3][c2]) -
           a[r1][c2] * (a[r2][c1] * a[r3][c3] - a[r2][c3] * a[r3][c1]) +
           a[r1][c3] * (a[r2][c1] * a[r3][c2] - a[r2][c2] * a[r3][c1]);
  };
  const Cx d = a[0][0] * det3(1, 2, 3, 1, 2, 3) - a[0][1] * det3(1, 2, 3, 0, 2, 3) +
               a[0][2] * det3(1, 2, 3, 0, 1, 3) - a[0][3] * det3(1, 2, 3, 0, 1, 2);
  Cx v = 1.0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      v *= z[j] - z[i];
    }
  }
  return d / v;
}

/// Newton on (u, ω) from a start; returns u.
double exact_flutter(const double beta, double u, double w) {
  for (int it = 0; it < 60; ++it) {
    const Cx f = characteristic(u, w, beta);
    const double h = 1e-7;
    const Cx fu = (characteristic(u + h, w, beta) - characteristic(u - h, w, beta)) / (2.0 * h);
    const Cx fw = (characteristic(u, w + h, beta) - characteristic(u, w - h, beta)) / (2.0 * h);
    const double det = fu.real() * fw.imag() - fw.real() * fu.imag();
    const double du = -(fw.imag() * f.real() - fw.real() * f.imag()) / det;
    const double dw = -(-fu.imag() * f.real() + fu.real() * f.imag()) / det;
    u += du;
    w += dw;
    if (std::abs(du) < 1e-13 * std::abs(u) && std::abs(dw) < 1e-13 * std::abs(w)) {
      break;
    }
  }
  return u;
}

stab::CriticalValue fe_flutter(const double beta, const int n) {
  stab::PipeSpec spec;
  spec.supports = stab::PipeSupports::clamped_free;
  spec.beta = beta;
  spec.n_elements = n;
  stab::SweepOptions o;
  o.U_end = 16.0;
  o.step = 0.25;
  o.modes = 2;
  for (const stab::CriticalValue& e : stab::analyse(stab::pipe_family(spec), o).critical) {
    if (e.type == stab::EventType::hopf) {
      return e;
    }
  }
  return {};
}
}  // namespace

// @req R-PIPE-2
TEST(CantileverPipeExact, FiniteElementsConvergeToTheCharacteristicEquation) {
  for (const double beta : {0.6, 0.7}) {
    const stab::CriticalValue e10 = fe_flutter(beta, 10);
    const stab::CriticalValue e20 = fe_flutter(beta, 20);
    ASSERT_GT(e20.U, 0.0);
    const double exact = exact_flutter(beta, e20.U, e20.eigenvalue.imag());
    std::printf("beta = %.1f: exact u_cr = %.6f; FE 10 el. %.6f, 20 el. %.6f\n", beta, exact,
                e10.U, e20.U);
    // Order-2 convergence (verification/stability/test_convergence.cpp): the 20-element error
    // is a quarter of the 10-element one, both below 1 %.
    EXPECT_LT(std::abs(e20.U - exact), std::abs(e10.U - exact));
    EXPECT_LT(std::abs(e10.U - exact), 1e-2 * exact);
  }
  // Table 5.14 prints 12.79 for β = 0.6: the exact value there is 9.99; 12.79 is β = 0.7's.
  EXPECT_LT(exact_flutter(0.6, 9.99, 26.3), 10.0);
  EXPECT_TRUE(flexb::testing::near(exact_flutter(0.7, 12.77, 43.6), 12.79, 0.0, 0.03));
}
