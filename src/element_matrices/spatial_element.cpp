// Module: element matrices — the spatial element (Ch. 6). See spatial_element.hpp for the
// definitions and the derivation.
//
// Every integral is taken in ξ = x/l ∈ [0, 1] (dx = l dξ) by the 4-point Gauss–Legendre rule,
// exact for polynomials of degree ≤ 7 in ξ: the integrands are products of two cubics (degree 6;
// m, k1, c2, k3, c3, k6, k7, k8 and their rates), a cubic times a linear factor (r1, r2: 4),
// a quadratic force times N'ᵀN' (k2, k4, k5: ≤ 6) and N''ᵀN'' (k: 2). A time derivative of an
// integral is the integral of the rate at fixed ξ plus l̇/l times the integral (the weight l dξ
// moves), so the moving upper limit needs no separate Leibniz term. The tip mass is the same
// integrand at ξ = 1 with the weight m̂ (whose rate is zero).
#include "element_matrices/spatial_element.hpp"

#include "contracts/contracts.hpp"
#include "element_matrices/element_matrices.hpp"

#include <cmath>

namespace flexb::elem {

namespace {

constexpr const char* kSpatialWhere = "spatial_element";

struct GaussPoint {
  double xi;  ///< node on [0, 1]
  double w;   ///< weight (they sum to 1)
};

/// The 4-point Gauss–Legendre rule mapped to [0, 1]: nodes (1 ± √(3/7 ∓ (2/7)√(6/5)))/2,
/// weights (18 ± √30)/72.
std::array<GaussPoint, 4> gauss_legendre_4() {
  const double inner = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double outer = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double w_inner = (18.0 + std::sqrt(30.0)) / 72.0;
  const double w_outer = (18.0 - std::sqrt(30.0)) / 72.0;
  return {GaussPoint{0.5 - 0.5 * outer, w_outer}, GaussPoint{0.5 - 0.5 * inner, w_inner},
          GaussPoint{0.5 + 0.5 * inner, w_inner}, GaussPoint{0.5 + 0.5 * outer, w_outer}};
}

const std::array<GaussPoint, 4> kGauss = gauss_legendre_4();  // immutable after start-up

/// One bending plane's row vectors at a point (4 entries: the plane's DOFs in the order
/// [w1, s1, w2, s2]; for the z plane the slope entries carry the sign of (6.3)).
struct Plane {
  la::Vector4 N;       ///< N
  la::Vector4 N_x;     ///< N'
  la::Vector4 N_xx;    ///< N''
  la::Vector4 N_dot;   ///< Ṅ = ∂N/∂l·l̇ at fixed x (3.18)
  la::Vector4 B;       ///< Ṅ + ḋN' (the convective rate)
  la::Vector4 N_rate;  ///< dN/dt at fixed ξ
  la::Vector4 B_rate;  ///< dB/dt at fixed ξ
};

Plane plane_at(const ShapeFunctions& s, const SpatialKinematics& kin, const int plane) {
  const double il = 1.0 / kin.l;
  // Derivatives with respect to l at fixed ξ of N = [φ1, lφ2, φ3, lφ4], of N' and of
  // g = ∂N/∂l|x = [−ξφ1'/l, φ2 − ξφ2', −ξφ3'/l, φ4 − ξφ4'].
  la::Vector4 n_l;
  la::Vector4 nx_l;
  la::Vector4 g_l;
  n_l << 0.0, s.N(1) * il, 0.0, s.N(3) * il;
  nx_l << -s.N_x(0) * il, 0.0, -s.N_x(2) * il, 0.0;
  g_l << -s.N_l(0) * il, 0.0, -s.N_l(2) * il, 0.0;
  Plane p{s.N,
          s.N_x,
          s.N_xx,
          kin.l_dot * s.N_l,
          kin.l_dot * s.N_l + kin.d_dot * s.N_x,
          kin.l_dot * n_l,
          kin.l_ddot * s.N_l + kin.d_ddot * s.N_x + kin.l_dot * (kin.l_dot * g_l + kin.d_dot * nx_l)};
  if (plane == 1) {  // N_z = [φ1, −lφ2, φ3, −lφ4] (6.3)
    const la::Vector4 sign(1.0, -1.0, 1.0, -1.0);
    for (la::Vector4* v : {&p.N, &p.N_x, &p.N_xx, &p.N_dot, &p.B, &p.N_rate, &p.B_rate}) {
      *v = v->cwiseProduct(sign);
    }
  }
  return p;
}

/// The 4×4 blocks of an 8×8 element matrix by plane: yy, zz, and the couplings yz (rows y,
/// columns z) and zy.
struct Blocks {
  la::Matrix4 yy = la::Matrix4::Zero();
  la::Matrix4 zz = la::Matrix4::Zero();
  la::Matrix4 yz = la::Matrix4::Zero();
  la::Matrix4 zy = la::Matrix4::Zero();
};

/// Sums over the points, by plane (no heap allocation).
struct Accumulator {
  Blocks m, m_dot, k1, c2, c2_dot, k3, c3, c3_dot, k6, k7, k8, k, k2, k4, k5;
  std::array<la::Vector4, 2> r1{la::Vector4::Zero(), la::Vector4::Zero()};
  std::array<la::Vector4, 2> r2{la::Vector4::Zero(), la::Vector4::Zero()};
  std::array<la::Vector4, 2> r2_dot{la::Vector4::Zero(), la::Vector4::Zero()};
};

/// The motion coefficients of the loads at a point with X coordinate P and rate Ṗ (fixed ξ).
struct LoadCoefficients {
  double f_y, f_z;            ///< V_y + Pω_z, V_z − Pω_y
  double f_y_rate, f_z_rate;  ///< their rates
  double h_y, h_z;            ///< ω_x f_z − aω_z, aω_y − ω_x f_y
};

LoadCoefficients load_coefficients(const RigidBodyMotion& mo, const double axial_speed,
                                   const double P, const double P_rate) {
  const auto& w = mo.omega;
  const auto& wd = mo.omega_dot;
  const double a = axial_speed + mo.V[0];
  LoadCoefficients c{};
  c.f_y = mo.V[1] + P * w[2];
  c.f_z = mo.V[2] - P * w[1];
  c.f_y_rate = mo.V_dot[1] + P_rate * w[2] + P * wd[2];
  c.f_z_rate = mo.V_dot[2] - P_rate * w[1] - P * wd[1];
  c.h_y = w[0] * c.f_z - a * w[2];
  c.h_z = a * w[1] - w[0] * c.f_y;
  return c;
}

/// W a bᵀ + W_rate-free helpers: the outer product a bᵀ.
la::Matrix4 outer(const la::Vector4& a, const la::Vector4& b) { return a * b.transpose(); }

/// Adds the plane-diagonal kinetic-energy terms of one plane at one point.
void add_plane_kinetic(const Plane& p, const double W, const double W_rate, la::Matrix4& m,
                       la::Matrix4& m_dot, la::Matrix4& k1, la::Matrix4& c2, la::Matrix4& c2_dot) {
  const la::Matrix4 nn = outer(p.N, p.N);
  const la::Matrix4 nb = outer(p.N, p.B);
  const la::Matrix4 rn = outer(p.N_rate, p.N);
  m.noalias() += W * nn;
  m_dot.noalias() += W_rate * nn + W * (rn + rn.transpose());
  k1.noalias() += W * outer(p.B, p.B);
  c2.noalias() += W * nb;
  c2_dot.noalias() += W_rate * nb + W * (outer(p.N_rate, p.B) + outer(p.N, p.B_rate));
}

/// Adds the kinetic-energy terms of one point: weight W (ρA w l for a Gauss point, m̂ for the tip
/// mass) with rate W_rate.
void add_kinetic(const Plane& y, const Plane& z, const double W, const double W_rate,
                 const RigidBodyMotion& mo, const SpatialKinematics& kin, const bool rotation,
                 Accumulator& acc) {
  add_plane_kinetic(y, W, W_rate, acc.m.yy, acc.m_dot.yy, acc.k1.yy, acc.c2.yy, acc.c2_dot.yy);
  add_plane_kinetic(z, W, W_rate, acc.m.zz, acc.m_dot.zz, acc.k1.zz, acc.c2.zz, acc.c2_dot.zz);
  if (!rotation) {
    return;
  }
  const auto& w = mo.omega;
  acc.k3.yy.noalias() += (W * (w[0] * w[0] + w[2] * w[2])) * outer(y.N, y.N);
  acc.k3.zz.noalias() += (W * (w[0] * w[0] + w[1] * w[1])) * outer(z.N, z.N);
  // c3 = 2ω_x W (N_z N_yᵀ − N_y N_zᵀ): the zy block is g, the yz block −gᵀ.
  const la::Matrix4 g = outer(z.N, y.N);
  const la::Matrix4 g_rate = outer(z.N_rate, y.N) + outer(z.N, y.N_rate);
  const double c = 2.0 * w[0] * W;
  const double c_rate = 2.0 * (mo.omega_dot[0] * W + w[0] * W_rate);
  acc.c3.zy.noalias() += c * g;
  acc.c3.yz.noalias() -= c * g.transpose();
  acc.c3_dot.zy.noalias() += c_rate * g + c * g_rate;
  acc.c3_dot.yz.noalias() -= c_rate * g.transpose() + c * g_rate.transpose();
  acc.k6.zy.noalias() += (c * kin.d_dot) * outer(z.N_x, y.N);
  acc.k6.yz.noalias() -= (c * kin.d_dot) * outer(y.N_x, z.N);
  acc.k7.zy.noalias() += c * outer(z.N_dot, y.N);
  acc.k7.yz.noalias() -= c * outer(y.N_dot, z.N);
  acc.k8.yz.noalias() += (2.0 * w[1] * w[2] * W) * outer(y.N, z.N);
}

/// Adds the load vectors r1, r2, ṙ2 of one point at X = P (rate Ṗ at fixed ξ).
void add_loads(const Plane& y, const Plane& z, const double W, const double W_rate, const double P,
               const double P_rate, const RigidBodyMotion& mo, const SpatialKinematics& kin,
               Accumulator& acc) {
  const LoadCoefficients c = load_coefficients(mo, kin.axial_speed, P, P_rate);
  acc.r1[0].noalias() += W * (c.f_y * y.B + c.h_y * y.N);
  acc.r1[1].noalias() += W * (c.f_z * z.B + c.h_z * z.N);
  acc.r2[0].noalias() += (W * c.f_y) * y.N;
  acc.r2[1].noalias() += (W * c.f_z) * z.N;
  acc.r2_dot[0].noalias() += (W_rate * c.f_y + W * c.f_y_rate) * y.N + (W * c.f_y) * y.N_rate;
  acc.r2_dot[1].noalias() += (W_rate * c.f_z + W * c.f_z_rate) * z.N + (W * c.f_z) * z.N_rate;
}

/// Adds the strain-energy and axial-load terms of one Gauss point (weight w l).
void add_stiffness(const Plane& y, const Plane& z, const double wl, const double x,
                   const SpatialKinematics& kin, const SpatialProperties& props,
                   const RigidBodyMotion& mo, const SpatialTerms& terms, const bool rotation,
                   Accumulator& acc) {
  acc.k.yy.noalias() += (wl * props.EI_z) * outer(y.N_xx, y.N_xx);
  acc.k.zz.noalias() += (wl * props.EI_y) * outer(z.N_xx, z.N_xx);
  const la::Matrix4 gy = outer(y.N_x, y.N_x);
  const la::Matrix4 gz = outer(z.N_x, z.N_x);
  const double outboard_mass = props.rho_A * (kin.d - x) + terms.tip_mass;  // beyond x, kg
  const auto add = [&](Blocks& b, const double f) {
    b.yy.noalias() += f * gy;
    b.zz.noalias() += f * gz;
  };
  if (terms.axial_load) {
    add(acc.k2, wl * kin.L_ddot * outboard_mass);
  }
  if (mo.a_x != 0.0) {
    add(acc.k4, wl * mo.a_x * outboard_mass);
  }
  if (rotation) {
    const double spin2 = mo.omega[1] * mo.omega[1] + mo.omega[2] * mo.omega[2];
    const double x_tip = kin.X0 + kin.d;
    const double P = kin.X0 + x;
    add(acc.k5, wl * spin2 *
                    (terms.tip_mass * x_tip + 0.5 * props.rho_A * (x_tip - P) * (x_tip + P)));
  }
}

/// The 8×8 matrix of (6.6) from its plane blocks.
void scatter(const Blocks& b, la::Matrix8& out) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      out(spatial_dof(0, i), spatial_dof(0, j)) = b.yy(i, j);
      out(spatial_dof(1, i), spatial_dof(1, j)) = b.zz(i, j);
      out(spatial_dof(0, i), spatial_dof(1, j)) = b.yz(i, j);
      out(spatial_dof(1, i), spatial_dof(0, j)) = b.zy(i, j);
    }
  }
}

void scatter(const std::array<la::Vector4, 2>& v, la::Vector8& out) {
  for (int j = 0; j < 4; ++j) {
    out(spatial_dof(0, j)) = v[0](j);
    out(spatial_dof(1, j)) = v[1](j);
  }
}

void scatter_all(const Accumulator& acc, SpatialMatrices& out) {
  const std::array<std::pair<const Blocks*, la::Matrix8*>, 15> pairs{
      {{&acc.m, &out.m},
       {&acc.m_dot, &out.m_dot},
       {&acc.k1, &out.k1},
       {&acc.c2, &out.c2},
       {&acc.c2_dot, &out.c2_dot},
       {&acc.k3, &out.k3},
       {&acc.c3, &out.c3},
       {&acc.c3_dot, &out.c3_dot},
       {&acc.k6, &out.k6},
       {&acc.k7, &out.k7},
       {&acc.k8, &out.k8},
       {&acc.k, &out.k},
       {&acc.k2, &out.k2},
       {&acc.k4, &out.k4},
       {&acc.k5, &out.k5}}};
  for (const auto& [b, m] : pairs) {
    scatter(*b, *m);
  }
  scatter(acc.r1, out.r1);
  scatter(acc.r2, out.r2);
  scatter(acc.r2_dot, out.r2_dot);
}

bool any_nonzero(const std::array<double, 3>& v) {
  return v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0;
}

void require_finite3(const std::string_view argument, const std::array<double, 3>& v) {
  for (const double c : v) {
    require_finite(kSpatialWhere, argument, c);
  }
}

void check_inputs(const SpatialKinematics& kin, const SpatialProperties& props,
                  const RigidBodyMotion& mo, const SpatialTerms& terms) {
  require(std::isfinite(kin.l) && kin.l > 0.0, kSpatialWhere, "l", kin.l, "a finite value > 0 m");
  for (const auto& [name, v] : {std::pair{"l_dot", kin.l_dot}, std::pair{"l_ddot", kin.l_ddot},
                                std::pair{"d", kin.d}, std::pair{"d_dot", kin.d_dot},
                                std::pair{"d_ddot", kin.d_ddot}, std::pair{"X0", kin.X0},
                                std::pair{"X0_dot", kin.X0_dot},
                                std::pair{"axial_speed", kin.axial_speed},
                                std::pair{"L_ddot", kin.L_ddot}, std::pair{"a_x", mo.a_x}}) {
    require_finite(kSpatialWhere, name, v);
  }
  require(std::isfinite(props.rho_A) && props.rho_A > 0.0, kSpatialWhere, "rho_A", props.rho_A,
          "a finite value > 0 kg/m");
  require(std::isfinite(props.EI_y) && props.EI_y >= 0.0, kSpatialWhere, "EI_y", props.EI_y,
          "a finite value >= 0 N m^2");
  require(std::isfinite(props.EI_z) && props.EI_z >= 0.0, kSpatialWhere, "EI_z", props.EI_z,
          "a finite value >= 0 N m^2");
  require(std::isfinite(terms.tip_mass) && terms.tip_mass >= 0.0, kSpatialWhere, "tip_mass",
          terms.tip_mass, "a finite value >= 0 kg");
  require_finite3("omega", mo.omega);
  require_finite3("omega_dot", mo.omega_dot);
  require_finite3("V", mo.V);
  require_finite3("V_dot", mo.V_dot);
}

la::Matrix8 sym(const la::Matrix8& a) { return 0.5 * (a + a.transpose()); }

// --- The step subset (spatial_step_matrices) ---
// With N_z = S N_y, S = diag(1, −1, 1, −1) (6.3), every z-plane vector is S times the y plane's
// with the same scalars, so a zz block is S A S, a zy block S A and a yz block A S of a y-plane
// moment A. From the definitions in spatial_element.hpp (c = 2ω_x W, B = Ṅ + ḋN'):
//   c3.zy = 2ω_x S m_yy,  ½ċ3.zy = S (ω̇_x m_yy + ω_x ṁ_yy),  k6 + k7: zy = c B_z N_yᵀ,
//   −sym(k6 + k7).zy = ω_x S (c2 − c2ᵀ)_yy,  sym(k8).zy = ω_y ω_z S m_yy,
// each yz block minus (c3, ċ3) or plus (the symmetric parts) the transpose; k3, k5 and the
// strain energy are plane-diagonal with the plane's own coefficient.

/// The cubics of (3.16) in ξ at the step's points (shape_functions at l = 1: N = φ, N' = φ',
/// N'' = φ'', ∂N/∂l = γ): column q of each matrix at Gauss point q, and the tip ξ = 1.
struct StepCubics {
  la::Matrix4 phi, phi_x, phi_xx, gamma;  ///< at the four Gauss points (columns)
  la::Vector4 xi, w;                      ///< the Gauss nodes and weights
  la::Vector4 tip_phi, tip_phi_x, tip_phi_xx, tip_gamma;  ///< at ξ = 1
};

StepCubics step_cubics() {
  StepCubics c;
  for (std::size_t q = 0; q < 4; ++q) {
    const ShapeFunctions s = shape_functions(kGauss[q].xi, 1.0);
    const auto j = static_cast<la::Index>(q);
    c.phi.col(j) = s.N;
    c.phi_x.col(j) = s.N_x;
    c.phi_xx.col(j) = s.N_xx;
    c.gamma.col(j) = s.N_l;
    c.xi(j) = kGauss[q].xi;
    c.w(j) = kGauss[q].w;
  }
  const ShapeFunctions t = shape_functions(1.0, 1.0);
  c.tip_phi = t.N;
  c.tip_phi_x = t.N_x;
  c.tip_phi_xx = t.N_xx;
  c.tip_gamma = t.N_l;
  return c;
}

const StepCubics kStepCubics = step_cubics();  // immutable after start-up

/// The y plane's vectors N, N', N'', B = Ṅ + ḋN', Ṅ|ξ, Ḃ|ξ (as plane_at gives them), at the
/// four Gauss points (column q each) or, with 4 × 1 inputs, at one point. With P = diag(1, l, 1,
/// l), Q = P/l, E = diag(1, 0, 1, 0): N = Pφ, N' = Qφ', N'' = Qφ''/l, ∂N/∂l|x = Qγ,
/// Ṅ|ξ = l̇ (I − E) φ, Ḃ|ξ = l̈ Qγ + d̈ N' − (l̇/l) E B.
template <class M>
struct StepVectors {
  M N, N_x, N_xx, B, N_rate, B_rate;
};

template <class M>
StepVectors<M> step_vectors(const M& phi, const M& phi_x, const M& phi_xx, const M& gamma,
                            const SpatialKinematics& kin) {
  const double l = kin.l;
  const double il = 1.0 / l;
  const la::Vector4 p(1.0, l, 1.0, l);
  const la::Vector4 q(il, 1.0, il, 1.0);
  const la::Vector4 odd(0.0, 1.0, 0.0, 1.0);
  const la::Vector4 even(1.0, 0.0, 1.0, 0.0);
  StepVectors<M> v;
  v.N = p.asDiagonal() * phi;
  v.N_x = q.asDiagonal() * phi_x;
  v.N_xx = (il * q).asDiagonal() * phi_xx;
  const M N_l = q.asDiagonal() * gamma;
  v.B = kin.l_dot * N_l + kin.d_dot * v.N_x;
  v.N_rate = kin.l_dot * (odd.asDiagonal() * phi);
  v.B_rate = kin.l_ddot * N_l + kin.d_ddot * v.N_x - (kin.l_dot * il) * (even.asDiagonal() * v.B);
  return v;
}

/// The y-plane moments of one element (the z plane's follow with S).
struct SpatialStepMoments {
  la::Matrix4 nn;    ///< Σ W NNᵀ = m_yy
  la::Matrix4 e;     ///< Σ (½Ẇ N + W Ṅ|ξ) Nᵀ: ṁ_yy = e + eᵀ
  la::Matrix4 c2;    ///< Σ W NBᵀ = c2_yy
  la::Matrix4 c2k1;  ///< Σ N(Ẇ B + W Ḃ|ξ)ᵀ + W(Ṅ|ξ − B)Bᵀ = (ċ2 − k1)_yy
  la::Matrix4 kxx;   ///< Σ w l N''N''ᵀ (k_yy / EI_z)
  la::Matrix4 g;     ///< Σ F N'N'ᵀ = (k2 + k4 − k5)_yy
  std::array<la::Vector4, 2> r;  ///< r_eq by plane, the z plane's times S
};

/// The coefficient F of N'N'ᵀ in k2 + k4 − k5 at a Gauss point (weight w l, x from the left
/// node).
double axial_coefficient(const double wl, const double x, const SpatialKinematics& kin,
                         const SpatialProperties& props, const RigidBodyMotion& mo,
                         const SpatialTerms& terms, const bool rotation) {
  const double outboard_mass = props.rho_A * (kin.d - x) + terms.tip_mass;  // beyond x, kg
  double F = 0.0;
  if (terms.axial_load) {
    F += wl * kin.L_ddot * outboard_mass;
  }
  if (mo.a_x != 0.0) {
    F += wl * mo.a_x * outboard_mass;
  }
  if (rotation) {
    const double spin2 = mo.omega[1] * mo.omega[1] + mo.omega[2] * mo.omega[2];
    const double x_tip = kin.X0 + kin.d;
    const double P = kin.X0 + x;
    F -= wl * spin2 * (terms.tip_mass * x_tip + 0.5 * props.rho_A * (x_tip - P) * (x_tip + P));
  }
  return F;
}

/// The coefficients of r1 − ṙ2 at one point, per plane: W f (B − Ṅ|ξ) + (W h − Ẇ f − W ḟ) N,
/// for the weight W, its rate Ẇ and the point's X coordinate P and rate Ṗ.
struct LoadWeights {
  double wf_y, wf_z;  ///< W f of each plane (times B − Ṅ|ξ)
  double n_y, n_z;    ///< W h − Ẇ f − W ḟ of each plane (times N)
};

LoadWeights load_weights(const double W, const double W_rate, const double P, const double P_rate,
                         const RigidBodyMotion& mo, const double axial_speed) {
  const LoadCoefficients c = load_coefficients(mo, axial_speed, P, P_rate);
  return {W * c.f_y, W * c.f_z, W * c.h_y - W_rate * c.f_y - W * c.f_y_rate,
          W * c.h_z - W_rate * c.f_z - W * c.f_z_rate};
}

/// The moments of the four Gauss points (a product over the points each: Σ_q a_q W_q b_qᵀ =
/// A diag(W) Bᵀ).
void gauss_moments(const SpatialKinematics& kin, const SpatialProperties& props,
                   const RigidBodyMotion& mo, const SpatialTerms& terms, const bool rotation,
                   const bool loads, SpatialStepMoments& a) {
  const StepCubics& c = kStepCubics;
  const double l = kin.l;
  const StepVectors<la::Matrix4> v = step_vectors(c.phi, c.phi_x, c.phi_xx, c.gamma, kin);
  const la::Vector4 W = (props.rho_A * l) * c.w;
  const la::Vector4 W_rate = (props.rho_A * kin.l_dot) * c.w;
  const la::Matrix4 nW = v.N * W.asDiagonal();
  a.nn.noalias() = nW * v.N.transpose();
  a.e.noalias() = (0.5 * v.N * W_rate.asDiagonal() + v.N_rate * W.asDiagonal()) * v.N.transpose();
  a.c2.noalias() = nW * v.B.transpose();
  a.c2k1.noalias() = v.N * (v.B * W_rate.asDiagonal() + v.B_rate * W.asDiagonal()).transpose();
  a.c2k1.noalias() += ((v.N_rate - v.B) * W.asDiagonal()) * v.B.transpose();
  la::Vector4 F;
  for (la::Index q = 0; q < 4; ++q) {
    F(q) = axial_coefficient(c.w(q) * l, c.xi(q) * l, kin, props, mo, terms, rotation);
  }
  a.kxx.noalias() = (v.N_xx * (l * c.w).asDiagonal()) * v.N_xx.transpose();
  // The inner product named (Eigen evaluates it into a temporary either way): GCC 12 at -O1
  // with the sanitizers reports a false -Wmaybe-uninitialized in Eigen's evaluator of the
  // nested product.
  const la::Matrix4 nF = v.N_x * F.asDiagonal();
  a.g.noalias() = nF * v.N_x.transpose();
  a.r = {la::Vector4::Zero(), la::Vector4::Zero()};
  if (loads) {
    la::Matrix4 lw;  // columns: W f_y, W f_z, W h_y − Ẇ f_y − W ḟ_y, … of each point (rows)
    for (la::Index q = 0; q < 4; ++q) {
      const LoadWeights lq = load_weights(W(q), W_rate(q), kin.X0 + c.xi(q) * l,
                                          kin.X0_dot + c.xi(q) * kin.l_dot, mo, kin.axial_speed);
      lw.row(q) << lq.wf_y, lq.wf_z, lq.n_y, lq.n_z;
    }
    const la::Matrix4 d = v.B - v.N_rate;
    a.r[0].noalias() = d * lw.col(0) + v.N * lw.col(2);
    a.r[1].noalias() = d * lw.col(1) + v.N * lw.col(3);
  }
}

/// The tip mass's point terms at ξ = 1 (weight m̂, rate 0), added to the moments.
void add_tip_moments(const SpatialKinematics& kin, const RigidBodyMotion& mo, const double m_tip,
                     const bool loads, SpatialStepMoments& a) {
  const StepCubics& c = kStepCubics;
  const StepVectors<la::Vector4> v =
      step_vectors<la::Vector4>(c.tip_phi, c.tip_phi_x, c.tip_phi_xx, c.tip_gamma, kin);
  const la::Vector4 wn = m_tip * v.N;
  a.nn.noalias() += wn * v.N.transpose();
  a.e.noalias() += (m_tip * v.N_rate) * v.N.transpose();
  a.c2.noalias() += wn * v.B.transpose();
  a.c2k1.noalias() += v.N * (m_tip * v.B_rate).transpose();
  a.c2k1.noalias() += (m_tip * (v.N_rate - v.B)) * v.B.transpose();
  if (loads) {
    const LoadWeights lw =
        load_weights(m_tip, 0.0, kin.X0 + kin.l, kin.X0_dot + kin.l_dot, mo, kin.axial_speed);
    const la::Vector4 d = v.B - v.N_rate;
    a.r[0].noalias() += lw.wf_y * d + lw.n_y * v.N;
    a.r[1].noalias() += lw.wf_z * d + lw.n_z * v.N;
  }
}

/// s_j of S = diag(1, −1, 1, −1).
constexpr std::array<double, 4> kZSign{1.0, -1.0, 1.0, -1.0};

/// Writes block (plane PI, plane PJ) of an 8×8 matrix: out(2i + PI, 2j + PJ) = f s_i s_j b(i, j),
/// s the sign of S for a z-plane index (1 for a y-plane one).
template <int PI, int PJ>
void put_block(const la::Matrix4& b, la::Matrix8& out, const double f = 1.0) {
  double* o = out.data();
  const double* in = b.data();
#pragma GCC unroll 4
  for (int j = 0; j < 4; ++j) {
    const double sj = PJ == 1 ? kZSign[static_cast<std::size_t>(j)] : 1.0;
#pragma GCC unroll 4
    for (int i = 0; i < 4; ++i) {
      const double si = PI == 1 ? kZSign[static_cast<std::size_t>(i)] : 1.0;
      o[8 * spatial_dof(PJ, j) + spatial_dof(PI, i)] = f * si * sj * in[4 * j + i];  // col-major
    }
  }
}

/// Zeroes block (plane PI, plane PJ) of an 8×8 matrix.
template <int PI, int PJ>
void zero_block(la::Matrix8& out) {
  double* o = out.data();
#pragma GCC unroll 4
  for (int j = 0; j < 4; ++j) {
#pragma GCC unroll 4
    for (int i = 0; i < 4; ++i) {
      o[8 * spatial_dof(PJ, j) + spatial_dof(PI, i)] = 0.0;
    }
  }
}

void step_from_moments(const SpatialStepMoments& a, const SpatialProperties& props,
                       const RigidBodyMotion& mo, const bool rotation, SpatialStepMatrices& out) {
  const auto& w = mo.omega;
  const la::Matrix4 m_dot = a.e + a.e.transpose();
  const la::Matrix4 skew = a.c2 - a.c2.transpose();
  const la::Matrix4 c = m_dot + skew;
  const la::Matrix4 k_common = a.c2k1 - a.g;
  la::Matrix4 k_y = props.EI_z * a.kxx + k_common;
  la::Matrix4 k_z = props.EI_y * a.kxx + k_common;
  la::Matrix4 c_zy;  // the coupling blocks: zero without rotation
  la::Matrix4 k_zy;
  la::Matrix4 k_yz;
  if (!rotation) {
    c_zy.setZero();
    k_zy.setZero();
    k_yz.setZero();
  } else {
    k_y -= (w[0] * w[0] + w[2] * w[2]) * a.nn;
    k_z -= (w[0] * w[0] + w[1] * w[1]) * a.nn;
    c_zy = (2.0 * w[0]) * a.nn;
    const la::Matrix4 half_c3_dot = mo.omega_dot[0] * a.nn + w[0] * m_dot;
    const la::Matrix4 k8 = (w[1] * w[2]) * a.nn;
    k_zy = half_c3_dot + w[0] * skew + k8;
    k_yz = -half_c3_dot - w[0] * skew + k8;
  }
  put_block<0, 0>(a.nn, out.m);
  put_block<1, 1>(a.nn, out.m);
  zero_block<0, 1>(out.m);  // m has no coupling blocks
  zero_block<1, 0>(out.m);
  put_block<0, 0>(c, out.c_eq);
  put_block<1, 1>(c, out.c_eq);
  put_block<0, 1>(c_zy, out.c_eq, -1.0);  // c3.yz = −(c3.zy)ᵀ, m_yy symmetric
  put_block<1, 0>(c_zy, out.c_eq);
  put_block<0, 0>(k_y, out.k_eq);
  put_block<1, 1>(k_z, out.k_eq);
  put_block<0, 1>(k_yz, out.k_eq);
  put_block<1, 0>(k_zy, out.k_eq);
  for (int j = 0; j < 4; ++j) {
    out.r_eq(spatial_dof(0, j)) = a.r[0](j);
    out.r_eq(spatial_dof(1, j)) = kZSign[static_cast<std::size_t>(j)] * a.r[1](j);
  }
}

}  // namespace

void spatial_element(const SpatialKinematics& kin, const SpatialProperties& props,
                     const RigidBodyMotion& motion, const SpatialTerms& terms,
                     SpatialMatrices& out) {
  check_inputs(kin, props, motion, terms);
  out.rotation = any_nonzero(motion.omega) || any_nonzero(motion.omega_dot);
  out.translation = any_nonzero(motion.V) || any_nonzero(motion.V_dot);
  const bool rotation = out.rotation;
  const bool loads = out.rotation || out.translation;
  const double l = kin.l;
  Accumulator acc;

  for (const GaussPoint& q : kGauss) {
    const double x = q.xi * l;
    const ShapeFunctions s = shape_functions(x, l);
    const Plane y = plane_at(s, kin, 0);
    const Plane z = plane_at(s, kin, 1);
    const double W = props.rho_A * q.w * l;
    const double W_rate = props.rho_A * q.w * kin.l_dot;
    add_kinetic(y, z, W, W_rate, motion, kin, rotation, acc);
    if (loads) {
      add_loads(y, z, W, W_rate, kin.X0 + x, kin.X0_dot + q.xi * kin.l_dot, motion, kin, acc);
    }
    add_stiffness(y, z, q.w * l, x, kin, props, motion, terms, rotation, acc);
  }
  if (terms.tip_element && terms.tip_mass > 0.0) {
    const ShapeFunctions s = shape_functions(l, l);
    const Plane y = plane_at(s, kin, 0);
    const Plane z = plane_at(s, kin, 1);
    add_kinetic(y, z, terms.tip_mass, 0.0, motion, kin, rotation, acc);
    if (loads) {
      add_loads(y, z, terms.tip_mass, 0.0, kin.X0 + l, kin.X0_dot + kin.l_dot, motion, kin, acc);
    }
  }
  scatter_all(acc, out);

  out.c_eq = out.m_dot + out.c2 - out.c2.transpose();
  out.k_eq = out.k + out.c2_dot - out.k1 - out.k2;
  if (motion.a_x != 0.0) {
    out.k_eq -= out.k4;
  }
  if (out.rotation) {
    out.c_eq += out.c3;
    out.k_eq += 0.5 * out.c3_dot - out.k3 + out.k5 - sym(out.k6) - sym(out.k7) + sym(out.k8);
  }
  out.r_eq = out.r1 - out.r2_dot;
}

SpatialMatrices spatial_element(const SpatialKinematics& kin, const SpatialProperties& props,
                                const RigidBodyMotion& motion, const SpatialTerms& terms) {
  SpatialMatrices out;
  spatial_element(kin, props, motion, terms, out);
  return out;
}

void spatial_step_matrices(const SpatialKinematics& kin, const SpatialProperties& props,
                           const RigidBodyMotion& motion, const SpatialTerms& terms,
                           SpatialStepMatrices& out) {
  check_inputs(kin, props, motion, terms);
  const bool rotation = any_nonzero(motion.omega) || any_nonzero(motion.omega_dot);
  const bool loads = rotation || any_nonzero(motion.V) || any_nonzero(motion.V_dot);
  SpatialStepMoments a;
  gauss_moments(kin, props, motion, terms, rotation, loads, a);
  if (terms.tip_element && terms.tip_mass > 0.0) {
    add_tip_moments(kin, motion, terms.tip_mass, loads, a);
  }
  step_from_moments(a, props, motion, rotation, out);
}

}  // namespace flexb::elem
