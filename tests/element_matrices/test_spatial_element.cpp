// Driver test of the spatial element (src/element_matrices/spatial_element.hpp; interfaces/
// element_matrices.md, spatial part). Inputs: element lengths 0.1…1.5 m with rates of both signs
// and a frame motion with every component non-zero, so that every term is formed; the expected
// values come from the planar element (the decoupled limit), from identities (symmetry,
// skewness), from closed-form polynomial integrals and from central finite differences.
#include "element_matrices/element_matrices.hpp"
#include "element_matrices/spatial_element.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace {

using flexb::elem::RigidBodyMotion;
using flexb::elem::SpatialKinematics;
using flexb::elem::SpatialMatrices;
using flexb::elem::SpatialProperties;
using flexb::elem::SpatialTerms;
using flexb::elem::spatial_dof;
using flexb::elem::spatial_element;
using flexb::la::Matrix4;
using flexb::la::Matrix8;
using flexb::la::Vector8;
using flexb::testing::kRoundOff;

/// max |a − b| ≤ tol · max(1, max|b|)  (entries of an element matrix are O(max|b|)).
template <class M>
::testing::AssertionResult close(const M& a, const M& b, const double tol) {
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  return flexb::testing::near((a - b).cwiseAbs().maxCoeff(), 0.0, 0.0, tol * scale)
         << "\n a =\n" << a << "\n b =\n" << b;
}

/// The 4×4 block of plane p (rows) and plane q (columns) of an 8×8 matrix.
Matrix4 block(const Matrix8& a, const int p, const int q) {
  Matrix4 b;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      b(i, j) = a(spatial_dof(p, i), spatial_dof(q, j));
    }
  }
  return b;
}

/// The planar matrix in the z plane's sign convention (6.3): slopes Φ = −z_x.
Matrix4 to_z_plane(const Matrix4& a) {
  const Matrix4 s = flexb::la::Vector4(1.0, -1.0, 1.0, -1.0).asDiagonal();
  return s * a * s;
}

/// Element i of n of a protruding beam of length L(t) = L0 + v t + a t²/2 from the frame origin
/// (d_i = L(1 − (i−1)/n) (3.5), X0 = L − d_i, the material moving along X at L̇).
SpatialKinematics protruding(const double t, const int i, const int n) {
  const double L = 0.9 + 0.3 * t + 0.1 * t * t;
  const double Ld = 0.3 + 0.2 * t;
  const double Ldd = 0.2;
  const double f = 1.0 - static_cast<double>(i - 1) / n;
  return {L / n, Ld / n, Ldd / n, L * f, Ld * f, Ldd * f, L - L * f, Ld - Ld * f, Ld, Ldd};
}

/// A frame motion with ω(t) = ω0 + ω1 t and V(t) = V0 + V1 t, every component non-zero.
RigidBodyMotion moving_frame(const double t) {
  RigidBodyMotion mo;
  mo.omega = {0.7 - 0.2 * t, -0.4 + 0.3 * t, 1.1 + 0.5 * t};
  mo.omega_dot = {-0.2, 0.3, 0.5};
  mo.V = {0.2 + 0.1 * t, -0.3 + 0.4 * t, 0.5 - 0.2 * t};
  mo.V_dot = {0.1, 0.4, -0.2};
  mo.a_x = 0.35;
  return mo;
}

const SpatialProperties kProps{0.0183, 0.061, 0.098};

// @req R-SPAT-1 R-SPATEL-1
// With ω = V = 0 the spatial element decouples: its y–y block equals the planar element with
// EI_z, its z–z block the planar element with EI_y in the sign convention of (6.3), and the y–z
// blocks are exactly zero — for m, k, k1, k2, c2, ṁ, ċ2, c_eq, k_eq, with and without a tip mass
// (the tip element of a protruding beam, ḋ = l̇). Tolerance: both sides are exact quadratures of
// the same polynomials by different rules, so they agree to round-off (kRoundOff).
TEST(SpatialElement, WithoutRigidMotionEqualsTwoPlanarElements) {
  for (const int n : {1, 3, 5}) {
    for (int i = 1; i <= n; ++i) {
      for (const double t : {0.0, 1.7}) {
        const SpatialKinematics kin = protruding(t, i, n);
        const double m_tip = i == n ? 0.004 : 0.0;
        const SpatialMatrices s =
            spatial_element(kin, kProps, {}, {true, m_tip, i == n});
        const flexb::elem::ElementKinematics pk{kin.l, kin.l_dot, kin.l_ddot, kin.d,
                                                kin.d_dot, kin.d_ddot, kin.L_ddot};
        const flexb::elem::ElementTerms terms{true, m_tip, i == n};
        const auto py = flexb::elem::element_matrices(pk, {kProps.rho_A, kProps.EI_z}, terms);
        const auto pz = flexb::elem::element_matrices(pk, {kProps.rho_A, kProps.EI_y}, terms);
        const std::array<std::pair<const Matrix8*, std::pair<const Matrix4*, const Matrix4*>>, 9>
            pairs{{{&s.m, {&py.m, &pz.m}},
                   {&s.k, {&py.k, &pz.k}},
                   {&s.k1, {&py.k1, &pz.k1}},
                   {&s.k2, {&py.k2, &pz.k2}},
                   {&s.c2, {&py.c2, &pz.c2}},
                   {&s.m_dot, {&py.m_dot, &pz.m_dot}},
                   {&s.c2_dot, {&py.c2_dot, &pz.c2_dot}},
                   {&s.c_eq, {&py.c_eq, &pz.c_eq}},
                   {&s.k_eq, {&py.k_eq, &pz.k_eq}}}};
        for (const auto& [a, planar] : pairs) {
          EXPECT_TRUE(close(block(*a, 0, 0), *planar.first, kRoundOff)) << "n " << n << " i " << i;
          EXPECT_TRUE(close(block(*a, 1, 1), to_z_plane(*planar.second), kRoundOff))
              << "n " << n << " i " << i;
          EXPECT_EQ(block(*a, 0, 1), Matrix4::Zero());
          EXPECT_EQ(block(*a, 1, 0), Matrix4::Zero());
        }
        EXPECT_FALSE(s.rotation);
        EXPECT_FALSE(s.translation);
        EXPECT_EQ(s.r_eq, Vector8::Zero());
      }
    }
  }
}

// Bitwise equality of two element results (every matrix, vector and flag).
bool identical(const SpatialMatrices& a, const SpatialMatrices& b) {
  const auto same = [](const auto& x, const auto& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(x.size())) ==
           0;
  };
  return same(a.m, b.m) && same(a.k, b.k) && same(a.k1, b.k1) && same(a.k2, b.k2) &&
         same(a.k3, b.k3) && same(a.k4, b.k4) && same(a.k5, b.k5) && same(a.k6, b.k6) &&
         same(a.k7, b.k7) && same(a.k8, b.k8) && same(a.c2, b.c2) && same(a.c3, b.c3) &&
         same(a.m_dot, b.m_dot) && same(a.c2_dot, b.c2_dot) && same(a.c3_dot, b.c3_dot) &&
         same(a.c_eq, b.c_eq) && same(a.k_eq, b.k_eq) && same(a.r1, b.r1) && same(a.r2, b.r2) &&
         same(a.r2_dot, b.r2_dot) && same(a.r_eq, b.r_eq) && a.rotation == b.rotation &&
         a.translation == b.translation;
}

// @req R-SPATEL-2
// A rotation of zero (ω = ω̇ = 0, written as signed zeros) gives bit for bit the result of no
// rotation, both in a translating frame and at rest; a zero frame acceleration a_x equals none;
// a zero tip mass on the tip element equals no tip mass.
TEST(SpatialElement, ZeroMotionEqualsNoMotionBitForBit) {
  const SpatialKinematics kin = protruding(0.4, 2, 3);
  RigidBodyMotion translating;
  translating.V = {0.2, -0.3, 0.5};
  translating.V_dot = {0.1, 0.4, -0.2};
  RigidBodyMotion zero_rotation = translating;
  zero_rotation.omega = {-0.0, 0.0, -0.0};
  zero_rotation.omega_dot = {0.0, -0.0, 0.0};
  zero_rotation.a_x = -0.0;
  const SpatialTerms terms{true, 0.003, false};
  EXPECT_TRUE(identical(spatial_element(kin, kProps, translating, terms),
                        spatial_element(kin, kProps, zero_rotation, terms)));
  RigidBodyMotion still;
  still.omega = {0.0, -0.0, 0.0};
  EXPECT_TRUE(identical(spatial_element(kin, kProps, {}, terms),
                        spatial_element(kin, kProps, still, terms)));
  EXPECT_TRUE(identical(spatial_element(kin, kProps, {}, {true, 0.0, false}),
                        spatial_element(kin, kProps, {}, {true, 0.0, true})));
  const SpatialMatrices s = spatial_element(kin, kProps, translating, terms);
  EXPECT_FALSE(s.rotation);
  EXPECT_TRUE(s.translation);
  for (const Matrix8* a : {&s.k3, &s.k4, &s.k5, &s.k6, &s.k7, &s.k8, &s.c3, &s.c3_dot}) {
    EXPECT_EQ(*a, Matrix8::Zero());
  }
}

// @req R-SPAT-1 R-SPATEL-3
// Structure where the theory says: m, k, k1, k2, k3, k4, k5 and ṁ are symmetric (quadratic
// forms of the Lagrangian); c3 and ċ3 are skew (gyroscopic, (6.30)); c_eq − ṁ is skew; k3 and
// k5 are positive semi-definite in the sense of their diagonals (softening and stiffening with
// ω_x² + ω_z² ≥ 0 and a tension ≥ 0). Tolerance: the symmetric entries are the same products
// summed in another order: round-off (kRoundOff).
TEST(SpatialElement, SymmetryAndSkewness) {
  for (const int i : {1, 2, 3}) {
    const SpatialMatrices s =
        spatial_element(protruding(0.8, i, 3), kProps, moving_frame(0.8), {true, 0.004, i == 3});
    ASSERT_TRUE(s.rotation);
    for (const Matrix8* a : {&s.m, &s.k, &s.k1, &s.k2, &s.k3, &s.k4, &s.k5, &s.m_dot}) {
      EXPECT_TRUE(close(Matrix8(*a), Matrix8(a->transpose()), kRoundOff));
    }
    for (const Matrix8* a : {&s.c3, &s.c3_dot}) {
      EXPECT_TRUE(close(Matrix8(*a), Matrix8(-a->transpose()), kRoundOff));
    }
    const Matrix8 g = s.c_eq - s.m_dot;
    EXPECT_TRUE(close(g, Matrix8(-g.transpose()), kRoundOff));
    for (int j = 0; j < 8; ++j) {
      EXPECT_GE(s.k3(j, j), 0.0);
      EXPECT_GE(s.k5(j, j), 0.0);
    }
    EXPECT_NE(block(s.c3, 0, 1), Matrix4::Zero());  // the gyroscopic coupling is present
  }
}

/// Coefficients (in ξ, ascending) of the slope functions of (3.16): N'_j · l^{e_j} as
/// polynomials in ξ, with N' = [φ1'/l, φ2', φ3'/l, φ4'].
using Poly = std::array<double, 7>;
Poly multiply(const Poly& a, const Poly& b) {
  Poly c{};
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (std::size_t j = 0; i + j < c.size(); ++j) {
      c[i + j] += a[i] * b[j];
    }
  }
  return c;
}
double integrate01(const Poly& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    s += p[i] / static_cast<double>(i + 1);
  }
  return s;
}

// @req R-SPAT-1 R-SPATEL-4
// Centrifugal stiffening k5 (6.54) against its closed form for a uniform beam: with the force
// of (6.54) as printed, F(x) = Ω²(L m̂ + ρA(d(L + x) − (d² + x²)/2 − L x)) = t0 + t1 x + t2 x²,
// k5 = Σ_k t_k l^{k+1} ∫₀¹ ξ^k N'ᵀN' dξ with the polynomial products integrated exactly
// (independent of the element's Gauss rule); both planes, Ω² = ω_y² + ω_z²; also the classical
// ∫N'ᵀN' dx = (1/30l)[36 3l −36 3l; …] for k = 0. Tolerance: round-off (kRoundOff).
TEST(SpatialElement, CentrifugalStiffeningMatchesClosedForm) {
  const int n = 4;
  for (int i = 1; i <= n; ++i) {
    const SpatialKinematics kin = protruding(0.5, i, n);
    const double L = kin.X0 + kin.d;
    const double m_tip = 0.005;
    RigidBodyMotion mo;
    mo.omega = {0.3, 1.2, 2.1};
    const SpatialMatrices s = spatial_element(kin, kProps, mo, {false, m_tip, i == n});
    const double spin2 = 1.2 * 1.2 + 2.1 * 2.1;
    const double rA = kProps.rho_A;
    const double d = kin.d;
    const double l = kin.l;
    const std::array<double, 3> t{spin2 * (L * m_tip + rA * (d * L - 0.5 * d * d)),
                                  spin2 * rA * (d - L), -0.5 * spin2 * rA};
    // N'_j as polynomials in ξ, each times its power of l: slope entries have no 1/l.
    const std::array<Poly, 4> dphi{Poly{0, -6, 6}, Poly{1, -4, 3}, Poly{0, 6, -6},
                                   Poly{0, -2, 3}};
    const std::array<double, 4> scale{1.0 / l, 1.0, 1.0 / l, 1.0};
    Matrix4 planar = Matrix4::Zero();
    Matrix4 i0 = Matrix4::Zero();
    for (std::size_t a = 0; a < 4; ++a) {
      for (std::size_t b = 0; b < 4; ++b) {
        const Poly prod = multiply(dphi[a], dphi[b]);
        for (std::size_t k = 0; k < 3; ++k) {
          Poly shifted{};
          for (std::size_t j = 0; j + k < shifted.size(); ++j) {
            shifted[j + k] = prod[j];
          }
          const double integral = integrate01(shifted) * std::pow(l, static_cast<double>(k + 1));
          planar(static_cast<long>(a), static_cast<long>(b)) +=
              t[k] * scale[a] * scale[b] * integral;
          if (k == 0) {
            i0(static_cast<long>(a), static_cast<long>(b)) = scale[a] * scale[b] * integral;
          }
        }
      }
    }
    Matrix4 classical;
    classical << 36, 3 * l, -36, 3 * l, 3 * l, 4 * l * l, -3 * l, -l * l, -36, -3 * l, 36, -3 * l,
        3 * l, -l * l, -3 * l, 4 * l * l;
    classical /= 30.0 * l;
    EXPECT_TRUE(close(i0, classical, kRoundOff));
    EXPECT_TRUE(close(block(s.k5, 0, 0), planar, kRoundOff)) << "element " << i;
    EXPECT_TRUE(close(block(s.k5, 1, 1), to_z_plane(planar), kRoundOff)) << "element " << i;
    EXPECT_EQ(block(s.k5, 0, 1), Matrix4::Zero());
  }
}

// @req R-SPAT-1 R-SPATEL-5
// ṁ, ċ2, ċ3 and ṙ2 against central differences of m, c2, c3 and r2 along a consistent motion
// (L(t) = 0.9 + 0.3t + 0.1t², ω and V linear in t), for each element of three, with a tip mass.
// Step h = 1e-4 s: truncation |f'''| h²/6 with |f'''| = O(1) is ~1e-9, round-off ε|f|/h ~ 1e-12;
// 1e-7 relative to the largest entry leaves a wide margin and still fails for any missing term
// (the smallest term, through l̈ or ω̇, is ~1e-2 of the largest).
TEST(SpatialElement, RatesMatchFiniteDifferences) {
  const double h = 1e-4;
  const double tol = 1e-7;
  const double t = 0.6;
  for (int i = 1; i <= 3; ++i) {
    const SpatialTerms terms{true, 0.004, i == 3};
    auto at = [&](const double s) {
      return spatial_element(protruding(s, i, 3), kProps, moving_frame(s), terms);
    };
    const SpatialMatrices e = at(t);
    const SpatialMatrices p = at(t + h);
    const SpatialMatrices q = at(t - h);
    EXPECT_TRUE(close(Matrix8((p.m - q.m) / (2 * h)), e.m_dot, tol)) << "element " << i;
    EXPECT_TRUE(close(Matrix8((p.c2 - q.c2) / (2 * h)), e.c2_dot, tol)) << "element " << i;
    EXPECT_TRUE(close(Matrix8((p.c3 - q.c3) / (2 * h)), e.c3_dot, tol)) << "element " << i;
    EXPECT_TRUE(close(Vector8((p.r2 - q.r2) / (2 * h)), e.r2_dot, tol)) << "element " << i;
  }
}

// @req R-SPATEL-6
// The equation assembles as derived: c_eq = ṁ + c2 − c2ᵀ + c3, k_eq = k + ċ2 + ½ċ3 − k1 − k2 −
// k3 − k4 + k5 − sym(k6) − sym(k7) + sym(k8), r_eq = r1 − ṙ2 (exact: the same operations).
// And a rigid-frame identity of the Lagrangian: a point mass alone (the tip-mass terms at a
// node, beam mass → 0 is not allowed, so the beam's share is subtracted) feels the inertial
// force of a frame spinning about X: −m̂(ω̇_x × r + 2ω_x × ṙ + ω_x × (ω_x × r)) in y–z, i.e. the
// rows of y2, z2 of c_eq and k_eq are m̂[0 −2ω_x; 2ω_x 0] and m̂[−ω_x² −ω̇_x; ω̇_x −ω_x²].
TEST(SpatialElement, ElementEquationAndPointMassInRotatingFrame) {
  const SpatialKinematics kin = protruding(0.3, 3, 3);
  const RigidBodyMotion mo = moving_frame(0.3);
  const SpatialMatrices s = spatial_element(kin, kProps, mo, {true, 0.004, true});
  const auto sym = [](const Matrix8& a) { return Matrix8(0.5 * (a + a.transpose())); };
  EXPECT_TRUE(close(s.c_eq, Matrix8(s.m_dot + s.c2 - s.c2.transpose() + s.c3), kRoundOff));
  EXPECT_TRUE(close(s.k_eq,
                    Matrix8(s.k + s.c2_dot + 0.5 * s.c3_dot - s.k1 - s.k2 - s.k3 - s.k4 + s.k5 -
                            sym(s.k6) - sym(s.k7) + sym(s.k8)),
                    kRoundOff));
  EXPECT_TRUE(close(s.r_eq, Vector8(s.r1 - s.r2_dot), kRoundOff));

  // Point mass: difference of the tip element with and without m̂ (the beam's share cancels),
  // for a frame spinning about X only and a fixed length (the tip mass then has no convective
  // terms); only ω_x-terms then act on the tip mass.
  const SpatialKinematics fixed{0.4, 0.0, 0.0, 0.4, 0.0, 0.0, 0.6, 0.0, 0.0, 0.0};
  RigidBodyMotion spin;
  spin.omega = {1.3, 0.0, 0.0};
  spin.omega_dot = {0.7, 0.0, 0.0};
  const double m_tip = 0.02;
  const SpatialMatrices with = spatial_element(fixed, kProps, spin, {false, m_tip, true});
  const SpatialMatrices without = spatial_element(fixed, kProps, spin, {false, 0.0, true});
  const Matrix8 dc = with.c_eq - without.c_eq;
  const Matrix8 dk = with.k_eq - without.k_eq;
  const int y2 = spatial_dof(0, 2);
  const int z2 = spatial_dof(1, 2);
  const double tol = 1e-14;  // round-off of differences of O(1e-2) entries
  EXPECT_NEAR(dc(y2, z2), -2.0 * m_tip * 1.3, tol);
  EXPECT_NEAR(dc(z2, y2), 2.0 * m_tip * 1.3, tol);
  EXPECT_NEAR(dk(y2, y2), -m_tip * 1.3 * 1.3, tol);
  EXPECT_NEAR(dk(z2, z2), -m_tip * 1.3 * 1.3, tol);
  EXPECT_NEAR(dk(y2, z2), -m_tip * 0.7, tol);
  EXPECT_NEAR(dk(z2, y2), m_tip * 0.7, tol);
  EXPECT_NEAR((with.m - without.m)(y2, y2), m_tip, tol);
}

// @req R-SPATEL-7
// Pre-conditions: a non-positive length, a negative EI, a negative tip mass and non-finite
// kinematics or motion are refused with the argument's name.
TEST(SpatialElement, PreconditionsAreChecked) {
  using flexb::InvalidArgument;
  using flexb::testing::throws_with;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SpatialKinematics kin = protruding(0.0, 1, 2);
  EXPECT_TRUE(throws_with<InvalidArgument>(
      [&] { (void)spatial_element({0.0}, kProps, {}, {}); }, "spatial_element: l = 0"));
  kin.X0_dot = nan;
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)spatial_element(kin, kProps, {}, {}); },
                                           "X0_dot"));
  kin = protruding(0.0, 1, 2);
  EXPECT_TRUE(throws_with<InvalidArgument>(
      [&] { (void)spatial_element(kin, {0.0, 1.0, 1.0}, {}, {}); }, "rho_A"));
  EXPECT_TRUE(throws_with<InvalidArgument>(
      [&] { (void)spatial_element(kin, {1.0, -1.0, 1.0}, {}, {}); }, "EI_y"));
  EXPECT_TRUE(throws_with<InvalidArgument>(
      [&] { (void)spatial_element(kin, {1.0, 1.0, -1.0}, {}, {}); }, "EI_z"));
  EXPECT_TRUE(throws_with<InvalidArgument>(
      [&] { (void)spatial_element(kin, kProps, {}, {false, -1.0, true}); }, "tip_mass"));
  RigidBodyMotion mo;
  mo.omega_dot = {0.0, nan, 0.0};
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)spatial_element(kin, kProps, mo, {}); },
                                           "omega_dot"));
  mo = {};
  mo.a_x = nan;
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)spatial_element(kin, kProps, mo, {}); },
                                           "a_x"));
}

// @req R-ROT-1
// The planar element's rotation terms (rotation about Z alone) equal the y plane of the spatial
// element in the same frame motion: k3, k5 and r_eq (r1 − ṙ2) against the y–y block and the y
// entries, on every element of an extruding and accelerating beam with a tip mass, at a time
// with ω̇_z ≠ 0; and the rotation enters k_eq as k5 − k3. Tolerance: both sides are exact
// quadratures of the same polynomials, so they agree to round-off (kRoundOff × scale). A zero
// rate gives exactly zero terms. Pre-conditions: non-finite ω is refused.
TEST(PlanarRotation, EqualsTheSpatialElementsYPlane) {
  const int n = 3;
  const double t = 0.8;
  RigidBodyMotion mo;
  mo.omega = {0.0, 0.0, 1.3 + 0.4 * t};
  mo.omega_dot = {0.0, 0.0, 0.4};
  for (int i = 1; i <= n; ++i) {
    const SpatialKinematics kin = protruding(t, i, n);
    const double m_tip = 0.004;
    const SpatialMatrices s = spatial_element(kin, kProps, mo, {true, m_tip, i == n});
    const flexb::elem::ElementKinematics pk{kin.l, kin.l_dot, kin.l_ddot, kin.d,
                                            kin.d_dot, kin.d_ddot, kin.L_ddot};
    const flexb::elem::ElementTerms terms{true, m_tip, i == n};
    const flexb::elem::ElementProperties props{kProps.rho_A, kProps.EI_z};
    const auto em = flexb::elem::element_matrices(pk, props, terms);
    flexb::elem::PlanarRotationTerms rt;
    const flexb::elem::PlanarRotation rot{mo.omega[2], mo.omega_dot[2], kin.X0, kin.X0_dot,
                                          kin.axial_speed};
    flexb::elem::planar_rotation_terms(pk, props, terms, rot, em.m, rt);
    EXPECT_TRUE(close(rt.k3, block(s.k3, 0, 0), kRoundOff)) << "element " << i;
    EXPECT_TRUE(close(rt.k5, block(s.k5, 0, 0), kRoundOff)) << "element " << i;
    const Matrix4 k_eq = em.k_eq + rt.k5 - rt.k3;
    EXPECT_TRUE(close(k_eq, block(s.k_eq, 0, 0), kRoundOff)) << "element " << i;
    flexb::la::Vector4 r_y;
    for (int j = 0; j < 4; ++j) {
      r_y(j) = s.r_eq(spatial_dof(0, j));
    }
    EXPECT_TRUE(close(rt.r_eq, r_y, kRoundOff)) << "element " << i;
    EXPECT_GT(rt.r_eq.cwiseAbs().maxCoeff(), 0.0);

    flexb::elem::planar_rotation_terms(pk, props, terms, {0.0, 0.0, kin.X0, kin.X0_dot, 0.3},
                                       em.m, rt);
    EXPECT_EQ(rt.k3, Matrix4::Zero());
    EXPECT_EQ(rt.k5, Matrix4::Zero());
    EXPECT_EQ(rt.r_eq, flexb::la::Vector4::Zero());
  }
  const SpatialKinematics kin = protruding(t, 1, n);
  const flexb::elem::ElementKinematics pk{kin.l, 0.0, 0.0, kin.d, 0.0, 0.0, 0.0};
  flexb::elem::PlanarRotationTerms rt;
  EXPECT_THROW(flexb::elem::planar_rotation_terms(
                   pk, {1.0, 1.0}, {}, {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0, 0.0},
                   Matrix4::Zero(), rt),
               flexb::InvalidArgument);
}

}  // namespace

namespace {

/// A fixed pseudo-random sequence (SplitMix64), uniform in [lo, hi): the instants of the step
/// subset's test are random-ish but the same on every run.
class StepDraws {
public:
  double next(const double lo, const double hi) {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    z ^= z >> 31U;
    return lo + (hi - lo) * static_cast<double>(z >> 11U) * 0x1.0p-53;
  }

private:
  std::uint64_t state_ = 0x2545F4914F6CDD1DULL;
};

/// A frame motion drawn for trial `trial`: every component non-zero in most trials, no rotation
/// in every fifth (a translation only), no motion at all in every seventh, a_x = 0 in every third.
RigidBodyMotion drawn_motion(StepDraws& draw, const int trial) {
  RigidBodyMotion mo;
  for (std::size_t i = 0; i < 3; ++i) {
    mo.omega[i] = draw.next(-2.0, 2.0);
    mo.omega_dot[i] = draw.next(-3.0, 3.0);
    mo.V[i] = draw.next(-1.0, 1.0);
    mo.V_dot[i] = draw.next(-2.0, 2.0);
  }
  mo.a_x = trial % 3 == 0 ? 0.0 : draw.next(-4.0, 4.0);
  if (trial % 5 == 0 || trial % 7 == 0) {
    mo.omega = {};
    mo.omega_dot = {};
  }
  if (trial % 7 == 0) {
    mo.V = {};
    mo.V_dot = {};
  }
  return mo;
}

/// The largest entry of every matrix (or of every load vector) of the general path's set.
double largest_term(const SpatialMatrices& g) {
  double scale = 0.0;
  for (const Matrix8* a : {&g.m, &g.k, &g.k1, &g.k2, &g.k3, &g.k4, &g.k5, &g.k6, &g.k7, &g.k8,
                           &g.c2, &g.c3, &g.m_dot, &g.c2_dot, &g.c3_dot}) {
    scale = std::max(scale, a->cwiseAbs().maxCoeff());
  }
  return scale;
}

double largest_load(const SpatialMatrices& g) {
  return std::max({g.r1.cwiseAbs().maxCoeff(), g.r2_dot.cwiseAbs().maxCoeff()});
}

}  // namespace

// @req NFR-SPAT-3 R-SPATEL-6
// The step's one-pass subset (elem::spatial_step_matrices) equals the general path's m, c_eq,
// k_eq and r_eq on 200 random-ish instants: l in [0.01, 3] m, every rate of either sign, X0 and
// the axial speed of either sign, ρA, EI_y, EI_z (zero in some trials), the rotation on (every
// component of ω, ω̇, V, V̇ non-zero) in most trials, a translation only or no motion in others,
// a_x zero or not, k2 formed or not, a tip mass on the element or not. Bound: the two paths sum
// the same products in another association (the subset forms y-plane moments and signs them for
// the z plane), so an entry differs by a few units of round-off of the largest term entering
// it: 64 ε × the largest entry of the general path's matrices (of r1, ṙ2 for r_eq); the entries
// of k_eq cancel far below their terms, so the bound is relative to the terms, not the result.
// Where the general path forms a term exactly zero (no rotation: the coupling blocks; no motion:
// r_eq) the subset does too, bit for bit. Pre-conditions: as spatial_element (one check each
// way, both throw).
TEST(SpatialElement, StepMatricesEqualTheGeneralPath) {
  constexpr double kUlps = 64.0 * std::numeric_limits<double>::epsilon();
  StepDraws draw;
  for (int trial = 0; trial < 200; ++trial) {
    const SpatialKinematics kin{draw.next(0.01, 3.0),  draw.next(-0.5, 0.5),
                                draw.next(-2.0, 2.0),  draw.next(0.0, 5.0),
                                draw.next(-0.5, 0.5),  draw.next(-2.0, 2.0),
                                draw.next(-1.0, 4.0),  draw.next(-0.5, 0.5),
                                draw.next(-0.6, 0.6),  draw.next(-3.0, 3.0)};
    const SpatialProperties props{draw.next(0.01, 10.0),
                                  trial % 11 == 0 ? 0.0 : draw.next(0.05, 20.0),
                                  trial % 13 == 0 ? 0.0 : draw.next(0.05, 20.0)};
    const RigidBodyMotion mo = drawn_motion(draw, trial);
    const SpatialTerms terms{trial % 2 == 0, trial % 4 == 3 ? 0.0 : draw.next(0.0, 2.0),
                             trial % 3 != 1};
    const SpatialMatrices g = spatial_element(kin, props, mo, terms);
    flexb::elem::SpatialStepMatrices f;
    flexb::elem::spatial_step_matrices(kin, props, mo, terms, f);
    const double scale = largest_term(g);
    EXPECT_LE((f.m - g.m).cwiseAbs().maxCoeff(), kUlps * scale) << "trial " << trial;
    EXPECT_LE((f.c_eq - g.c_eq).cwiseAbs().maxCoeff(), kUlps * scale) << "trial " << trial;
    EXPECT_LE((f.k_eq - g.k_eq).cwiseAbs().maxCoeff(), kUlps * scale) << "trial " << trial;
    EXPECT_LE((f.r_eq - g.r_eq).cwiseAbs().maxCoeff(), kUlps * largest_load(g))
        << "trial " << trial;
    if (!g.rotation) {
      for (const Matrix8* a : {&f.m, &f.c_eq, &f.k_eq}) {
        EXPECT_EQ(block(*a, 0, 1), Matrix4::Zero()) << "trial " << trial;
        EXPECT_EQ(block(*a, 1, 0), Matrix4::Zero()) << "trial " << trial;
      }
    }
    if (!g.rotation && !g.translation) {
      EXPECT_EQ(f.r_eq, Vector8::Zero()) << "trial " << trial;
    }
  }
  flexb::elem::SpatialStepMatrices f;
  EXPECT_THROW(flexb::elem::spatial_step_matrices({0.0}, kProps, {}, {}, f),
               flexb::InvalidArgument);
  EXPECT_THROW(flexb::elem::spatial_step_matrices(protruding(0.0, 1, 2), kProps, {},
                                                  {false, -1.0, true}, f),
               flexb::InvalidArgument);
}
