// The thesis's Chapter 4 runs as data, and how one is run. See beam_runs.hpp.
#include "verification_catalogue/beam_runs.hpp"

#include "contracts/contracts.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "invariants/invariants.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "stability_analysis/families.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace flexb::verify {

db::Model make_model(const BeamCase& c) {
  db::ModelSpec spec = db::protruding_beam_spec(c.elements, c.rho_A, c.EI);
  spec.profile = c.profile;
  spec.cause = c.cause;
  spec.tip_mass = c.tip_mass;
  spec.damping = c.damping;
  spec.effects = db::implied_effects(spec);
  return db::Model(std::move(spec));
}

namespace {

db::Model parabolic_model(const int elements, const double rho_A, const double EI) {
  db::ModelSpec spec = db::protruding_beam_spec(elements, rho_A, EI);
  spec.cause = db::Cause::acceleration_field;
  spec.effects = db::implied_effects(spec);
  return db::Model(std::move(spec));
}

/// 1 for deflection DOFs, 0 for slopes (free DOFs keep the node order y, θ).
la::Vector slope_mask(const db::Model& model) {
  la::Vector p = la::zeros(model.n_dofs());
  for (int node = 0; node < model.n_nodes(); ++node) {
    const la::Index f = model.free_dof(model.node_dof(node, 1));
    if (f >= 0) {
      p(f) = 1.0;
    }
  }
  return p;
}

}  // namespace

la::Matrix similarity_generator(const int elements, const double rho_A, const double EI,
                                const double eta, const double L) {
  const dyn::BeamSystem sys(parabolic_model(elements, rho_A, EI));
  const double L_dot = eta * eta / (2.0 * L);
  const double L_ddot = -L_dot * L_dot / L;  // = −η⁴/(4L³)
  dyn::SystemMatrices m;
  (void)sys.assemble(db::AxialState{L, L_dot, L_ddot}, m);
  const la::Vector p = slope_mask(sys.model());
  const double l = L / elements;
  const la::Index n = sys.n_dofs();
  la::Vector d(n);
  for (la::Index i = 0; i < n; ++i) {
    d(i) = p(i) > 0.0 ? 1.0 / l : 1.0;
  }
  const double g = L_dot / L;
  const double g_dot = L_ddot / L - g * g;
  const la::Matrix MD = m.M * d.asDiagonal();
  const la::Matrix CD = m.C * d.asDiagonal();
  const la::Matrix KD = m.K * d.asDiagonal();
  const la::Matrix A = g * g * MD;
  const la::Matrix B = MD * (g_dot * la::identity(n) - 2.0 * g * g * la::Matrix(p.asDiagonal())) +
                       g * CD;
  const la::Matrix C = (g * g - g_dot) * MD * p.asDiagonal() - g * CD * p.asDiagonal() + KD;
  const la::LuSolver lu(A);
  la::Matrix G = la::zeros(2 * n, 2 * n);
  G.block(0, n, n, n) = la::identity(n);
  G.block(n, 0, n, n) = -lu.solve(C);
  G.block(n, n, n, n) = -lu.solve(B);
  return G;
}

SimilarityExact similarity_exact(const int elements, const double rho_A, const double EI,
                                 const double eta, const double L0, const la::Vector& y0) {
  const db::Model model = parabolic_model(elements, rho_A, EI);
  require(y0.size() == model.n_dofs(), "verify::similarity_exact", "y0.size()",
          static_cast<double>(y0.size()), "the model's number of DOFs");
  SimilarityExact e;
  e.generator = similarity_generator(elements, rho_A, EI, eta, L0);
  e.L0 = L0;
  e.tip = model.free_dof(model.node_dof(model.tip_node(), 0));
  const la::Vector p = slope_mask(model);
  const double l = L0 / elements;
  const la::Index n = model.n_dofs();
  la::Vector z = y0;
  for (la::Index i = 0; i < n; ++i) {
    if (p(i) > 0.0) {
      z(i) *= l;  // z_θ = l θ
    }
  }
  e.w0 = la::zeros(2 * n);
  e.w0.head(n) = z;
  e.w0.tail(n) = p.asDiagonal() * z;  // Ẏ = 0 ⇔ z' = P z
  return e;
}

std::vector<double> similarity_exact_tip(const SimilarityExact& e, const std::vector<double>& Ls) {
  std::vector<double> tips;
  tips.reserve(Ls.size());
  // Propagate from length to length; equal steps in τ reuse one exponential.
  la::Vector w = e.w0;
  double tau = 0.0;
  double last_step = -1.0;
  la::Matrix phi;
  for (const double L : Ls) {
    require(std::isfinite(L) && L >= e.L0 * std::exp(tau) * (1.0 - 1e-14),
            "verify::similarity_exact_tip", "L", L, "ascending lengths >= L0");
    const double target = std::log(L / e.L0);
    const double step = target - tau;
    if (step > 0.0) {
      if (std::abs(step - last_step) > 1e-12 * std::max(1.0, std::abs(step))) {
        phi = la::matrix_exponential(e.generator * step);
        last_step = step;
      }
      w = phi * w;
      tau = target;
    }
    tips.push_back(w(e.tip));
  }
  return tips;
}

la::Vector initial_deflection(const BeamCase& c, const db::Model& model) {
  if (c.initial == InitialKind::similarity_1) {
    const stab::SimilarityPair p = stab::first_similarity_pair(c.elements, c.rho_A, c.EI);
    return c.tip_deflection * p.S;
  }
  return dyn::tip_load_shape(model, c.profile.at(c.t_start).L, c.tip_deflection);
}

integ::Options thesis_options(const BeamCase& c) {
  integ::Options o;
  o.method = integ::Method::newmark;
  o.newmark_alpha = 0.25;
  o.newmark_delta = 0.5;
  o.control = integ::StepControl::jerk;
  o.dt = 1e-6;
  o.jerk_critical = 1e-5;
  o.t_start = c.t_start;
  o.t_end = c.t_end;
  return o;
}

RunResult run_case(const BeamCase& c, const integ::Options& options, const RowObserver& observer) {
  const db::Model model = make_model(c);
  const dyn::BeamSystem sys(model);
  const la::Vector y0 = initial_deflection(c, model);
  const la::Vector v0 = la::zeros(model.n_dofs());
  RunResult r;
  r.tip_start = inv::tip_deflection(model, y0);
  double previous_tip = r.tip_start;
  double previous_t = c.t_start;
  const auto energy = [&](const integ::State& s) {
    return inv::energy(model, model.axial_state(s.t), s.y, s.v);
  };
  const integ::Sink sink = [&](const integ::Sample& x) {
    const double tip = inv::tip_deflection(model, x.state.y);
    r.max_tip_deviation = std::max(r.max_tip_deviation, std::abs(tip - r.tip_start));
    r.max_abs_tip = std::max(r.max_abs_tip, std::abs(tip));
    if ((tip < 0.0) != (previous_tip < 0.0) && x.dt > 0.0) {
      // Linear interpolation of the crossing inside the step.
      r.tip_crossings.push_back(previous_t +
                                (x.state.t - previous_t) * previous_tip / (previous_tip - tip));
    }
    previous_tip = tip;
    previous_t = x.state.t;
    if (observer) {
      observer(RunRow{x, model.axial_state(x.state.t).L, tip, energy(x.state)});
    }
  };
  r.summary = integ::integrate(sys, y0, v0, options, sink, energy);
  return r;
}

TipSamples sampled_tip(const BeamCase& c, const integ::Options& options, const double interval) {
  require_positive("verify::sampled_tip", "interval", interval, "s");
  const db::Model model = make_model(c);
  const dyn::BeamSystem sys(model);
  const la::Index tip = model.free_dof(model.node_dof(model.tip_node(), 0));
  const la::Vector y0 = initial_deflection(c, model);
  TipSamples out;
  double t0 = options.t_start;
  double y_prev = y0(tip);
  double v_prev = 0.0;
  long k = 0;
  const double slack = 1e-9 * interval;  // sample times within round-off of a step time
  out.summary = integ::integrate(
      sys, y0, la::zeros(model.n_dofs()), options, [&](const integ::Sample& x) {
        const double t1 = x.state.t;
        const double y1 = x.state.y(tip);
        const double v1 = x.state.v(tip);
        for (double next = options.t_start + static_cast<double>(k) * interval;
             next <= t1 + slack; next = options.t_start + static_cast<double>(k) * interval) {
          const double h = t1 - t0;
          const double u = h > 0.0 ? std::min(1.0, (next - t0) / h) : 1.0;
          // Cubic Hermite basis on [t0, t1].
          const double h00 = (1.0 + 2.0 * u) * (1.0 - u) * (1.0 - u);
          const double h10 = u * (1.0 - u) * (1.0 - u);
          const double h01 = u * u * (3.0 - 2.0 * u);
          const double h11 = u * u * (u - 1.0);
          out.tip.push_back(h00 * y_prev + h10 * h * v_prev + h01 * y1 + h11 * h * v1);
          ++k;
        }
        t0 = t1;
        y_prev = y1;
        v_prev = v1;
      });
  return out;
}

namespace {

std::vector<double> constant_step_tip(const BeamCase& c, const double h, const double interval) {
  integ::Options o = thesis_options(c);
  o.control = integ::StepControl::constant;
  o.dt = h;
  return sampled_tip(c, o, interval).tip;
}

std::vector<double> richardson(const std::vector<double>& coarse, const std::vector<double>& fine) {
  std::vector<double> r(std::min(coarse.size(), fine.size()));
  for (std::size_t i = 0; i < r.size(); ++i) {
    r[i] = (4.0 * fine[i] - coarse[i]) / 3.0;  // second-order error eliminated
  }
  return r;
}

}  // namespace

TipReference converged_tip_reference(const BeamCase& c, const double h, const double interval) {
  require_positive("verify::converged_tip_reference", "h", h, "s");
  const double ratio = interval / h;
  require(std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio,
          "verify::converged_tip_reference", "interval / h", ratio, "an integer");
  const std::vector<double> y2h = constant_step_tip(c, 2.0 * h, interval);
  const std::vector<double> yh = constant_step_tip(c, h, interval);
  const std::vector<double> yh2 = constant_step_tip(c, 0.5 * h, interval);
  TipReference r;
  r.tip = richardson(yh, yh2);
  r.error_estimate = max_difference(richardson(y2h, yh), r.tip);
  return r;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    e = std::max(e, std::abs(a[i] - b[i]));
  }
  return e;
}

WorkAtError work_at_error(const std::function<TipSamples(double)>& run,
                          const std::vector<double>& parameters,
                          const std::vector<double>& reference, const double target) {
  WorkAtError w;
  bool have_coarse = false;
  for (const double p : parameters) {
    const TipSamples s = run(p);
    const double e = max_difference(s.tip, reference);
    if (e > target) {
      w.parameter_coarse = p;
      w.steps_coarse = s.summary.steps;
      w.error_coarse = e;
      have_coarse = true;
      continue;
    }
    w.parameter_fine = p;
    w.steps_fine = s.summary.steps;
    w.error_fine = e;
    if (have_coarse && e > 0.0) {
      const double slope = std::log(static_cast<double>(w.steps_fine) /
                                    static_cast<double>(w.steps_coarse)) /
                           std::log(w.error_fine / w.error_coarse);
      w.steps = static_cast<double>(w.steps_coarse) *
                std::exp(slope * std::log(target / w.error_coarse));
      w.bracketed = true;
    }
    break;
  }
  return w;
}

BeamCase yuh_young_test_case(const int k, const bool damped, const int elements) {
  require(k >= 1 && k <= 4, "verify::yuh_young_test_case", "k", k, "1, 2, 3 or 4 (Table 4.1)");
  // Table 4.1: L0 (m), v (m/s), a (m/s²).
  constexpr std::array<std::array<double, 3>, 4> kTable{{{0.5250, -0.1145, 0.0},
                                                         {0.4255, +0.0410, 0.0},
                                                         {0.5210, -0.0300, -0.0540},
                                                         {0.4400, +0.0080, +0.0150}}};
  const auto& row = kTable[static_cast<std::size_t>(k - 1)];
  BeamCase c;
  c.id = "TC" + std::to_string(k);
  c.elements = elements;
  c.profile = kin::polynomial(row[0], row[1], row[2]);
  c.cause = db::Cause::root_force;
  if (damped) {
    c.damping.kind = db::DampingKind::yuh_young;
  }
  c.tip_deflection = 0.024;  // Sec. 6.7.2
  c.t_end = 1.4;             // App. C Table 1: steps × Δt_avg = 1.40 s for each test case
  return c;
}

BeamCase yuh_young_simulation(const int k, const bool damped, const int elements) {
  require(k == 1 || k == 3 || k == 5 || k == 7, "verify::yuh_young_simulation", "k", k,
          "1, 3, 5 or 7 (Table 4.2)");
  const double L0 = (k == 1 || k == 5) ? 0.35 : 1.05;
  const double c_len = (k == 1 || k == 5) ? 0.7 : -0.7;
  const double tau = (k == 1 || k == 3) ? 1.2 : 0.2;
  BeamCase c;
  c.id = "SIM" + std::to_string(k);
  c.elements = elements;
  c.profile = kin::smooth_ramp(L0, c_len, tau, false);
  c.cause = db::Cause::root_force;
  if (damped) {
    c.damping.kind = db::DampingKind::yuh_young;
  }
  c.tip_deflection = 0.024;
  c.t_end = tau;  // App. C Table 1: steps × Δt_avg = τ
  return c;
}

std::string significant(const double x, const int digits) {
  FLEXB_ASSERT(digits >= 1 && digits <= 17);
  std::array<char, 32> buffer{};
  (void)std::snprintf(buffer.data(), buffer.size(), "%.*g", digits, x);
  return buffer.data();
}

}  // namespace flexb::verify
