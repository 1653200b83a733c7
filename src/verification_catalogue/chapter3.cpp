// Chapter 3 checks of the verification catalogue: the variable-domain element of Ch. 3 at rest
// (natural frequencies of the stationary beam against exact values, the static tip load) and
// the damping law of Sec. 5.2.2 at L = 1 m. Each check names its source and why its
// tolerance is what it is. Frequencies are compared as β_nL = L·(ω_n²ρA/EI)^{1/4}, the
// dimensionless form in which the exact values are published (δβ/β = δω/(2ω)).
#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "rayleigh_damping/rayleigh_damping.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "verification_catalogue/beam_data.hpp"
#include "verification_catalogue/check.hpp"

#include <boost/math/tools/roots.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace flexb::verify {

namespace {

// The β_nL do not depend on the beam data; the Yuh–Young ratios (5.13) do, through ω1, ω2.
constexpr double kRhoA = kYuhYoungRhoA;  // kg/m
constexpr double kEI = kYuhYoungEI;      // N·m²
constexpr double kL = 1.0;               // m
constexpr int kRootElements = 10;

db::Model model(const db::TipSupport tip, const double tip_mass) {
  db::ModelSpec spec = db::protruding_beam_spec(kRootElements, kRhoA, kEI);
  spec.tip = tip;
  spec.tip_mass = tip_mass;
  spec.effects = db::implied_effects(spec);
  return db::Model(spec);
}

/// β L from a frequency ω of the beam of length L.
double beta_L(const double omega) { return kL * std::sqrt(omega * std::sqrt(kRhoA / kEI)); }

la::Vector omegas(const db::TipSupport tip, const double tip_mass) {
  const dyn::ModalResult r = dyn::natural_frequencies(model(tip, tip_mass), kL);
  if (r.status != la::Status::success) {
    return la::Vector::Constant(4, std::nan(""));
  }
  return r.omega;
}

/// Tip deflection under a static tip load P, divided by P L³/(3EI).
double static_tip_ratio() {
  const db::Model m = model(db::TipSupport::free, 0.0);
  const dyn::BeamSystem sys{m};
  dyn::SystemMatrices out;
  (void)sys.assemble(db::AxialState{kL, 0.0, 0.0}, out);
  const la::Index tip = m.free_dof(m.node_dof(m.tip_node(), 0));
  la::Vector f = la::zeros(sys.n_dofs());
  f(tip) = 1.0;
  const la::LuSolver lu(out.K);
  return lu.solve(f)(tip) / (kL * kL * kL / (3.0 * kEI));
}

}  // namespace

double cantilever_tip_mass_root(const double mu) {
  require_non_negative("verify::cantilever_tip_mass_root", "mu", mu);
  const auto f = [mu](const double b) {
    return 1.0 + std::cos(b) * std::cosh(b) +
           mu * b * (std::cos(b) * std::sinh(b) - std::sin(b) * std::cosh(b));
  };
  std::uintmax_t iterations = 100;
  const auto r = boost::math::tools::toms748_solve(
      f, 0.3, 1.8751041, boost::math::tools::eps_tolerance<double>(52), iterations);
  return 0.5 * (r.first + r.second);
}

std::vector<Check> chapter3_checks() {
  std::vector<Check> checks;
  const std::string n10 = "10 elements";
  // Cantilever, published β_nL (roots of 1 + cos βL cosh βL = 0, 10 digits).
  const la::Vector w = omegas(db::TipSupport::free, 0.0);
  const std::array<double, 4> published{1.875104069, 4.694091133, 7.854757438, 10.99554073};
  // Bounds on the relative error of ω with 10 elements: the O(h⁴) discretisation error of the
  // Hermite cubic (Strang & Fix 1973) grows with (β_nL)⁴, so 1e-6, 5e-5, 5e-4, 1.5e-3 for modes
  // 1–4 (each a few times the error observed, far below what a wrong matrix gives).
  const std::array<double, 4> rel_omega{1e-6, 5e-5, 5e-4, 1.5e-3};
  for (std::size_t i = 0; i < published.size(); ++i) {
    const std::string mode = std::to_string(i + 1);
    checks.push_back(compare("C3/cantilever/n10/beta" + mode + "L", "R-MODES-2",
                             "Blevins (1979) Table 8-1 (exact clamped-free roots), " + n10,
                             "beta_" + mode + " L",
                             published[i], beta_L(w(static_cast<la::Index>(i))),
                             0.5 * rel_omega[i] * published[i],
                             "O(h^4) discretisation error of omega_" + mode +
                                 " with 10 elements, growing as (beta_n L)^4 (bound on omega, "
                                 "halved for beta)"));
  }
  // Tip mass 10 % and 50 % of ρAL: first root of the exact frequency equation.
  for (const double mu : {0.1, 0.5}) {
    const double exact = cantilever_tip_mass_root(mu);
    const la::Vector wm = omegas(db::TipSupport::free, mu * kRhoA * kL);
    const std::string pct = mu == 0.1 ? "10" : "50";
    checks.push_back(compare("C3/tip-mass-" + pct + "pct/n10/beta1L", "R-MODES-4",
                             "Sec. 4.2; exact frequency equation with tip mass (root by TOMS 748)",
                             "beta_1 L", exact, beta_L(wm(0)), 0.5e-6 * exact,
                             "O(h^4) discretisation error of omega_1 with 10 elements (1e-6 on "
                             "omega, halved for beta)"));
  }
  // Tip supports.
  checks.push_back(compare("C3/clamped-pinned/n10/beta1L", "R-MODES-5",
                           "Blevins (1979) Table 8-1 (clamped-pinned beta_1 L, 7 digits)",
                           "beta_1 L", 3.926602,
                           beta_L(omegas(db::TipSupport::pinned, 0.0)(0)), 0.5 * 5e-5 * 3.926602,
                           "O(h^4) error of omega_1 with 10 elements, bound 5e-5 (halved for beta); 7 printed digits"));
  checks.push_back(compare("C3/clamped-clamped/n10/beta1L", "R-MODES-5",
                           "Blevins (1979) Table 8-1 (clamped-clamped beta_1 L, 7 digits)",
                           "beta_1 L", 4.730041,
                           beta_L(omegas(db::TipSupport::clamped, 0.0)(0)), 0.5 * 5e-5 * 4.730041,
                           "O(h^4) error of omega_1 with 10 elements, bound 5e-5 (halved for beta); 7 printed digits"));
  // Static tip load: the cubic element is exact.
  checks.push_back(compare("C3/static-tip-load/n10", "R-ASSY-1", "P L^3/(3EI) (beam theory)",
                           "tip deflection / (P L^3/3EI)", 1.0, static_tip_ratio(), 1e-10,
                           "exact for Hermite cubics; round-off of the LU solve"));
  // Yuh–Young's ratios (5.13) at L = 1 m with ω1, ω2 of the 10-element cantilever against
  // Table 5.2. ξ1 is not independent (EI/ρA = 5.345 was inferred from it, SRS Sec. 5.3.1); ξ2 is.
  const damp::DampingRatios xi = damp::yuh_young_ratios(kL, w(0), w(1));
  checks.push_back(compare("C3/yuh-young/xi1", "R-DAMP-3", "Table 5.2 (L = 1 m), Eq. (5.13)",
                           "xi_1", 14.99e-3, xi.xi1, 0.005e-3,
                           "half a unit of the last printed digit (EI/rhoA inferred from xi_1)"));
  checks.push_back(compare("C3/yuh-young/xi2", "R-DAMP-3", "Table 5.2 (L = 1 m), Eq. (5.13)",
                           "xi_2", 15.33e-3, xi.xi2, 0.005e-3,
                           "half a unit of the last printed digit"));
  return checks;
}

}  // namespace flexb::verify
