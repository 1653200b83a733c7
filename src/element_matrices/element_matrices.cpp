// Module: element matrices — implementation. See element_matrices.hpp for the definitions.
//
// Every integral is taken in the element's natural coordinate ξ = x/l ∈ [0, 1], dx = l dξ, with
// N(ξ; l) = [φ1(ξ), l φ2(ξ), φ3(ξ), l φ4(ξ)] (the Hermite cubics of (3.16)). The total time
// derivatives are derivatives of these ξ-integrals with respect to l, l̇, ḋ (chain rule), so the
// moving upper limit x = l needs no separate Leibniz term.
#include "element_matrices/element_matrices.hpp"

#include "contracts/contracts.hpp"

#include <cmath>
#include <utility>

namespace flexb::elem {

namespace {

constexpr const char* kWhere = "element_matrices";

/// Gauss–Legendre points on [0, 1] and their weights (an n-point rule integrates polynomials
/// of degree 2n − 1 exactly). Nodes ±1/√3; 0, ±√(3/5); ±√(3/7 ∓ 2/7·√(6/5)).
template <std::size_t N>
struct Rule {
  std::array<double, N> xi;
  std::array<double, N> w;
};

Rule<2> make_rule2() {
  const double a = 1.0 / std::sqrt(3.0);
  return {{0.5 * (1.0 - a), 0.5 * (1.0 + a)}, {0.5, 0.5}};
}

Rule<3> make_rule3() {
  const double a = std::sqrt(3.0 / 5.0);
  return {{0.5 * (1.0 - a), 0.5, 0.5 * (1.0 + a)}, {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0}};
}

Rule<4> make_rule4() {
  const double s = 2.0 / 7.0 * std::sqrt(6.0 / 5.0);
  const double a = std::sqrt(3.0 / 7.0 - s);  // inner nodes
  const double b = std::sqrt(3.0 / 7.0 + s);  // outer nodes
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0;
  const double wb = (18.0 - std::sqrt(30.0)) / 36.0;
  return {{0.5 * (1.0 - b), 0.5 * (1.0 - a), 0.5 * (1.0 + a), 0.5 * (1.0 + b)},
          {0.5 * wb, 0.5 * wa, 0.5 * wa, 0.5 * wb}};
}

// The rules are immutable values computed once (no mutable global state). Their sizes are the
// published kQuadratureSizes (a size that no rule above provides does not compile).
const Rule<kQuadratureSizes.stiffness> kStiffnessRule = make_rule2();
const Rule<kQuadratureSizes.axial_load> kAxialLoadRule = make_rule3();
const Rule<kQuadratureSizes.inertia> kInertiaRule = make_rule4();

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

/// The ξ-integrals (moments) of products of the Hermite cubics, by the rules above, once.
/// Every element matrix is a combination of them scaled by diagonal matrices of l: with
/// γ(ξ) = [−ξφ1′, φ2 − ξφ2′, −ξφ3′, φ4 − ξφ4′] (so ∂N/∂l at fixed x = Q γ),
/// the element's integrals are sums of  D₁ (∫ a bᵀ dξ) D₂  for a, b ∈ {φ, φ′, φ″, γ}.
struct Moments {
  la::Matrix4 p_p;   ///< ∫ φ φᵀ        (4 points)
  la::Matrix4 p_g;   ///< ∫ φ γᵀ        (4 points)
  la::Matrix4 p_1;   ///< ∫ φ φ′ᵀ       (4 points)
  la::Matrix4 g_g;   ///< ∫ γ γᵀ        (4 points)
  la::Matrix4 g_1;   ///< ∫ γ φ′ᵀ       (4 points)
  la::Matrix4 o_1;   ///< ∫ φ′ φ′ᵀ      (4 points)
  la::Matrix4 s_2;   ///< ∫ φ″ φ″ᵀ      (2 points)
  la::Matrix4 a_1;   ///< ∫ φ′ φ′ᵀ      (3 points)
  la::Matrix4 a_x1;  ///< ∫ ξ φ′ φ′ᵀ    (3 points)
};

la::Vector4 vec(const std::array<double, 4>& a) { return {a[0], a[1], a[2], a[3]}; }

Moments make_moments() {
  Moments mo{};
  for (la::Matrix4* a : {&mo.p_p, &mo.p_g, &mo.p_1, &mo.g_g, &mo.g_1, &mo.o_1, &mo.s_2,
                         &mo.a_1, &mo.a_x1}) {
    a->setZero();
  }
  for (std::size_t q = 0; q < kInertiaRule.xi.size(); ++q) {
    const double xi = kInertiaRule.xi[q];
    const double w = kInertiaRule.w[q];
    const Cubics c = cubics(xi);
    const la::Vector4 p = vec(c.p);
    const la::Vector4 p1 = vec(c.p1);
    const la::Vector4 g(-xi * c.p1[0], c.p[1] - xi * c.p1[1], -xi * c.p1[2],
                        c.p[3] - xi * c.p1[3]);
    mo.p_p += w * p * p.transpose();
    mo.p_g += w * p * g.transpose();
    mo.p_1 += w * p * p1.transpose();
    mo.g_g += w * g * g.transpose();
    mo.g_1 += w * g * p1.transpose();
    mo.o_1 += w * p1 * p1.transpose();
  }
  for (std::size_t q = 0; q < kStiffnessRule.xi.size(); ++q) {
    const la::Vector4 p2 = vec(cubics(kStiffnessRule.xi[q]).p2);
    mo.s_2 += kStiffnessRule.w[q] * p2 * p2.transpose();
  }
  for (std::size_t q = 0; q < kAxialLoadRule.xi.size(); ++q) {
    const double xi = kAxialLoadRule.xi[q];
    const la::Vector4 p1 = vec(cubics(xi).p1);
    mo.a_1 += kAxialLoadRule.w[q] * p1 * p1.transpose();
    mo.a_x1 += (kAxialLoadRule.w[q] * xi) * p1 * p1.transpose();
  }
  return mo;
}

// Immutable, computed once from the rules (speed, NFR-ASSY-1: an element costs a few dozen
// 4×4 scalings instead of the quadrature).
const Moments kMoments = make_moments();

/// The combined moments of step_matrices: with T_ij = s_i + s_j (s = [0, 1, 0, 1], the power of
/// l in P), ṁ = ρA l̇ B∘((1 + T)∘A_pp), c2 − c2ᵀ = ρA B∘(l̇ (A_pg − A_pgᵀ) + ḋ (A_p1 − A_p1ᵀ)),
/// ċ2 = ρA B∘((l̇²/l) T∘A_pg + (l̇ḋ/l) T∘A_p1 + l̈ A_pg + d̈ A_p1), k1 = (ρA/l) B∘(l̇² A_gg +
/// l̇ḋ (A_g1 + A_g1ᵀ) + ḋ² A_o1), B_ij = l^(T_ij) (from the diagonal scalings P, Q = P/l,
/// P_l of element_matrices).
struct StepMoments {
  la::Matrix4 c_ld;   ///< (1 + T)∘A_pp + A_pg − A_pgᵀ: c_eq's coefficient of ρA l̇
  la::Matrix4 c_dd;   ///< A_p1 − A_p1ᵀ: c_eq's coefficient of ρA ḋ
  la::Matrix4 k_ld2;  ///< T∘A_pg − A_gg: k_eq's coefficient of ρA l̇²/l
  la::Matrix4 k_ldd;  ///< T∘A_p1 − (A_g1 + A_g1ᵀ): k_eq's coefficient of ρA l̇ḋ/l
};

StepMoments make_step_moments(const Moments& mo) {
  la::Matrix4 t;
  const std::array<double, 4> s{0.0, 1.0, 0.0, 1.0};
  for (la::Index i = 0; i < 4; ++i) {
    for (la::Index j = 0; j < 4; ++j) {
      t(i, j) = s[static_cast<std::size_t>(i)] + s[static_cast<std::size_t>(j)];
    }
  }
  const la::Matrix4 one_t = t + la::Matrix4::Ones();
  return {one_t.cwiseProduct(mo.p_p) + mo.p_g - mo.p_g.transpose(),
          mo.p_1 - mo.p_1.transpose(), t.cwiseProduct(mo.p_g) - mo.g_g,
          t.cwiseProduct(mo.p_1) - (mo.g_1 + mo.g_1.transpose())};
}

const StepMoments kStepMoments = make_step_moments(kMoments);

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
  const Moments& mo = kMoments;
  const double l = kin.l;
  const double ld = kin.l_dot;
  const double il = 1.0 / l;
  const double rA = props.rho_A;
  // n = P φ, ∂N/∂x = Q φ′, g = Q γ, ∂N/∂l|ξ = P_l φ, with P = diag(1, l, 1, l), Q = P/l,
  // P_l = dP/dl = diag(0, 1, 0, 1) (see Moments); u = Ṅ + ḋN′ = Q (l̇ γ + ḋ φ′).
  const la::Vector4 P(1.0, l, 1.0, l);
  const la::Vector4 Q(il, 1.0, il, 1.0);
  const la::Vector4 Pl(0.0, 1.0, 0.0, 1.0);
  const auto dP = P.asDiagonal();
  const auto dQ = Q.asDiagonal();
  const auto dPl = Pl.asDiagonal();
  const la::Matrix4 pu = ld * mo.p_g + kin.d_dot * mo.p_1;           // ∫ φ ũᵀ dξ
  const la::Matrix4 pv = kin.l_ddot * mo.p_g + kin.d_ddot * mo.p_1;  // ∫ φ ṽᵀ dξ
  const la::Matrix4 g1 = mo.g_1 + mo.g_1.transpose();

  out.m.noalias() = (rA * l) * (dP * mo.p_p * dP);
  // ṁ = l̇ ∂m/∂l = ρA l̇ (R A_pp P + P A_pp R), R = ½P + l P_l (from a = ½N + l ∂N/∂l).
  const la::Vector4 R(0.5, 1.5 * l, 0.5, 1.5 * l);
  const la::Matrix4 rp = R.asDiagonal() * mo.p_p * dP;
  out.m_dot.noalias() = (rA * ld) * (rp + rp.transpose());
  out.k1.noalias() =
      (rA * l) * (dQ * (ld * ld * mo.g_g + ld * kin.d_dot * g1 + kin.d_dot * kin.d_dot * mo.o_1) *
                  dQ);
  out.c2.noalias() = (rA * l) * (dP * pu * dQ);
  // ċ2 = ρA ∫ [N rᵀ + l l̇ N_l uᵀ] dξ with r = l̇ P_l ũ + l Q ṽ (since l̇(Q + l dQ/dl) = l̇ P_l).
  out.c2_dot.noalias() = rA * (ld * (dP * pu * dPl) + l * (dP * pv * dQ) + (l * ld) * (dPl * pu * dQ));

  // Bending stiffness: N'' = (Q/l) φ'' → k = EI/l Q A₂₂ Q (2-point rule, exact).
  out.k.setZero();
  if (props.EI > 0.0) {
    out.k.noalias() = (props.EI * il) * (dQ * mo.s_2 * dQ);
  }
  // Axial-load stiffness: (ρA (d − ξl) + m̂) N'ᵀN' (3-point rule, exact).
  out.k2.setZero();
  if (terms.axial_load) {
    const double a0 = kin.L_ddot * l * (rA * kin.d + terms.tip_mass);
    const double a1 = kin.L_ddot * l * rA * l;
    out.k2.noalias() = dQ * (a0 * mo.a_1 - a1 * mo.a_x1) * dQ;
  }

  if (terms.tip_mass_at_right_node) {
    out.m(2, 2) += terms.tip_mass;  // (4.10): the thesis's m(3,3), the tip node's y
  }
  if (terms.tip_mass_at_left_node) {
    out.m(0, 0) += terms.tip_mass;  // the same point mass at a left free end (Sec. 4.3)
  }

  out.c_eq = out.m_dot + out.c2 - out.c2.transpose();
  out.k_eq = out.k + out.c2_dot - out.k1 - out.k2;
}

void step_matrices(const ElementKinematics& kin, const ElementProperties& props,
                   const ElementTerms& terms, const double alpha, const double beta,
                   StepMatrices& out) {
  check_inputs(kin, props, terms);
  const Moments& mo = kMoments;
  const StepMoments& sm = kStepMoments;
  const double l = kin.l;
  const double il = 1.0 / l;
  const double rA = props.rho_A;
  const la::Vector4 P(1.0, l, 1.0, l);
  const auto dP = P.asDiagonal();
  out.m.noalias() = (rA * l) * (dP * mo.p_p * dP);  // element_matrices' expression
  if (terms.tip_mass_at_right_node) {
    out.m(2, 2) += terms.tip_mass;  // (4.10)
  }
  if (terms.tip_mass_at_left_node) {
    out.m(0, 0) += terms.tip_mass;
  }
  const la::Matrix4 B = P * P.transpose();  // l^(s_i + s_j)
  const double ld = kin.l_dot;
  const double dd = kin.d_dot;
  out.c = B.cwiseProduct((rA * ld) * sm.c_ld + (rA * dd) * sm.c_dd);
  const double ei = props.EI * il * il * il;
  la::Matrix4 inner = ei * mo.s_2 + (rA * ld * ld * il) * sm.k_ld2 +
                      (rA * ld * dd * il) * sm.k_ldd - (rA * dd * dd * il) * mo.o_1;
  if (kin.l_ddot != 0.0 || kin.d_ddot != 0.0) {  // ċ2's part in l̈, d̈ (zero otherwise)
    inner += (rA * kin.l_ddot) * mo.p_g + (rA * kin.d_ddot) * mo.p_1;
  }
  if (terms.axial_load) {  // k2 = Q (a0 A_1 − a1 A_x1) Q, Q_i Q_j = B_ij / l²
    const double a0 = kin.L_ddot * l * (rA * kin.d + terms.tip_mass);
    const double a1 = kin.L_ddot * l * rA * l;
    inner -= (il * il) * (a0 * mo.a_1 - a1 * mo.a_x1);
  }
  out.k_eq = B.cwiseProduct(inner);
  if (alpha != 0.0 || beta != 0.0) {
    out.c += alpha * out.m + (beta * ei) * B.cwiseProduct(mo.s_2);
  }
}

namespace {

/// Adds the loads of one point of weight W (rate W_rate) at X = P (rate Ṗ at fixed ξ), with the
/// shape vector n, its rate n_rate at fixed ξ and the convective rate b = Ṅ + ḋN'.
void add_rotation_loads(const PlanarRotation& rot, const double W, const double W_rate,
                        const double P, const double P_rate, const la::Vector4& n,
                        const la::Vector4& n_rate, const la::Vector4& b,
                        PlanarRotationTerms& out) {
  const double f = P * rot.omega;                                   // f_y = Pω_z
  const double f_rate = P_rate * rot.omega + P * rot.omega_dot;
  out.r1.noalias() += W * (f * b - rot.axial_speed * rot.omega * n);
  out.r2.noalias() += (W * f) * n;
  out.r2_dot.noalias() += (W_rate * f + W * f_rate) * n + (W * f) * n_rate;
}

}  // namespace

void planar_rotation_terms(const ElementKinematics& kin, const ElementProperties& props,
                           const ElementTerms& terms, const PlanarRotation& rot,
                           const la::Matrix4& m, PlanarRotationTerms& out) {
  check_inputs(kin, props, terms);
  for (const auto& [name, v] :
       {std::pair{"omega", rot.omega}, std::pair{"omega_dot", rot.omega_dot},
        std::pair{"X0", rot.X0}, std::pair{"X0_dot", rot.X0_dot},
        std::pair{"axial_speed", rot.axial_speed}}) {
    require_finite(kWhere, name, v);
  }
  const double l = kin.l;
  const double il = 1.0 / l;
  const double w2 = rot.omega * rot.omega;
  const double x_tip = rot.X0 + kin.d;  // X_t
  out.k3 = w2 * m;
  out.k5.setZero();
  out.r1.setZero();
  out.r2.setZero();
  out.r2_dot.setZero();
  // Integrands of degree ≤ 6 in ξ (the tension is quadratic, N'ᵀN' quartic; the loads are
  // cubic times linear) → the 4-point rule is exact.
  for (std::size_t q = 0; q < kInertiaRule.xi.size(); ++q) {
    const double xi = kInertiaRule.xi[q];
    const ShapeFunctions sf = shape_functions(xi * l, l);
    // dN/dt at fixed ξ = l̇ ∂N/∂l|ξ: only the slope entries l φ2, l φ4 depend on l there.
    const la::Vector4 n_rate(0.0, kin.l_dot * sf.N(1) * il, 0.0, kin.l_dot * sf.N(3) * il);
    const double P = rot.X0 + xi * l;
    const double tension =
        w2 * (terms.tip_mass * x_tip + 0.5 * props.rho_A * (x_tip - P) * (x_tip + P));
    out.k5.noalias() += (tension * kInertiaRule.w[q] * l) * (sf.N_x * sf.N_x.transpose());
    const double W = props.rho_A * kInertiaRule.w[q];
    add_rotation_loads(rot, W * l, W * kin.l_dot, P, rot.X0_dot + xi * kin.l_dot, sf.N, n_rate,
                       kin.l_dot * sf.N_l + kin.d_dot * sf.N_x, out);
  }
  if (terms.tip_mass_at_right_node && terms.tip_mass > 0.0) {  // the point mass at x = l
    const ShapeFunctions s = shape_functions(l, l);  // N(l) = [0, 0, 1, 0] for every l
    add_rotation_loads(rot, terms.tip_mass, 0.0, rot.X0 + l, rot.X0_dot + kin.l_dot, s.N,
                       la::Vector4::Zero(), kin.l_dot * s.N_l + kin.d_dot * s.N_x, out);
  }
  out.r_eq = out.r1 - out.r2_dot;
}

ElementMatrices element_matrices(const ElementKinematics& kin, const ElementProperties& props,
                                 const ElementTerms& terms) {
  ElementMatrices out;
  element_matrices(kin, props, terms, out);
  return out;
}

}  // namespace flexb::elem
