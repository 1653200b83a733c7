// Invariants of Sec. 2.2 from a discrete state: Gauss quadrature over the elements with the
// exported Hermite shape functions (element matrices module). See invariants.hpp.
#include "invariants/invariants.hpp"

#include "contracts/contracts.hpp"
#include "element_matrices/element_matrices.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace flexb::inv {

namespace {

/// Gauss–Legendre nodes and weights on [−1, 1], by Newton's method on P_n (derived, not
/// tabulated): x_k from the Chebyshev-like initial guess cos(π(k − 1/4)/(n + 1/2)).
struct GaussRule {
  std::vector<double> x;
  std::vector<double> w;
};

GaussRule gauss_legendre(const int n) {
  GaussRule r;
  r.x.resize(static_cast<std::size_t>(n));
  r.w.resize(static_cast<std::size_t>(n));
  constexpr double kPi = 3.14159265358979323846;
  for (int k = 0; k < n; ++k) {
    double x = std::cos(kPi * (k + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0;
      double p1 = x;
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2.0 * j - 1.0) * x * p1 - (j - 1.0) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) {
        break;
      }
    }
    r.x[static_cast<std::size_t>(k)] = x;
    r.w[static_cast<std::size_t>(k)] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return r;
}

/// All integrals and boundary values at one instant.
struct Integrals {
  double energy = 0.0;
  double momentum = 0.0;         // P
  double tangential = 0.0;       // Q
  double hamiltonian = 0.0;      // H_tt
  double hamiltonian_source = 0.0;  // ∫ ρA L̈ w Y_X dX
  double axial_load_source = 0.0;   // ½ ∫ ρA L̈ Y_X² dX (root force, SRS IM:tangentialMomentum)
  double w_tip = 0.0;
  double rho_A_tip = 0.0;
  double Yxx_root = 0.0;
  double Yxxx_root = 0.0;
  double EI_root = 0.0;
};

la::Vector4 gather(const db::Model& model, const db::Element& e, const la::Vector& x) {
  la::Vector4 r;
  for (int i = 0; i < 4; ++i) {
    const la::Index f = model.free_dof(e.dofs[static_cast<std::size_t>(i)]);
    r(i) = f < 0 ? 0.0 : x(f);
  }
  return r;
}

void check_sizes(const db::Model& model, const la::Vector& y, const la::Vector& v,
                 const std::string_view where) {
  require(y.size() == model.n_dofs(), where, "y.size()", static_cast<double>(y.size()),
          "model.n_dofs() = " + std::to_string(model.n_dofs()));
  require(v.size() == model.n_dofs(), where, "v.size()", static_cast<double>(v.size()),
          "model.n_dofs() = " + std::to_string(model.n_dofs()));
}

/// The balances of Sec. 2.2 are derived for one beam protruding from a rigid wall.
void check(const db::Model& model, const la::Vector& y, const la::Vector& v,
           const std::string_view where) {
  require(model.regions().size() == 1, where, "model.regions().size()",
          static_cast<double>(model.regions().size()),
          "1 (the balances of Sec. 2.2 are derived for a beam protruding from a rigid wall)");
  require(model.spec().root_clamped && model.spec().tip == db::TipSupport::free, where,
          "model supports", 0.0, "a clamped root and a free tip (boundary conditions (2.34))");
  check_sizes(model, y, v, where);
}

Integrals integrals(const db::Model& model, const db::AxialState& s, const la::Vector& y,
                    const la::Vector& v, const int n_q) {
  const GaussRule rule = gauss_legendre(n_q);
  Integrals r;
  const int root = model.spec().root_node;
  const int tip = model.tip_node();
  for (int ie = 0; ie < model.n_elements(); ++ie) {
    const db::Element& e = model.elements()[static_cast<std::size_t>(ie)];
    const elem::ElementKinematics k = model.kinematics(ie, s);
    const elem::ElementProperties p = model.properties(ie);
    const la::Vector4 ye = gather(model, e, y);
    const la::Vector4 ve = gather(model, e, v);
    const auto fields = [&](const double x, double& w, double& yx, double& yxx, double& yxxx) {
      const elem::ShapeFunctions sf = elem::shape_functions(x, k.l);
      yx = sf.N_x.dot(ye);
      yxx = sf.N_xx.dot(ye);
      yxxx = sf.N_xxx.dot(ye);
      w = sf.N.dot(ve) + (k.l_dot * sf.N_l + k.d_dot * sf.N_x).dot(ye);  // (3.4), (3.18)
    };
    for (std::size_t q = 0; q < rule.x.size(); ++q) {
      const double x = 0.5 * k.l * (1.0 + rule.x[q]);
      const double wq = 0.5 * k.l * rule.w[q];
      double w = 0.0;
      double yx = 0.0;
      double yxx = 0.0;
      double yxxx = 0.0;
      fields(x, w, yx, yxx, yxxx);
      const double yt = w - s.L_dot * yx;  // Y_t at fixed X
      r.energy += wq * (0.5 * p.rho_A * w * w + 0.5 * p.EI * yxx * yxx);
      r.momentum += wq * p.rho_A * w;
      r.tangential += wq * p.rho_A * w * yx;
      r.hamiltonian += wq * (0.5 * p.rho_A * (yt * yt - s.L_dot * s.L_dot * yx * yx) +
                             0.5 * p.EI * yxx * yxx);
      r.hamiltonian_source += wq * p.rho_A * s.L_ddot * w * yx;
      r.axial_load_source += wq * 0.5 * p.rho_A * s.L_ddot * yx * yx;
    }
    double w = 0.0;
    double yx = 0.0;
    double yxx = 0.0;
    double yxxx = 0.0;
    if (e.nodes[0] == root) {
      fields(0.0, w, yx, yxx, yxxx);
      r.Yxx_root = yxx;
      r.Yxxx_root = yxxx;
      r.EI_root = p.EI;
    }
    if (e.nodes[1] == tip || e.is_left_tip_element) {  // a right or a left free end
      fields(e.nodes[1] == tip ? k.l : 0.0, w, yx, yxx, yxxx);
      r.w_tip = w;
      r.rho_A_tip = p.rho_A;
    }
  }
  if (model.effects().tip_mass) {
    const double m = model.spec().tip_mass;
    r.energy += 0.5 * m * r.w_tip * r.w_tip;
    r.momentum += m * r.w_tip;
  }
  return r;
}

Options checked(const Options& o) {
  require_positive("inv::Options", "epsilon", o.epsilon, "s");
  require(o.quadrature_points >= 1 && o.quadrature_points <= 10, "inv::Options",
          "quadrature_points", o.quadrature_points, "an integer in [1, 10]");
  require(std::isfinite(o.alpha_c) && o.alpha_c >= 0.0, "inv::Options", "alpha_c", o.alpha_c,
          "a finite value >= 0 1/s");
  require(std::isfinite(o.beta_c) && o.beta_c >= 0.0, "inv::Options", "beta_c", o.beta_c,
          "a finite value >= 0 s");
  return o;
}

/// The damping's power on the test functions of the balances (header comment): D_P on 1, D_Q
/// on Y_X, D_H on Y_t.
struct DampingPower {
  double P = 0.0;
  double Q = 0.0;
  double H = 0.0;
};

/// D = −Σ_e z_eᵀ (α_c m_e + β_c k_e) ẏ_e, z_e a test function's end values and end slopes on
/// element e (exact: each test function is a cubic or less on the element).
DampingPower damping_power(const db::Model& model, const db::AxialState& s, const la::Vector& y,
                           const la::Vector& v, const Options& o) {
  DampingPower d;
  if (o.alpha_c == 0.0 && o.beta_c == 0.0) {
    return d;
  }
  elem::ElementMatrices em;
  for (int ie = 0; ie < model.n_elements(); ++ie) {
    const db::Element& e = model.elements()[static_cast<std::size_t>(ie)];
    const elem::ElementKinematics k = model.kinematics(ie, s);
    elem::element_matrices(k, model.properties(ie), model.terms(ie, s.L_ddot), em);
    const la::Vector4 ye = gather(model, e, y);
    const la::Vector4 ve = gather(model, e, v);
    const la::Vector4 force = (o.alpha_c * em.m + o.beta_c * em.k) * ve;
    const double convected = k.d_dot - s.L_dot;  // Y_t = N ẏ_e + (l̇ N_l + (ḋ − L̇) N') y_e
    const la::Vector4 one{1.0, 0.0, 1.0, 0.0};
    la::Vector4 slope;
    la::Vector4 rate;
    for (const la::Index i : {la::Index{0}, la::Index{2}}) {  // the left end's DOFs, the right's
      const elem::ShapeFunctions sf = elem::shape_functions(i == 0 ? 0.0 : k.l, k.l);
      slope(i) = sf.N_x.dot(ye);
      slope(i + 1) = sf.N_xx.dot(ye);
      rate(i) = sf.N.dot(ve) + (k.l_dot * sf.N_l + convected * sf.N_x).dot(ye);
      rate(i + 1) = sf.N_x.dot(ve) + (k.l_dot * sf.N_xl + convected * sf.N_xx).dot(ye);
    }
    d.P -= one.dot(force);
    d.Q -= slope.dot(force);
    d.H -= rate.dot(force);
  }
  return d;
}

/// The integrals at t and their derivative along the trajectory (central difference).
struct WithRate {
  Integrals at;
  Integrals rate;
};

WithRate with_rate(const db::Model& model, const StateView& x, const Options& o,
                   const std::string_view where) {
  check(model, x.y, x.v, where);
  require(x.a.size() == model.n_dofs(), where, "a.size()", static_cast<double>(x.a.size()),
          "model.n_dofs() = " + std::to_string(model.n_dofs()));
  const Integrals c = integrals(model, model.axial_state(x.t), x.y, x.v, o.quadrature_points);
  // Central difference along the linearised trajectory, with one Richardson step:
  // D(ε) = I'(t) + O(ε²) ⇒ (4 D(ε/2) − D(ε))/3 = I'(t) + O(ε⁴).
  const auto central = [&](const double eps) {
    const la::Vector yp = x.y + eps * x.v;
    const la::Vector vp = x.v + eps * x.a;
    const la::Vector ym = x.y - eps * x.v;
    const la::Vector vm = x.v - eps * x.a;
    const Integrals p =
        integrals(model, model.axial_state(x.t + eps), yp, vp, o.quadrature_points);
    const Integrals m =
        integrals(model, model.axial_state(x.t - eps), ym, vm, o.quadrature_points);
    const double h = 0.5 / eps;
    Integrals d;
    d.energy = (p.energy - m.energy) * h;
    d.momentum = (p.momentum - m.momentum) * h;
    d.tangential = (p.tangential - m.tangential) * h;
    d.hamiltonian = (p.hamiltonian - m.hamiltonian) * h;
    return d;
  };
  const Integrals d1 = central(o.epsilon);
  const Integrals d2 = central(0.5 * o.epsilon);
  Integrals d;
  d.energy = (4.0 * d2.energy - d1.energy) / 3.0;
  d.momentum = (4.0 * d2.momentum - d1.momentum) / 3.0;
  d.tangential = (4.0 * d2.tangential - d1.tangential) / 3.0;
  d.hamiltonian = (4.0 * d2.hamiltonian - d1.hamiltonian) / 3.0;
  return {c, d};
}

}  // namespace

double energy(const db::Model& model, const db::AxialState& s, const la::Vector& y,
              const la::Vector& v, const Options& options) {
  check_sizes(model, y, v, "inv::energy");
  return integrals(model, s, y, v, checked(options).quadrature_points).energy;
}

double energy(const db::Model& model, const StateView& x, const Options& options) {
  return energy(model, model.axial_state(x.t), x.y, x.v, options);
}

Balance transverse_momentum(const db::Model& model, const StateView& x, const Options& options) {
  const Options o = checked(options);
  const WithRate r = with_rate(model, x, o, "inv::transverse_momentum");
  const double D = damping_power(model, model.axial_state(x.t), x.y, x.v, o).P;
  return {r.at.momentum, r.rate.momentum, r.at.EI_root * r.at.Yxxx_root + D, D};  // (2.35)
}

Balance tangential_momentum(const db::Model& model, const StateView& x, const Options& options) {
  const Options o = checked(options);
  const WithRate r = with_rate(model, x, o, "inv::tangential_momentum");
  // (2.46); for a root force the axial load ρA L̈ (L − X) adds ½∫ρA L̈ Y_X² dX (SRS,
  // IM:tangentialMomentum: derived as (2.47)–(2.57), not in the text).
  const double axial = model.effects().axial_load ? r.at.axial_load_source : 0.0;
  const double D = damping_power(model, model.axial_state(x.t), x.y, x.v, o).Q;
  const double rhs = 0.5 * r.at.rho_A_tip * r.at.w_tip * r.at.w_tip -
                     0.5 * r.at.EI_root * r.at.Yxx_root * r.at.Yxx_root + axial + D;
  return {r.at.tangential, r.rate.tangential, rhs, D};
}

Balance hamiltonian_tt(const db::Model& model, const StateView& x, const Options& options) {
  const Options o = checked(options);
  const WithRate r = with_rate(model, x, o, "inv::hamiltonian_tt");
  const db::AxialState s = model.axial_state(x.t);
  const double D = damping_power(model, s, x.y, x.v, o).H;
  const double rhs = -s.L_dot * 0.5 * r.at.rho_A_tip * r.at.w_tip * r.at.w_tip -
                     r.at.hamiltonian_source + D;  // (2.42)
  return {r.at.hamiltonian, r.rate.hamiltonian, rhs, D};
}

double root_reaction(const db::Model& model, const StateView& x, const Options& options) {
  constexpr std::string_view where = "inv::root_reaction";
  const Options o = checked(options);
  check(model, x.y, x.v, where);
  require(x.a.size() == model.n_dofs(), where, "a.size()", static_cast<double>(x.a.size()),
          "model.n_dofs() = " + std::to_string(model.n_dofs()));
  const db::AxialState s = model.axial_state(x.t);
  const int root = model.spec().root_node;
  double r = 0.0;
  elem::ElementMatrices em;
  for (int ie = 0; ie < model.n_elements(); ++ie) {
    const db::Element& e = model.elements()[static_cast<std::size_t>(ie)];
    const int row = e.nodes[0] == root ? 0 : (e.nodes[1] == root ? 2 : -1);
    if (row < 0) {
      continue;
    }
    elem::element_matrices(model.kinematics(ie, s), model.properties(ie),
                           model.terms(ie, s.L_ddot), em);
    const la::Vector4 ye = gather(model, e, x.y);
    const la::Vector4 ve = gather(model, e, x.v);
    const la::Vector4 ae = gather(model, e, x.a);
    r += em.m.row(row).dot(ae) + em.c_eq.row(row).dot(ve) + em.k_eq.row(row).dot(ye) +
         (o.alpha_c * em.m.row(row) + o.beta_c * em.k.row(row)).dot(ve);
  }
  return r;
}

double deflection(const db::Model& model, const la::Vector& y, const int node) {
  require(y.size() == model.n_dofs(), "inv::deflection", "y.size()",
          static_cast<double>(y.size()), "model.n_dofs() = " + std::to_string(model.n_dofs()));
  require(node >= 0 && node < model.n_nodes(), "inv::deflection", "node", node,
          "a node index in [0, " + std::to_string(model.n_nodes()) + ")");
  const la::Index f = model.free_dof(model.node_dof(node, 0));
  return f < 0 ? 0.0 : y(f);
}

double tip_deflection(const db::Model& model, const la::Vector& y) {
  return deflection(model, y, model.tip_node());
}

}  // namespace flexb::inv
