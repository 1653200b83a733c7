// Driver test of the element matrices module (interfaces/element_matrices.md, test plan).
// Inputs: element lengths 0.05…2 m and rates of both signs (extrusion and retraction), chosen
// so that every term of every matrix is non-zero; the expected values come from closed forms
// (the classical Hermite matrices), from Appendix B of the thesis (entries read as stated
// below), from identities (symmetry, skewness, null spaces) and from finite differences.
#include "element_matrices/element_matrices.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

namespace {

using flexb::elem::ElementKinematics;
using flexb::elem::ElementMatrices;
using flexb::elem::ElementProperties;
using flexb::elem::ElementTerms;
using flexb::elem::element_matrices;
using flexb::la::Matrix4;
using flexb::testing::kRoundOff;
using flexb::testing::near;

/// max |a − b| ≤ tol · max(1, max|b|)  (entries of an element matrix are O(max|b|)).
::testing::AssertionResult matrices_near(const Matrix4& a, const Matrix4& b, const double tol) {
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol * scale) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "max |difference| " << err << " > " << tol << " * "
                                       << scale << "\n a =\n" << a << "\n b =\n" << b;
}

/// A generic instant: every term non-zero.
ElementKinematics generic(const double l) {
  return {l, 0.37, -0.21, 1.3, 0.83, 0.17, 0.45};
}

const ElementProperties kProps{0.0183, 5.345 * 0.0183};

}  // namespace

// Classical Hermite matrices (Cook et al. 1989, the consistent mass and bending stiffness):
// derived in closed form from (3.20), (3.21); with l̇ = ḋ = 0 (a stationary element) the
// variable-domain matrices must reduce to them, and k1, c2, ṁ, ċ2 must vanish.
// Tolerance: round-off of a few dozen flops on O(1) entries (kRoundOff).
// @req R-ELEM-1 R-ELEM-2
TEST(ElementMatrices, StationaryElementGivesClassicalHermiteMatrices) {
  for (const double l : {0.05, 0.3, 1.0, 2.0}) {
    const double rA = 2.7;
    const double EI = 13.0;
    const ElementMatrices e = element_matrices({l, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0}, {rA, EI}, {});
    Matrix4 m;
    m << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156,
        -22 * l, -13 * l, -3 * l * l, -22 * l, 4 * l * l;
    m *= rA * l / 420.0;
    Matrix4 k;
    k << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l,
        6 * l, 2 * l * l, -6 * l, 4 * l * l;
    k *= EI / (l * l * l);
    EXPECT_TRUE(matrices_near(e.m, m, kRoundOff)) << "l = " << l;
    EXPECT_TRUE(matrices_near(e.k, k, kRoundOff)) << "l = " << l;
    EXPECT_EQ(e.k1.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(e.k2.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(e.c2.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(e.m_dot.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(e.c2_dot.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_TRUE(matrices_near(e.k_eq, k, kRoundOff));
  }
}

// Appendix B, k1 (24)/(25) and k2 (26)/(27) and c2 (28)/(29): every entry is legible once the
// OCR's "7.0i ḋ_i" is read as 7.0·l̇·ḋ_i (the dot of l̇ lost; "i" cannot be the element index:
// the entries would not be dimensionally homogeneous, and with "l̇" every entry agrees with
// the integral (3.22) to all printed digits). The constants C1…C5 are printed with 16
// digits: tolerance 1e-13 relative to the largest entry (printed precision plus round-off).
// This test also decides the reading of (3.22): with its printed first ḋ-term ḋ NᵀN′ instead of
// ḋ ṄᵀN′ (the Lagrangian (3.6) expanded), k1(1,1) would contain a term 35·ḋ·l/(70 l) which
// is not in Appendix B and has the wrong units; the check below fails for that reading.
// k2 with m̂ is (4.11) with L̈ — as (3.1) and Appendix B, where (3.6) and (3.23) print L̇.
// @req R-ELEM-2 R-ELEM-3 R-ELEM-4
TEST(ElementMatrices, AgreesWithAppendixBK1K2C2) {
  const double l = 0.43;
  const double ld = 0.37;   // l̇
  const double dd = 0.83;   // ḋ_i
  const double d = 1.3;
  const double Ldd = 0.45;
  const double mh = 0.071;  // m̂
  const double rA = 0.9;
  const ElementMatrices e = element_matrices({l, ld, -0.21, d, dd, 0.17, Ldd}, {rA, 1.0},
                                             {true, mh, false});
  // (25)
  const double C1 = 0.1714285714285714, C2 = 0.1142857142857143, C3 = 0.0857142857142857,
               C4 = 0.0095238095238095, C5 = 0.0047619047619047;
  Matrix4 k1;
  k1(0, 0) = C1 * rA / l * (2.0 * ld * ld + 7.0 * dd * dd - 7.0 * ld * dd);
  k1(0, 1) = rA * (0.1 * dd * dd - 0.3 * ld * dd + C2 * ld * ld);
  k1(0, 2) = -C1 * rA / l * (2.0 * ld * ld + 7.0 * dd * dd - 7.0 * ld * dd);
  k1(0, 3) = -rA * (C3 * ld * ld - 0.1 * dd * dd - 0.1 * ld * dd);
  k1(1, 1) = C4 * rA * l * (14.0 * dd * dd - 7.0 * ld * dd + 4.0 * ld * ld);
  k1(1, 2) = -rA * (0.1 * dd * dd - 0.3 * ld * dd + C2 * ld * ld);
  k1(1, 3) = -C5 * rA * l * (7.0 * dd * dd - 7.0 * ld * dd + 6.0 * ld * ld);
  k1(2, 2) = C1 * rA / l * (2.0 * ld * ld + 7.0 * dd * dd - 7.0 * ld * dd);
  k1(2, 3) = rA * (C3 * ld * ld - 0.1 * dd * dd - 0.1 * ld * dd);
  k1(3, 3) = C4 * rA * l * (14.0 * dd * dd - 21.0 * ld * dd + 11.0 * ld * ld);
  // (27)
  const double D1 = 0.0333333333333333, D2 = 0.0166666666666667;
  Matrix4 k2;
  k2(0, 0) = -0.6 * Ldd / l * (-2.0 * mh - 2.0 * rA * d + rA * l);
  k2(0, 1) = -0.1 * Ldd * (-mh - rA * d + rA * l);
  k2(0, 2) = 0.6 * Ldd / l * (-2.0 * mh - 2.0 * rA * d + rA * l);
  k2(0, 3) = 0.1 * Ldd * (mh + rA * d);
  k2(1, 1) = -D1 * Ldd * l * (-4.0 * mh - 4.0 * rA * d + rA * l);
  k2(1, 2) = 0.1 * Ldd * (-mh - rA * d + rA * l);
  k2(1, 3) = D2 * Ldd * l * (-2.0 * mh - 2.0 * rA * d + rA * l);
  k2(2, 2) = -0.6 * Ldd / l * (-2.0 * mh - 2.0 * rA * d + rA * l);
  k2(2, 3) = -0.1 * Ldd * (mh + rA * d);
  k2(3, 3) = -D1 * Ldd * l * (-4.0 * mh - 4.0 * rA * d + 3.0 * rA * l);
  for (int r = 0; r < 4; ++r) {  // "upper part" printed; both are symmetric
    for (int c = 0; c < r; ++c) {
      k1(r, c) = k1(c, r);
      k2(r, c) = k2(c, r);
    }
  }
  // (29)
  const double E1 = 0.0047619047619048, E2 = 0.0142857142857143, E3 = 0.0023809523809524,
               E4 = 0.1857142857142857, E5 = 0.3142857142857143;
  Matrix4 c2;
  c2 << rA * (E4 * ld - 0.5 * dd), E1 * rA * l * (13.0 * ld + 21.0 * dd),
      -rA * (E4 * ld - 0.5 * dd), -E1 * rA * l * (ld + 21.0 * dd),
      E2 * rA * l * (3.0 * ld - 7.0 * dd), E2 * rA * l * l * ld,
      -E2 * rA * l * (3.0 * ld - 7.0 * dd), -E3 * rA * l * l * (ld + 7.0 * dd),
      rA * (E5 * ld - 0.5 * dd), -E1 * rA * l * (-22.0 * ld + 21.0 * dd),
      -rA * (E5 * ld - 0.5 * dd), E1 * rA * l * (-34.0 * ld + 21.0 * dd),
      E2 * rA * l * (-4.0 * ld + 7.0 * dd), E3 * rA * l * l * (-8.0 * ld + 7.0 * dd),
      -E2 * rA * l * (-4.0 * ld + 7.0 * dd), E2 * rA * l * l * ld;
  constexpr double kPrinted = 1e-13;  // 16 printed digits of the constants, plus round-off
  EXPECT_TRUE(matrices_near(e.k1, k1, kPrinted));
  EXPECT_TRUE(matrices_near(e.k2, k2, kPrinted));
  EXPECT_TRUE(matrices_near(e.c2, c2, kPrinted));
}

// Appendix B, IV (30)/(31), headed "The [m] Matrix", lists ṁ with every l̇ lost in the OCR:
// "ṁ(1,1) = C1 ρA l" with C1 = 13/35 can only be 13/35·ρA·l̇ (m(1,1) = 13/35 ρA l), and
// "ṁ(1,2) = C2 ρA l" is 11/105·ρA·l·l̇. Read with the units restored (ṁ_ij = C·ρA·l^p·l̇, p the
// power of l in m_ij minus 1) every coefficient agrees. C2, C4, C5, C6 are printed with 10
// significant digits only (0.1047619048000000): tolerance 1e-9 relative.
// Appendix B, V (32)/(33), ċ2: the dot levels are OCR-garbled throughout (l for l̇, l̇ for l̈,
// ḋ for d̈), and ċ2(1,2) prints "(l̇ + 21ḋ)" where the time derivative of the legible c2(1,2)
// = ρA l (13 l̇ + 21 ḋ)/210 needs "13": that entry is garbled beyond reading and is checked
// only through the finite-difference test. The other 15 entries are checked with the reading
// "C·(ρA l̇ (a l̇ + b ḋ) + ρA l (a l̈ + b d̈))", i.e. the total derivative of the printed c2
// entry; (1,1), (1,3), (3,1), (3,3) are legible as printed.
// @req R-ELEM-2 R-ELEM-5
TEST(ElementMatrices, AgreesWithAppendixBMdotAndC2dotReadAsStated) {
  const double l = 0.43, ld = 0.37, ldd = -0.21, dd = 0.83, ddd = 0.17, rA = 0.9;
  const ElementMatrices e = element_matrices({l, ld, ldd, 1.3, dd, ddd, 0.0}, {rA, 1.0}, {});
  const double C1 = 0.3714285714285714, C2 = 0.1047619048000000, C3 = 0.1285714285714286,
               C4 = 0.0619047619000000, C5 = 0.0285714285700000, C6 = 0.0214285714300000;
  Matrix4 md;
  md << C1 * rA * ld, C2 * rA * l * ld, C3 * rA * ld, -C4 * rA * l * ld,  //
      0, C5 * rA * l * l * ld, C4 * rA * l * ld, -C6 * rA * l * l * ld,     //
      0, 0, C1 * rA * ld, -C2 * rA * l * ld,                                 //
      0, 0, 0, C5 * rA * l * l * ld;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < r; ++c) {
      md(r, c) = md(c, r);
    }
  }
  EXPECT_TRUE(matrices_near(e.m_dot, md, 1e-9));  // 10 printed digits

  const double E1 = 0.0047619047619048, E2 = 0.0142857142857143, E3 = 0.0023809523809524,
               E4 = 0.1857142857142857, E5 = 0.3142857142857143, E6 = 0.02857142857;
  // d/dt [ρA l^p (a l̇ + b ḋ)] = ρA (p l^{p−1} l̇ (a l̇ + b ḋ) + l^p (a l̈ + b d̈)).
  const auto dt = [&](const int p, const double a, const double b) {
    return rA * (p * std::pow(l, p - 1) * ld * (a * ld + b * dd) + std::pow(l, p) * (a * ldd + b * ddd));
  };
  Matrix4 cd;
  cd(0, 0) = rA * (E4 * ldd - 0.5 * ddd);
  cd(0, 2) = -rA * (E4 * ldd - 0.5 * ddd);
  cd(0, 3) = -E1 * dt(1, 1.0, 21.0);
  cd(1, 0) = E2 * dt(1, 3.0, -7.0);
  cd(1, 1) = E2 * rA * l * l * ldd + E6 * rA * l * ld * ld;
  cd(1, 2) = -E2 * dt(1, 3.0, -7.0);
  cd(1, 3) = -E3 * rA * l * l * (ldd + 7.0 * ddd) - E1 * rA * l * ld * (ld + 7.0 * dd);
  cd(2, 0) = rA * (E5 * ldd - 0.5 * ddd);
  cd(2, 1) = -E1 * dt(1, -22.0, 21.0);
  cd(2, 2) = -rA * (E5 * ldd - 0.5 * ddd);
  cd(2, 3) = E1 * dt(1, -34.0, 21.0);
  cd(3, 0) = E2 * dt(1, -4.0, 7.0);
  cd(3, 1) = E3 * rA * l * l * (-8.0 * ldd + 7.0 * ddd) + E1 * rA * l * ld * (-8.0 * ld + 7.0 * dd);
  cd(3, 2) = -E2 * dt(1, -4.0, 7.0);
  cd(3, 3) = E2 * rA * l * l * ldd + E6 * rA * l * ld * ld;
  cd(0, 1) = e.c2_dot(0, 1);  // garbled (see above): checked by finite differences only
  EXPECT_TRUE(matrices_near(e.c2_dot, cd, 1e-10));  // E6 printed with 10 digits
}

namespace {

/// Kinematics of element j (0-based) of n along L(t) = 1 + 0.3t + 0.2t² + 0.05 sin 3t, with a
/// material speed offset v (pipes), as (3.5) prescribes: l = L/n, d = L − j l.
ElementKinematics along_profile(const double t, const int j, const int n, const double v) {
  const double L = 1.0 + 0.3 * t + 0.2 * t * t + 0.05 * std::sin(3.0 * t);
  const double Ld = 0.3 + 0.4 * t + 0.15 * std::cos(3.0 * t);
  const double Ldd = 0.4 - 0.45 * std::sin(3.0 * t);
  const double f = 1.0 / n;
  return {L * f, Ld * f, Ldd * f, L - j * L * f, Ld - j * Ld * f + v, Ldd - j * Ldd * f, Ldd};
}

}  // namespace

// ṁ and ċ2 are total time derivatives (3.28): along a smooth profile they must equal central
// differences (m(t+h) − m(t−h))/2h of the element's own m and c2. Truncation error h²/6·|m'''|
// ≈ 1e-9 relative for h = 1e-4 and O(1) derivatives; round-off ε/h ≈ 1e-12: the stated 1e-7
// relative bound holds with margin and fails for any missing chain-rule term (each is O(1)).
// Extrusion and retraction (t where L̇ < 0 does not occur: the sign of v covers flow both ways).
// @req R-ELEM-5
TEST(ElementMatrices, TimeDerivativesAgreeWithCentralDifferences) {
  const double h = 1e-4;
  for (const double t : {0.0, 0.7, 2.5}) {
    for (const int j : {0, 2, 3}) {
      for (const double v : {0.0, -1.7}) {
        const ElementMatrices e = element_matrices(along_profile(t, j, 4, v), kProps, {});
        const ElementMatrices ep = element_matrices(along_profile(t + h, j, 4, v), kProps, {});
        const ElementMatrices em = element_matrices(along_profile(t - h, j, 4, v), kProps, {});
        const Matrix4 md = (ep.m - em.m) / (2.0 * h);
        const Matrix4 cd = (ep.c2 - em.c2) / (2.0 * h);
        // Reference magnitudes: ṁ, ċ2 are sums of terms of size |m|/T, |c2|/T with T = 1 s the
        // profile's time scale; they can nearly cancel (ċ2 at t = 0.7), so the relative error
        // is taken against max(|ċ2|, |c2|/T).
        const double mscale = std::max(e.m_dot.cwiseAbs().maxCoeff(), e.m.cwiseAbs().maxCoeff());
        const double cscale = std::max(e.c2_dot.cwiseAbs().maxCoeff(), e.c2.cwiseAbs().maxCoeff());
        EXPECT_LE((md - e.m_dot).cwiseAbs().maxCoeff(), 1e-7 * mscale) << t << " " << j;
        EXPECT_LE((cd - e.c2_dot).cwiseAbs().maxCoeff(), 1e-7 * cscale) << t << " " << j;
      }
    }
  }
}

// Identities of the element (exact in exact arithmetic; round-off tolerance): m symmetric
// positive definite (Cholesky succeeds), k symmetric with exactly two zero eigenvalues — the
// rigid-body translation [1, 0, 1, 0] and rotation [0, 1, l, 1] are its null space — and two
// positive ones; k1 symmetric positive semi-definite (a Gram matrix); ṁ symmetric; c2 − c2ᵀ
// (the gyroscopic part of c_eq) skew.
// @req R-ELEM-6
TEST(ElementMatrices, SymmetryDefinitenessAndRigidBodyModes) {
  for (const double l : {0.05, 0.5, 2.0}) {
    const ElementMatrices e = element_matrices(generic(l), kProps, {true, 0.01, true});
    EXPECT_TRUE(matrices_near(e.m, e.m.transpose(), kRoundOff));
    EXPECT_EQ(flexb::la::CholeskySolver(e.m).status(), flexb::la::Status::success);
    EXPECT_TRUE(matrices_near(e.k, e.k.transpose(), kRoundOff));
    flexb::la::Vector4 translation(1.0, 0.0, 1.0, 0.0);
    flexb::la::Vector4 rotation(0.0, 1.0, l, 1.0);
    const double kscale = e.k.cwiseAbs().maxCoeff();
    EXPECT_LE((e.k * translation).cwiseAbs().maxCoeff(), kRoundOff * kscale);
    EXPECT_LE((e.k * rotation).cwiseAbs().maxCoeff(), kRoundOff * kscale * l);
    const flexb::la::SymmetricEigenResult ke =
        flexb::la::symmetric_generalized_eigen(e.k, flexb::la::identity(4));
    ASSERT_EQ(ke.status, flexb::la::Status::success);
    EXPECT_LE(std::abs(ke.eigenvalues(0)), 1e-12 * ke.eigenvalues(3));
    EXPECT_LE(std::abs(ke.eigenvalues(1)), 1e-12 * ke.eigenvalues(3));
    EXPECT_GT(ke.eigenvalues(2), 1e-6 * ke.eigenvalues(3));  // rank exactly 2 (zeros are ~1e-15)
    EXPECT_TRUE(matrices_near(e.k1, e.k1.transpose(), kRoundOff));
    const flexb::la::SymmetricEigenResult k1e =
        flexb::la::symmetric_generalized_eigen(e.k1, flexb::la::identity(4));
    EXPECT_GE(k1e.eigenvalues(0), -kRoundOff * k1e.eigenvalues(3));
    EXPECT_TRUE(matrices_near(e.m_dot, e.m_dot.transpose(), kRoundOff));
    const Matrix4 gyro = e.c2 - e.c2.transpose();
    EXPECT_TRUE(matrices_near(gyro, -gyro.transpose(), 0.0));
    EXPECT_TRUE(matrices_near(e.c_eq, e.m_dot + gyro, kRoundOff));
    EXPECT_TRUE(matrices_near(e.k_eq, e.k + e.c2_dot - e.k1 - e.k2, kRoundOff));
  }
}

// k2 vanishes when it is not formed (acceleration-field cause) and, when formed, for L̈ = 0
// (constant axial velocity), with and without a tip mass (Sec. 3.2). It is exactly zero: no
// tolerance. The tip mass enters m(2,2) (0-based; the thesis's m(3,3)) of the tip element
// only (4.10), exactly.
// @req R-ELEM-3 R-ELEM-4
TEST(ElementMatrices, K2VanishesWithoutRootForceOrAcceleration) {
  ElementKinematics kin = generic(0.4);
  const ElementMatrices field = element_matrices(kin, kProps, {false, 0.3, false});
  EXPECT_EQ(field.k2.cwiseAbs().maxCoeff(), 0.0);
  kin.L_ddot = 0.0;
  const ElementMatrices constant_speed = element_matrices(kin, kProps, {true, 0.3, false});
  EXPECT_EQ(constant_speed.k2.cwiseAbs().maxCoeff(), 0.0);
  kin.L_ddot = 2.0;
  const ElementMatrices pushed = element_matrices(kin, kProps, {true, 0.3, false});
  EXPECT_GT(pushed.k2.cwiseAbs().maxCoeff(), 0.0);
  const ElementMatrices tip = element_matrices(kin, kProps, {true, 0.3, true});
  Matrix4 dm = tip.m - pushed.m;
  EXPECT_EQ(dm(2, 2), 0.3);
  dm(2, 2) = 0.0;
  EXPECT_EQ(dm.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((tip.m_dot - pushed.m_dot).cwiseAbs().maxCoeff(), 0.0);  // m̂ is constant
}

// Sec. 3.3 claims ṁ — hence the symmetric part of c_eq — is positive definite during
// extrusion. For the element it is not: ṁ = l̇ ∂m/∂l and ∂m/∂l has the principal minor
// (13/35)(1/35) − (11/105)² = −0.000363 < 0 (for l = 1) in DOFs (y1, θ1), so ∂m/∂l has
// two positive and two negative eigenvalues (−0.00500 and −0.000407 ρA for l = 1, computed
// symbolically). The test asserts what holds: indefinite for l̇ ≠ 0, with the inertia
// (2 positive, 2 negative), trace > 0 for extrusion and < 0 for retraction.
// @req R-ELEM-7
TEST(ElementMatrices, MdotIsIndefiniteForTheElement) {
  for (const double ld : {0.5, -0.5}) {
    ElementKinematics kin = generic(1.0);
    kin.l_dot = ld;
    const ElementMatrices e = element_matrices(kin, {1.0, 1.0}, {});
    const flexb::la::SymmetricEigenResult r =
        flexb::la::symmetric_generalized_eigen(e.m_dot, flexb::la::identity(4));
    ASSERT_EQ(r.status, flexb::la::Status::success);
    int negative = 0;
    for (int i = 0; i < 4; ++i) {
      negative += r.eigenvalues(i) < 0.0 ? 1 : 0;
    }
    EXPECT_EQ(negative, 2);
    EXPECT_EQ(e.m_dot.trace() > 0.0, ld > 0.0);
    // The eigenvalues scale with l̇: the smallest is −0.00500496 ρA l̇ for ld > 0 (sympy).
    const double smallest = ld > 0.0 ? r.eigenvalues(0) : -r.eigenvalues(3);
    EXPECT_TRUE(near(smallest / std::abs(ld), -0.00500496027352405, 1e-9));
  }
}

// Shape functions (3.16): nodal interpolation N(0) = [1,0,0,0], N(l) = [0,0,1,0], N'(0) =
// [0,1,0,0], N'(l) = [0,0,0,1]; N1 + N3 = 1 (rigid translation); ∂N/∂l and ∂²N/∂x∂l at fixed
// x against central differences in l (h = 1e-5 l: truncation ~1e-10, round-off ~1e-11).
// @req R-ELEM-1
TEST(ElementMatrices, ShapeFunctionsInterpolateAndDifferentiate) {
  const double l = 0.7;
  const auto s0 = flexb::elem::shape_functions(0.0, l);
  const auto s1 = flexb::elem::shape_functions(l, l);
  EXPECT_TRUE(matrices_near(s0.N.asDiagonal(), flexb::la::Vector4(1, 0, 0, 0).asDiagonal(), kRoundOff));
  EXPECT_LE((s1.N - flexb::la::Vector4(0, 0, 1, 0)).cwiseAbs().maxCoeff(), kRoundOff);
  EXPECT_LE((s0.N_x - flexb::la::Vector4(0, 1, 0, 0)).cwiseAbs().maxCoeff(), kRoundOff);
  EXPECT_LE((s1.N_x - flexb::la::Vector4(0, 0, 0, 1)).cwiseAbs().maxCoeff(), kRoundOff);
  const double h = 1e-5 * l;
  for (const double x : {0.1, 0.35, 0.6}) {
    const auto s = flexb::elem::shape_functions(x, l);
    EXPECT_TRUE(near(s.N(0) + s.N(2), 1.0, kRoundOff));
    const auto sp = flexb::elem::shape_functions(x, l + h);
    const auto sm = flexb::elem::shape_functions(x, l - h);
    EXPECT_LE(((sp.N - sm.N) / (2 * h) - s.N_l).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LE(((sp.N_x - sm.N_x) / (2 * h) - s.N_xl).cwiseAbs().maxCoeff(), 1e-8);
    const auto sxp = flexb::elem::shape_functions(x + h, l);
    const auto sxm = flexb::elem::shape_functions(x - h, l);
    EXPECT_LE(((sxp.N - sxm.N) / (2 * h) - s.N_x).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LE(((sxp.N_x - sxm.N_x) / (2 * h) - s.N_xx).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LE(((sxp.N_xx - sxm.N_xx) / (2 * h) - s.N_xxx).cwiseAbs().maxCoeff(), 1e-6);
  }
}

// Pre-conditions (R-ERR-1 style): each argument just outside its range is refused with its
// name and value in the message.
// @req R-ELEM-8
TEST(ElementMatrices, RejectsArgumentsOutsideTheirRange) {
  using flexb::InvalidArgument;
  using flexb::testing::throws_with;
  ElementKinematics kin = generic(0.4);
  kin.l = 0.0;
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)element_matrices(kin, kProps, {}); }, "l = 0"));
  kin = generic(0.4);
  kin.d_dot = std::nan("");
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)element_matrices(kin, kProps, {}); }, "d_dot"));
  for (double* p : {&kin.l_dot, &kin.l_ddot, &kin.d, &kin.d_ddot, &kin.L_ddot}) {
    kin = generic(0.4);
    *p = INFINITY;
    EXPECT_THROW((void)element_matrices(kin, kProps, {}), InvalidArgument);
  }
  kin = generic(0.4);
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)element_matrices(kin, {-1.0, 1.0}, {}); }, "rho_A = -1"));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)element_matrices(kin, {1.0, -1.0}, {}); }, "EI = -1"));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)element_matrices(kin, kProps, {true, -0.5, false}); }, "tip_mass = -0.5"));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { (void)flexb::elem::shape_functions(0.8, 0.7); }, "x = 0.8"));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { (void)flexb::elem::shape_functions(0.0, -0.7); }, "l = -0.7"));
}

namespace {

/// A deterministic stream of values in [lo, hi] (a 64-bit LCG, Knuth's MMIX constants).
class Draws {
public:
  double next(const double lo, const double hi) {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state_ >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }

private:
  std::uint64_t state_ = 0x9E3779B97F4A7C15ULL;
};

}  // namespace

// @req NFR-INT-1 NFR-INT-5 R-ELEM-2
// The step's one-pass matrices (elem::step_matrices) equal the general path's m (bit for bit),
// c_eq + α m + β k and k_eq on 200 random-ish instants: l in [0.01, 3] m, every rate of either
// sign, ρA, EI, a tip mass at either node or none, k2 formed or not, α, β zero or not. Bound:
// the two paths sum the same products in another association, so an entry differs by a few
// units of round-off of the largest term that enters it: 64 ε × (the largest entry of m, ṁ,
// c2, k, k1, ċ2, k2, α m, β k), ε = 2.2e-16 (the entries of k_eq cancel down to 1e-3 of their
// terms at large l, so the bound is relative to the terms, not to the result).
TEST(ElementMatrices, StepMatricesEqualTheGeneralPath) {
  Draws draw;
  constexpr double kUlps = 64.0 * 2.220446049250313e-16;
  for (int trial = 0; trial < 200; ++trial) {
    const double l = draw.next(0.01, 3.0);
    const ElementKinematics kin{l,
                                draw.next(-0.5, 0.5),
                                trial % 3 == 0 ? 0.0 : draw.next(-2.0, 2.0),
                                draw.next(0.0, 5.0),
                                draw.next(-0.5, 0.5),
                                trial % 3 == 0 ? 0.0 : draw.next(-2.0, 2.0),
                                draw.next(-3.0, 3.0)};
    const ElementProperties props{draw.next(0.1, 10.0), trial % 7 == 0 ? 0.0 : draw.next(0.5, 20.0)};
    ElementTerms terms;
    terms.axial_load = trial % 2 == 0;
    terms.tip_mass = trial % 5 == 0 ? 0.0 : draw.next(0.0, 2.0);
    terms.tip_mass_at_right_node = trial % 4 == 1;
    terms.tip_mass_at_left_node = trial % 4 == 2;
    const double alpha = trial % 3 == 1 ? 0.0 : draw.next(0.0, 5.0);
    const double beta = trial % 3 == 1 ? 0.0 : draw.next(0.0, 1e-3);
    const ElementMatrices g = element_matrices(kin, props, terms);
    flexb::elem::StepMatrices f;
    flexb::elem::step_matrices(kin, props, terms, alpha, beta, f);
    EXPECT_EQ(f.m, g.m) << "trial " << trial;
    const Matrix4 c = g.c_eq + alpha * g.m + beta * g.k;
    double scale = 0.0;
    for (const Matrix4* a : {&g.m, &g.m_dot, &g.c2, &g.k, &g.k1, &g.c2_dot, &g.k2}) {
      scale = std::max(scale, a->cwiseAbs().maxCoeff());
    }
    scale = std::max({scale, alpha * g.m.cwiseAbs().maxCoeff(), beta * g.k.cwiseAbs().maxCoeff()});
    EXPECT_LE((f.c - c).cwiseAbs().maxCoeff(), kUlps * scale) << "trial " << trial;
    EXPECT_LE((f.k_eq - g.k_eq).cwiseAbs().maxCoeff(), kUlps * scale) << "trial " << trial;
  }
  EXPECT_THROW(flexb::elem::step_matrices(generic(-1.0), {1.0, 1.0}, {}, 0.0, 0.0,
                                          *std::make_unique<flexb::elem::StepMatrices>()),
               flexb::InvalidArgument);
}
