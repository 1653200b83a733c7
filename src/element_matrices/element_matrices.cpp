// Module: element matrices — implementation. See element_matrices.hpp for the definitions.
//
// Every integral is taken in the element's natural coordinate ξ = x/l ∈ [0, 1], dx = l dξ, with
// N(ξ; l) = [φ1(ξ), l φ2(ξ), φ3(ξ), l φ4(ξ)] (the Hermite cubics of (3.16)). The total time
// derivatives are derivatives of these ξ-integrals with respect to l, l̇, ḋ (chain rule), so the
// moving upper limit x = l needs no separate Leibniz term.
#include "element_matrices/element_matrices.hpp"

#include "contracts/contracts.hpp"

#include <cmath>

namespace flexb::elem {

namespace {

constexpr const char* kWhere = "element_matrices";

/// Gauss–Legendre points on [0, 1] and their weights (an n-point rule integrates polynomials
/// of degree 2n − 1 exactly). Nodes ±1/√3; 0, ±√(3/5); ±√(3/7 ∓ 2/7·√(6/5)).
struct Rule2 {
  std::array<double, 2> xi;
  std::array<double, 2> w;
};
struct Rule3 {
  std::array<double, 3> xi;
  std::array<double, 3> w;
};
struct Rule4 {
  std::array<double, 4> xi;
  std::array<double, 4> w;
};

Rule2 make_rule2() {
  const double a = 1.0 / std::sqrt(3.0);
  return {{0.5 * (1.0 - a), 0.5 * (1.0 + a)}, {0.5, 0.5}};
}

Rule3 make_rule3() {
  const double a = std::sqrt(3.0 / 5.0);
  return {{0.5 * (1.0 - a), 0.5, 0.5 * (1.0 + a)}, {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0}};
}

Rule4 make_rule4() {
  const double s = 2.0 / 7.0 * std::sqrt(6.0 / 5.0);
  const double a = std::sqrt(3.0 / 7.0 - s);  // inner nodes
  const double b = std::sqrt(3.0 / 7.0 + s);  // outer nodes
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0;
  const double wb = (18.0 - std::sqrt(30.0)) / 36.0;
  return {{0.5 * (1.0 - b), 0.5 * (1.0 - a), 0.5 * (1.0 + a), 0.5 * (1.0 + b)},
          {0.5 * wb, 0.5 * wa, 0.5 * wa, 0.5 * wb}};
}

// The rules are immutable values computed once (no mutable global state).
const Rule2 kRule2 = make_rule2();
const Rule3 kRule3 = make_rule3();
const Rule4 kRule4 = make_rule4();

/// The Hermite cubics φ1..φ4 of ξ and their first three ξ-derivatives.
struct Cubics {
  std::array<double, 4> p;    ///< φ
  std::array<double, 4> p1;   ///< φ'
  std::array<double, 4> p2;   ///< φ''
  std::array<double, 4> p3;   ///< φ'''
};

Cubics cubics(const double xi) {
  const double x2 = xi * xi;
  const double x3 = x2 * xi;
  return {{1.0 - 3.0 * x2 + 2.0 * x3, xi - 2.0 * x2 + x3, 3.0 * x2 - 2.0 * x3, -x2 + x3},
          {-6.0 * xi + 6.0 * x2, 1.0 - 4.0 * xi + 3.0 * x2, 6.0 * xi - 6.0 * x2,
           -2.0 * xi + 3.0 * x2},
          {-6.0 + 12.0 * xi, -4.0 + 6.0 * xi, 6.0 - 12.0 * xi, -2.0 + 6.0 * xi},
          {12.0, 6.0, -12.0, 6.0}};
}

void check_inputs(const ElementKinematics& kin, const ElementProperties& props,
                  const ElementTerms& terms) {
  // String literals only: a passing check allocates nothing.
  require(std::isfinite(kin.l) && kin.l > 0.0, kWhere, "l", kin.l, "a finite value > 0 m");
  require_finite(kWhere, "l_dot", kin.l_dot);
  require_finite(kWhere, "l_ddot", kin.l_ddot);
  require_finite(kWhere, "d", kin.d);
  require_finite(kWhere, "d_dot", kin.d_dot);
  require_finite(kWhere, "d_ddot", kin.d_ddot);
  require_finite(kWhere, "L_ddot", kin.L_ddot);
  require(std::isfinite(props.rho_A) && props.rho_A > 0.0, kWhere, "rho_A", props.rho_A,
          "a finite value > 0 kg/m");
  require(std::isfinite(props.EI) && props.EI >= 0.0, kWhere, "EI", props.EI,
          "a finite value >= 0 N m^2");
  require(std::isfinite(terms.tip_mass) && terms.tip_mass >= 0.0, kWhere, "tip_mass",
          terms.tip_mass, "a finite value >= 0 kg");
}

}  // namespace

ShapeFunctions shape_functions(const double x, const double l) {
  require(std::isfinite(l) && l > 0.0, "shape_functions", "l", l, "a finite value > 0 m");
  require(std::isfinite(x) && x >= 0.0 && x <= l, "shape_functions", "x", x,
          "a finite value in [0, l] m");
  const double xi = x / l;
  const Cubics c = cubics(xi);
  const double il = 1.0 / l;
  const double il2 = il * il;
  ShapeFunctions s;
  s.N << c.p[0], l * c.p[1], c.p[2], l * c.p[3];
  s.N_x << c.p1[0] * il, c.p1[1], c.p1[2] * il, c.p1[3];
  s.N_xx << c.p2[0] * il2, c.p2[1] * il, c.p2[2] * il2, c.p2[3] * il;
  s.N_xxx << c.p3[0] * il2 * il, c.p3[1] * il2, c.p3[2] * il2 * il, c.p3[3] * il2;
  // ∂/∂l at fixed x, with ∂ξ/∂l = −ξ/l.
  s.N_l << -xi * c.p1[0] * il, c.p[1] - xi * c.p1[1], -xi * c.p1[2] * il, c.p[3] - xi * c.p1[3];
  s.N_xl << -(xi * c.p2[0] + c.p1[0]) * il2, -xi * c.p2[1] * il, -(xi * c.p2[2] + c.p1[2]) * il2,
      -xi * c.p2[3] * il;
  return s;
}

void element_matrices(const ElementKinematics& kin, const ElementProperties& props,
                      const ElementTerms& terms, ElementMatrices& out) {
  check_inputs(kin, props, terms);
  const double l = kin.l;
  const double ld = kin.l_dot;
  const double il = 1.0 / l;
  const double il2 = il * il;
  const double rA = props.rho_A;

  out.m.setZero();
  out.m_dot.setZero();
  out.k1.setZero();
  out.c2.setZero();
  out.c2_dot.setZero();

  // Inertia integrals: integrands of degree 6 in ξ → the 4-point rule is exact.
  for (std::size_t q = 0; q < 4; ++q) {
    const double xi = kRule4.xi[q];
    const Cubics c = cubics(xi);
    la::Vector4 n;     // N
    la::Vector4 n_x;   // ∂N/∂x
    la::Vector4 g;     // ∂N/∂l at fixed x (Ṅ = g l̇)
    la::Vector4 n_l;   // ∂N/∂l at fixed ξ
    la::Vector4 g_l;   // ∂g/∂l at fixed ξ
    la::Vector4 nx_l;  // ∂N_x/∂l at fixed ξ
    n << c.p[0], l * c.p[1], c.p[2], l * c.p[3];
    n_x << c.p1[0] * il, c.p1[1], c.p1[2] * il, c.p1[3];
    g << -xi * c.p1[0] * il, c.p[1] - xi * c.p1[1], -xi * c.p1[2] * il, c.p[3] - xi * c.p1[3];
    n_l << 0.0, c.p[1], 0.0, c.p[3];
    g_l << xi * c.p1[0] * il2, 0.0, xi * c.p1[2] * il2, 0.0;
    nx_l << -c.p1[0] * il2, 0.0, -c.p1[2] * il2, 0.0;

    const la::Vector4 u = ld * g + kin.d_dot * n_x;          // Ṅ + ḋN'
    const la::Vector4 v = kin.l_ddot * g + kin.d_ddot * n_x;  // ∂u/∂l̇·l̈ + ∂u/∂ḋ·d̈
    const double wl = rA * kRule4.w[q] * l;                   // ρA dx
    const double w = rA * kRule4.w[q];

    out.m.noalias() += wl * (n * n.transpose());
    out.k1.noalias() += wl * (u * u.transpose());
    out.c2.noalias() += wl * (n * u.transpose());
    // ṁ = l̇ ∂m/∂l,  ∂m/∂l = ρA ∫ (N Nᵀ + l (N_l Nᵀ + N N_lᵀ)) dξ
    const la::Vector4 a = 0.5 * n + l * n_l;
    out.m_dot.noalias() += (w * ld) * (a * n.transpose() + n * a.transpose());
    // ċ2 = ρA ∫ [N (l̇ u + l v + l l̇ (l̇ g_l + ḋ N_x,l))ᵀ + l l̇ N_l uᵀ] dξ
    const la::Vector4 r = ld * u + l * v + (l * ld) * (ld * g_l + kin.d_dot * nx_l);
    out.c2_dot.noalias() += w * (n * r.transpose() + (l * ld) * (n_l * u.transpose()));
  }

  // Bending stiffness: N''ᵀN'' of degree 2 in ξ → the 2-point rule is exact.
  out.k.setZero();
  if (props.EI > 0.0) {
    for (std::size_t q = 0; q < 2; ++q) {
      const Cubics c = cubics(kRule2.xi[q]);
      la::Vector4 n_xx;
      n_xx << c.p2[0] * il2, c.p2[1] * il, c.p2[2] * il2, c.p2[3] * il;
      out.k.noalias() += (props.EI * kRule2.w[q] * l) * (n_xx * n_xx.transpose());
    }
  }

  // Axial-load stiffness: (ρA (d − x) + m̂) N'ᵀN' of degree 5 in ξ → the 3-point rule is exact.
  out.k2.setZero();
  if (terms.axial_load) {
    for (std::size_t q = 0; q < 3; ++q) {
      const double xi = kRule3.xi[q];
      const Cubics c = cubics(xi);
      la::Vector4 n_x;
      n_x << c.p1[0] * il, c.p1[1], c.p1[2] * il, c.p1[3];
      const double force = kin.L_ddot * (rA * (kin.d - xi * l) + terms.tip_mass);
      out.k2.noalias() += (force * kRule3.w[q] * l) * (n_x * n_x.transpose());
    }
  }

  if (terms.tip_mass_at_right_node) {
    out.m(2, 2) += terms.tip_mass;  // (4.10): the thesis's m(3,3), the tip node's y
  }

  out.c_eq = out.m_dot + out.c2 - out.c2.transpose();
  out.k_eq = out.k + out.c2_dot - out.k1 - out.k2;
}

ElementMatrices element_matrices(const ElementKinematics& kin, const ElementProperties& props,
                                 const ElementTerms& terms) {
  ElementMatrices out;
  element_matrices(kin, props, terms, out);
  return out;
}

}  // namespace flexb::elem
