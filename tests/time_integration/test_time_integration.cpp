// Driver test of the time integration module. Test plan (MFEM's style): analytic systems with
// known solutions — the undamped and damped oscillator (closed form), a constant-coefficient
// 3-DOF system (matrix exponential of the first-order form), a time-varying 2-DOF system with a
// manufactured solution — whose errors must fall at the method's order (halving Δt, order
// ≥ p − 0.1); identities (average acceleration conserves the energy step by step; the jerk rule
// reproduced from the history it produced); failure cases (NaN, singular M, step collapse) that
// must stop with a status and keep the history; and contract violations.
#include "time_integration/time_integration.hpp"

#include "analytic_systems.hpp"
#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace integ = flexb::integ;
namespace la = flexb::la;
using flexb::testing::ConstantSystem;
using flexb::testing::ManufacturedSystem;
using flexb::testing::converges_at_order;

namespace {

la::Vector scalar(const double x) { return la::Vector::Constant(1, x); }

integ::Options constant_options(const double dt, const double t_end) {
  integ::Options o;
  o.control = integ::StepControl::constant;
  o.dt = dt;
  o.t_end = t_end;
  return o;
}

/// Max error of Y over the run against an exact solution.
double max_error(const flexb::dyn::SecondOrderSystem& s, const la::Vector& y0,
                 const la::Vector& v0, const integ::Options& o,
                 const std::function<la::Vector(double)>& exact_y) {
  double e = 0.0;
  const auto summary = integ::integrate(s, y0, v0, o, [&](const integ::Sample& x) {
    e = std::max(e, (x.state.y - exact_y(x.state.t)).cwiseAbs().maxCoeff());
  });
  EXPECT_EQ(summary.status, integ::Status::completed);
  return e;
}

double energy(const la::Matrix& m, const la::Matrix& k, const integ::State& s) {
  return 0.5 * s.v.dot(m * s.v) + 0.5 * s.y.dot(k * s.y);
}

}  // namespace

// The undamped oscillator y = cos ωt: Newmark (1/4, 1/2) and generalised-α converge at order 2.
// @req R-INT-1 R-INT-4
TEST(TimeIntegration, OscillatorConvergesAtOrderTwo) {
  const double omega = 3.0;
  const auto s = flexb::testing::sdof(1.0, 0.0, omega * omega);
  const auto exact = [&](const double t) { return scalar(std::cos(omega * t)); };
  for (const auto method : {integ::Method::newmark, integ::Method::generalized_alpha}) {
    double previous = 0.0;
    for (int k = 0; k < 3; ++k) {
      auto o = constant_options(0.02 / std::pow(2.0, k), 4.0);
      o.method = method;
      const double e = max_error(s, scalar(1.0), scalar(0.0), o, exact);
      if (k > 0) {
        // Second-order method: the observed order is ≥ 2 − 0.1 (MFEM's convergence rule), and the
        // error at most twice the phase error of Newmark's period elongation (ωΔt)²/12 over ωT
        // radians (measured: 0.92–0.97 of it).
        const double phase_error = omega * 4.0 * std::pow(omega * o.dt, 2) / 12.0;
        EXPECT_TRUE(converges_at_order(previous, e, 2.0, 1.9, 2.0 * phase_error))
            << integ::to_string(method) << " " << k;
      }
      previous = e;
    }
    EXPECT_LT(previous, 1e-3);  // an error of (ωΔt)²ωT/24 ≈ 3e-4 at Δt = 0.005: the scale is right
  }
}

// Damped oscillator (ζ = 0.05) with the closed-form solution; Newmark with α = 1/6 (linear
// acceleration, App. C after Eq. 35) is also second order.
// @req R-INT-1
TEST(TimeIntegration, DampedOscillatorAndLinearAcceleration) {
  const double w = 2.0;
  const double zeta = 0.05;
  const double wd = w * std::sqrt(1 - zeta * zeta);
  const auto s = flexb::testing::sdof(1.0, 2 * zeta * w, w * w);
  const auto exact = [&](const double t) {
    return scalar(std::exp(-zeta * w * t) *
                  (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t)));
  };
  for (const double alpha : {0.25, 1.0 / 6.0}) {
    auto o = constant_options(0.01, 5.0);
    o.newmark_alpha = alpha;
    const double e1 = max_error(s, scalar(1.0), scalar(0.0), o, exact);
    o.dt = 0.005;
    const double e2 = max_error(s, scalar(1.0), scalar(0.0), o, exact);
    // Absolute bound: twice the undamped phase error ωT(ωΔt)²/12 (measured 0.26–0.53 of it).
    EXPECT_TRUE(converges_at_order(e1, e2, 2.0, 1.9, 2.0 * w * 5.0 * std::pow(w * o.dt, 2) / 12.0))
        << alpha;
  }
}

// Constant-coefficient 3-DOF system: the exact solution is exp(A t) z0 (matrix exponential).
// @req R-INT-1 R-INT-4
TEST(TimeIntegration, MultiDofMatchesMatrixExponential) {
  la::Matrix m(3, 3);
  la::Matrix c(3, 3);
  la::Matrix k(3, 3);
  m << 2, 0.2, 0, 0.2, 1, 0.1, 0, 0.1, 1.5;
  k << 40, -10, 0, -10, 30, -5, 0, -5, 20;
  c = 0.01 * m + 0.002 * k;
  c(0, 1) += 0.3;  // a gyroscopic (skew) part, as C_eq has
  c(1, 0) -= 0.3;
  const ConstantSystem s(m, c, k);
  la::Vector y0(3);
  la::Vector v0(3);
  y0 << 0.1, -0.05, 0.02;
  v0 << 0.0, 0.3, -0.1;
  const auto exact = [&](const double t) { return la::Vector(s.exact(t, y0, v0).head(3)); };
  for (const auto method : {integ::Method::newmark, integ::Method::generalized_alpha}) {
    auto o = constant_options(0.01, 2.0);
    o.method = method;
    o.rho_infinity = 0.5;
    o.output_interval = 0.1;  // the exact solution (a matrix exponential) at 21 instants
    const double e1 = max_error(s, y0, v0, o, exact);
    o.dt = 0.005;
    const double e2 = max_error(s, y0, v0, o, exact);
    // Absolute bound 1e-3 (the state is of size 0.1; measured 0.8e-4, 1.3e-4 at Δt = 0.005).
    EXPECT_TRUE(converges_at_order(e1, e2, 2.0, 1.9, 1e-3)) << integ::to_string(method);
  }
}

// Time-varying M(t), C(t), K(t), F(t) with a manufactured solution: second order only if the
// matrices are formed at t + Δt (Newmark) and at t_{n+1−α_f} (generalised-α); forming them at t
// would drop the order to one, so this test can fail.
// @req R-INT-1 R-INT-4
TEST(TimeIntegration, TimeVaryingSystemConvergesAtOrderTwo) {
  const ManufacturedSystem s;
  for (const auto method : {integ::Method::newmark, integ::Method::generalized_alpha}) {
    std::vector<double> e;
    for (int k = 0; k < 3; ++k) {
      auto o = constant_options(0.02 / std::pow(2.0, k), 3.0);
      o.method = method;
      o.rho_infinity = 0.0;  // the most dissipative member: still second order
      e.push_back(max_error(s, ManufacturedSystem::y(0), ManufacturedSystem::v(0), o,
                            &ManufacturedSystem::y));
    }
    // Absolute bounds 5e-3 at Δt = 0.01 and a quarter of it at 0.005 (second order): about 3×
    // generalised-α's measured error at ρ∞ = 0 (1.5e-3, 3.8e-4), 20× Newmark's.
    EXPECT_TRUE(converges_at_order(e[0], e[1], 2.0, 1.9, 5e-3)) << integ::to_string(method);
    EXPECT_TRUE(converges_at_order(e[1], e[2], 2.0, 1.9, 1.25e-3)) << integ::to_string(method);
  }
}

// The initial acceleration comes from equilibrium (Eq. 42): Ÿ(0) of the manufactured solution.
// @req R-INT-1
TEST(TimeIntegration, InitialAccelerationFromEquilibrium) {
  const ManufacturedSystem s;
  la::Vector a;
  ASSERT_TRUE(integ::initial_acceleration(s, 0.7, ManufacturedSystem::y(0.7),
                                          ManufacturedSystem::v(0.7), a));
  EXPECT_LE((a - ManufacturedSystem::a(0.7)).cwiseAbs().maxCoeff(), flexb::testing::kRoundOff);
}

// Average acceleration conserves ½ẎᵀMẎ + ½YᵀKY of an undamped constant system exactly in exact
// arithmetic, for any sequence of steps; 1e4 steps leave round-off only (1e-8 is the
// requirement's bound; the drift seen is ~1e-13).
// @req R-INT-5
TEST(TimeIntegration, AverageAccelerationConservesEnergyConstantAndVariableStep) {
  la::Matrix m(2, 2);
  la::Matrix k(2, 2);
  m << 1, 0.1, 0.1, 2;
  k << 50, -20, -20, 80;
  const ConstantSystem s(m, la::zeros(2, 2), k);
  la::Vector y0(2);
  y0 << 0.01, -0.02;
  const la::Vector v0 = la::zeros(2);
  for (const auto control : {integ::StepControl::constant, integ::StepControl::jerk}) {
    integ::Options o = constant_options(1e-3, 10.0);
    o.control = control;
    o.jerk_critical = 3e-9;  // about 1.26e4 steps (1.8e4 at 1e-9): ≥ 10⁴ as required, no more
    double e0 = -1.0;
    double worst = 0.0;
    const auto summary = integ::integrate(s, y0, v0, o, [&](const integ::Sample& x) {
      const double e = energy(m, k, x.state);
      if (e0 < 0) {
        e0 = e;
      }
      worst = std::max(worst, std::abs(e - e0) / e0);
    });
    EXPECT_EQ(summary.status, integ::Status::completed);
    EXPECT_GE(summary.steps, 10000) << integ::to_string(control);
    if (control == integ::StepControl::jerk) {
      EXPECT_LT(summary.dt_min, 0.5 * summary.dt_max);  // the step really varied
    }
    EXPECT_LE(worst, 1e-8) << integ::to_string(control);
  }
}

// The jerk rule (App. C II): each step follows from the previous by Eq. (50), limited to a
// factor 4, and never increases right after a decrease nor decreases right after an increase.
// Reproduced here from the accelerations and steps the run itself reported.
// @req R-INT-2
TEST(TimeIntegration, JerkRuleFollowsEquationFiftyWithGuards) {
  const auto s = flexb::testing::sdof(1.0, 0.0, 400.0);
  integ::Options o;
  o.control = integ::StepControl::jerk;
  o.dt = 1e-6;
  o.t_end = 2.0;
  o.jerk_critical = 1e-6;
  std::vector<double> dts;
  std::vector<double> accs;
  const auto summary = integ::integrate(s, scalar(0.01), scalar(0.0), o,
                                        [&](const integ::Sample& x) {
                                          dts.push_back(x.dt);
                                          accs.push_back(x.state.a(0));
                                        });
  ASSERT_EQ(summary.status, integ::Status::completed);
  ASSERT_GT(dts.size(), 10U);
  int last = 0;
  int kept = 0;
  for (std::size_t i = 1; i + 2 < dts.size(); ++i) {
    const double h = dts[i];
    const double jn = std::abs(accs[i] - accs[i - 1]) * h * h;  // Eqs. (46), (47)
    double f = jn > 0 ? std::cbrt(o.jerk_critical / jn) : 4.0;  // Eq. (50)
    f = std::clamp(f, 0.25, 4.0);
    if ((f > 1 && last < 0) || (f < 1 && last > 0)) {
      f = 1.0;
      ++kept;
    }
    last = f > 1 ? 1 : (f < 1 ? -1 : 0);
    EXPECT_NEAR(dts[i + 1] / h, f, 1e-12) << "step " << i;
  }
  EXPECT_GT(kept, 0);  // the guard was exercised
  // From 1e-6 s the step grows by the factor limit first.
  EXPECT_NEAR(dts[2] / dts[1], 4.0, 1e-12);
  EXPECT_LE(summary.dt_min, 1e-6 * (1 + 1e-12));
  EXPECT_GT(summary.dt_min_after_start, 10 * summary.dt_min);
}

// Error control: the estimated local error meets the tolerance, a too large first step is
// rejected, and a tighter tolerance gives a smaller true error (the estimate is an estimate).
// @req R-INT-3
TEST(TimeIntegration, ErrorControlMeetsToleranceWithRejection) {
  const double omega = 5.0;
  const auto s = flexb::testing::sdof(1.0, 0.0, omega * omega);
  const auto exact = [&](const double t) { return scalar(std::cos(omega * t)); };
  double previous = HUGE_VAL;
  for (const double tol : {1e-3, 1e-5, 1e-7}) {
    integ::Options o;
    o.control = integ::StepControl::error;
    o.tolerance = tol;
    o.dt = 0.5;  // far too large: must be rejected
    o.t_end = 3.0;
    double e = 0.0;
    const auto summary = integ::integrate(s, scalar(1.0), scalar(0.0), o,
                                          [&](const integ::Sample& x) {
                                            EXPECT_LE(x.error_estimate, tol);
                                            e = std::max(e, std::abs(x.state.y(0) -
                                                                     exact(x.state.t)(0)));
                                          });
    EXPECT_EQ(summary.status, integ::Status::completed);
    EXPECT_GE(summary.rejected, 1);
    EXPECT_LE(summary.max_local_error, tol);
    EXPECT_GT(summary.error_estimate, 0.0);
    EXPECT_LT(e, previous);
    previous = e;
  }
}

// A divergence is physics: ÿ − y = 0 grows like cosh t; the run completes and reports the growth.
// @req R-INT-6
TEST(TimeIntegration, GrowthIsReportedAsCompleted) {
  const auto s = flexb::testing::sdof(1.0, 0.0, -1.0);
  const auto summary = integ::integrate(s, scalar(1.0), scalar(0.0), constant_options(1e-2, 10.0));
  EXPECT_EQ(summary.status, integ::Status::completed);
  // Growth cosh(10) = 11013; second-order error, relative ≈ Δt² T/12 = 8e-5: bound 1e-3.
  EXPECT_TRUE(flexb::testing::near(summary.growth, std::cosh(10.0), 1e-3));
  EXPECT_EQ(integ::to_string(summary.status), "completed");
}

// NaN in the matrices after t = 0.505 stops the run with a status; the history up to the last
// finite state was delivered.
// @req R-INT-6
TEST(TimeIntegration, NonFiniteStopsWithHistoryKept) {
  const flexb::testing::FunctionSystem s(1, [](const double t, flexb::dyn::SystemMatrices& m) {
    m.M = la::Matrix::Constant(1, 1, 1.0);
    m.C = la::zeros(1, 1);
    m.K = la::Matrix::Constant(1, 1, t > 0.505 ? std::numeric_limits<double>::quiet_NaN() : 1.0);
    m.F = la::zeros(1);
  });
  double last_t = -1;
  long rows = 0;
  const auto summary = integ::integrate(s, scalar(1.0), scalar(0.0), constant_options(0.01, 1.0),
                                        [&](const integ::Sample& x) {
                                          last_t = x.state.t;
                                          ++rows;
                                        });
  EXPECT_EQ(summary.status, integ::Status::non_finite);
  EXPECT_NEAR(summary.t_reached, 0.5, 1e-9);
  EXPECT_NEAR(last_t, 0.5, 1e-9);
  EXPECT_EQ(rows, summary.sink_calls);
  EXPECT_NE(summary.message.find("non-finite"), std::string::npos);
  // Which entry and which value (as deal.II's ExcIndexRange): K(0, 0) = nan, at t = 0.51 s.
  EXPECT_NE(summary.message.find("K(0, 0) = nan in the matrices at t = 0.51"), std::string::npos)
      << summary.message;
  EXPECT_TRUE(summary.final_state.y.allFinite());
}

// The LU factorisation of the effective matrix is reused while that matrix is bitwise unchanged
// (interfaces/time_integration.md, State): a constant system with a constant step factorises
// once; the time-varying system factorises every step; the shortened last step of a constant
// run (h ≠ Δt) factorises once more.
// @req NFR-INT-1
TEST(TimeIntegration, FactorisationReusedOnlyForAnUnchangedMatrix) {
  const auto s = flexb::testing::sdof(1.0, 0.1, 4.0);
  const auto aligned = integ::integrate(s, scalar(1.0), scalar(0.0), constant_options(0.125, 1.0));
  EXPECT_EQ(aligned.steps, 8);
  EXPECT_EQ(aligned.factorisations, 1);
  const auto shortened =
      integ::integrate(s, scalar(1.0), scalar(0.0), constant_options(0.3, 1.0));
  EXPECT_EQ(shortened.steps, 4);
  EXPECT_EQ(shortened.factorisations, 2);
  const ManufacturedSystem varying;
  const auto v = integ::integrate(varying, ManufacturedSystem::y(0.0), ManufacturedSystem::v(0.0),
                                  constant_options(0.125, 1.0));
  EXPECT_EQ(v.factorisations, v.steps);
}

// A system that cannot form its matrices (dyn::FormStatus::numerical_failure, e.g. a failed
// eigen-solve behind C_p) ends the run with system_failure, never an exception: from t = 0.3 s
// on the step at t = 0.3 fails, the history up to t = 0.29 is kept; at t_0 no step is taken.
// @req R-INT-6
TEST(TimeIntegration, SystemFailureIsAStatus) {
  const auto form = [](double /*t*/, flexb::dyn::SystemMatrices& m) {
    m.M = la::Matrix::Constant(1, 1, 1.0);
    m.C = la::zeros(1, 1);
    m.K = la::Matrix::Constant(1, 1, 1.0);
    m.F = la::zeros(1);
  };
  const flexb::testing::FunctionSystem late(1, form, 0.295);
  const auto s1 = integ::integrate(late, scalar(1.0), scalar(0.0), constant_options(0.01, 1.0));
  EXPECT_EQ(s1.status, integ::Status::system_failure);
  EXPECT_NEAR(s1.t_reached, 0.29, 1e-9);  // round-off of 29 added steps
  EXPECT_NE(s1.message.find("test system's sub-problem failed"), std::string::npos) << s1.message;
  EXPECT_EQ(integ::to_string(s1.status), "stopped: system matrices not formed");
  const flexb::testing::FunctionSystem at_start(1, form, 0.0);
  const auto s0 = integ::integrate(at_start, scalar(1.0), scalar(0.0), constant_options(0.01, 1.0));
  EXPECT_EQ(s0.status, integ::Status::system_failure);
  EXPECT_EQ(s0.steps, 0);
  la::Vector a;
  EXPECT_FALSE(integ::initial_acceleration(at_start, 0.0, scalar(1.0), scalar(0.0), a));
}

// A state that overflows names the DOF and its value: the second DOF of two (the first stays
// finite: it is uncoupled and at rest). It shows first in the step's right-hand side −K Ỹ.
// @req R-INT-6
TEST(TimeIntegration, NonFiniteStateNamesTheDofAndValue) {
  la::Matrix k = la::zeros(2, 2);
  k(1, 1) = -1e4;
  const ConstantSystem s(la::identity(2), la::zeros(2, 2), k);
  la::Vector y0 = la::zeros(2);
  y0(1) = 1.0;
  const auto summary = integ::integrate(s, y0, la::zeros(2), constant_options(0.01, 20.0));
  EXPECT_EQ(summary.status, integ::Status::non_finite);
  EXPECT_NE(summary.message.find("r[1] = inf (DOF 1 of 2) in the step's right-hand side"),
            std::string::npos)
      << summary.message;
}

// A singular mass matrix (initial accelerations) and a singular effective matrix are statuses.
// @req R-INT-6
TEST(TimeIntegration, SingularSystemIsAStatus) {
  const auto zero = flexb::testing::sdof(0.0, 0.0, 0.0);
  const auto s0 = integ::integrate(zero, scalar(1.0), scalar(0.0), constant_options(0.01, 1.0));
  EXPECT_EQ(s0.status, integ::Status::singular_system);
  EXPECT_NE(s0.message.find("Eq. 42"), std::string::npos);
  // M singular only after t = 0.255: the effective matrix S = M + βΔt² K = 0 there.
  const flexb::testing::FunctionSystem s(1, [](const double t, flexb::dyn::SystemMatrices& m) {
    m.M = la::Matrix::Constant(1, 1, t > 0.255 ? 0.0 : 1.0);
    m.C = la::zeros(1, 1);
    m.K = la::zeros(1, 1);
    m.F = la::zeros(1);
  });
  const auto s1 = integ::integrate(s, scalar(1.0), scalar(0.0), constant_options(0.01, 1.0));
  EXPECT_EQ(s1.status, integ::Status::singular_system);
  EXPECT_NEAR(s1.t_reached, 0.25, 1e-9);
  EXPECT_EQ(integ::to_string(s1.status), "stopped: singular system");
}

// A solution with a finite-time singularity (y = 1/(1 − t) ⇒ the error-controlled step must
// shrink without bound) stops with a step-collapse status before t = 1.
// @req R-INT-6
TEST(TimeIntegration, StepCollapseIsAStatus) {
  // ÿ = 2 y³ has the solution y = 1/(1 − t) with y(0) = 1, ẏ(0) = 1. Linear in the state at each
  // instant is required, so K(t) = −2 y*(t)² along the known solution (a linear system whose
  // coefficient blows up at t = 1).
  const flexb::testing::FunctionSystem s(1, [](const double t, flexb::dyn::SystemMatrices& m) {
    const double ys = 1.0 / (1.0 - std::min(t, 1.0 - 1e-300));
    m.M = la::Matrix::Constant(1, 1, 1.0);
    m.C = la::zeros(1, 1);
    m.K = la::Matrix::Constant(1, 1, -2.0 * ys * ys);
    m.F = la::zeros(1);
  });
  integ::Options o;
  o.control = integ::StepControl::error;
  o.tolerance = 1e-6;
  o.t_end = 2.0;
  o.dt = 1e-3;
  o.dt_floor = 1e-9;
  for (const auto control : {integ::StepControl::error, integ::StepControl::jerk}) {
    o.control = control;
    o.jerk_critical = 1e-6;
    for (const double floor : {1e-6, 1e-4}) {
      o.dt_floor = floor;
      double last_t = -1.0;
      double last_y = 0.0;
      const auto summary =
          integ::integrate(s, scalar(1.0), scalar(1.0), o, [&](const integ::Sample& x) {
            last_t = x.state.t;
            last_y = x.state.y(0);
          });
      const std::string what = std::string(integ::to_string(control)) + " floor " +
                               std::to_string(floor);
      // Exactly this status (not non_finite): the step falls below the floor while the state
      // is finite (measured: y ≈ 20 … 1e4 at the stop).
      EXPECT_EQ(summary.status, integ::Status::step_collapse) << what;
      EXPECT_NE(summary.message.find("below the floor"), std::string::npos) << what;
      EXPECT_LT(summary.t_reached, 1.0) << what;
      EXPECT_GT(summary.t_reached, 0.9) << what;
      // The history is kept up to the stop, and it is the solution: the last row is the last
      // accepted state, within 1 % of y = 1/(1 − t) (the local error is controlled, not the
      // global one; measured ≤ 0.2 %).
      EXPECT_EQ(last_t, summary.t_reached) << what;
      EXPECT_EQ(last_y, summary.final_state.y(0)) << what;
      EXPECT_TRUE(flexb::testing::near(last_y, 1.0 / (1.0 - last_t), 0.01)) << what;
    }
  }
}

// The state overflows (ÿ = 10⁴ y grows like e^{100 t}: past 1e308 near t = 7.1 s) from finite
// matrices: the run stops with non_finite at the last finite state, which it keeps.
// @req R-INT-6
TEST(TimeIntegration, OverflowOfTheStateIsNonFinite) {
  const auto s = flexb::testing::sdof(1.0, 0.0, -1e4);
  double last_t = -1.0;
  const auto summary = integ::integrate(s, scalar(1.0), scalar(0.0), constant_options(0.01, 20.0),
                                        [&](const integ::Sample& x) { last_t = x.state.t; });
  EXPECT_EQ(summary.status, integ::Status::non_finite);
  EXPECT_TRUE(summary.final_state.y.allFinite());
  EXPECT_GT(summary.t_reached, 6.0);
  EXPECT_LT(summary.t_reached, 7.2);
  EXPECT_EQ(last_t, summary.t_reached);
}

// Generalised-α's defining property (Chung & Hulbert 1993, Sec. 3): the spectral radius of its
// amplification matrix at ωΔt → ∞ is the chosen ρ∞ — in fact all three eigenvalues tend to −ρ∞.
// The amplification matrix A of x = (y, Δt ẏ, Δt² ÿ) is built column by column from single
// steps of ÿ + y = F(t) from the unit states (F(t_0) sets Ÿ_0 by equilibrium, F = 0 after), at
// ωΔt = 10⁶. Its characteristic polynomial must be (λ + ρ∞)³: tr A = −3ρ∞, Σ principal 2×2
// minors = 3ρ∞², det A = −ρ∞³ (these are smooth in A: error O(1/(ωΔt)), measured < 1e-10;
// bound 1e-8). The spectral radius itself converges like δ^{1/3} for a triple root perturbed by
// δ ~ 1/(ωΔt) (bound 1e-2; measured < 1e-4). Newmark (1/4, 1/2), whose Ÿ_{n+1} follows from
// equilibrium alone, has λ(λ + 1)² there: tr −2, minors 1, det 0, ρ = 1. A wrong α_m or α_f
// (e.g. the two swapped) fails every line.
// @req R-INT-4
TEST(TimeIntegration, GeneralizedAlphaSpectralRadiusAtInfinityIsRhoInfinity) {
  const double h = 1e6;  // ω = 1
  for (const double rho : {0.0, 0.3, 0.8, 1.0}) {
    for (const auto method : {integ::Method::generalized_alpha, integ::Method::newmark}) {
      if (method == integ::Method::newmark && rho != 1.0) {
        continue;  // average acceleration: ρ∞ = 1
      }
      la::Matrix a(3, 3);
      for (la::Index j = 0; j < 3; ++j) {
        const double y0 = j == 0 ? 1.0 : 0.0;
        const double v0 = j == 1 ? 1.0 / h : 0.0;
        const double f0 = (j == 2 ? 1.0 / (h * h) : 0.0) + y0;  // Ÿ_0 = F(0) − y_0
        const flexb::testing::FunctionSystem s(
            1, [f0](const double t, flexb::dyn::SystemMatrices& m) {
              m.M = la::Matrix::Constant(1, 1, 1.0);
              m.C = la::zeros(1, 1);
              m.K = la::Matrix::Constant(1, 1, 1.0);
              m.F = la::Vector::Constant(1, t == 0.0 ? f0 : 0.0);
            });
        integ::Options o = constant_options(h, h);
        o.method = method;
        o.rho_infinity = rho;
        const auto r = integ::integrate(s, scalar(y0), scalar(v0), o);
        ASSERT_EQ(r.steps, 1);
        a(0, j) = r.final_state.y(0);
        a(1, j) = h * r.final_state.v(0);
        a(2, j) = h * h * r.final_state.a(0);
      }
      const double trace = a.trace();
      const double minors = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0) + a(0, 0) * a(2, 2) -
                            a(0, 2) * a(2, 0) + a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
      const double det = la::LuSolver(a).determinant();
      const std::string what = std::string(integ::to_string(method)) + " rho " + std::to_string(rho);
      const bool newmark = method == integ::Method::newmark;
      EXPECT_NEAR(trace, newmark ? -2.0 : -3.0 * rho, 1e-8) << what;
      EXPECT_NEAR(minors, newmark ? 1.0 : 3.0 * rho * rho, 1e-8) << what;
      EXPECT_NEAR(det, newmark ? 0.0 : -rho * rho * rho, 1e-8) << what;
      const la::GeneralEigenResult e = la::general_eigen(a, false);
      ASSERT_EQ(e.status, la::Status::success);
      EXPECT_NEAR(e.eigenvalues.cwiseAbs().maxCoeff(), rho, 1e-2) << what;
    }
  }
}

// Output decimation: rows at t_start, at each output interval and at the end; the observable is
// reported at both ends; memory does not depend on the number of steps (nothing is stored).
// @req R-INT-7
TEST(TimeIntegration, OutputIntervalAndObservable) {
  const auto s = flexb::testing::sdof(1.0, 0.0, 1.0);
  auto o = constant_options(1e-3, 1.0);
  o.output_interval = 0.1;
  std::vector<double> times;
  const auto summary = integ::integrate(
      s, scalar(1.0), scalar(0.0), o, [&](const integ::Sample& x) { times.push_back(x.state.t); },
      [](const integ::State& x) { return 0.5 * x.v(0) * x.v(0) + 0.5 * x.y(0) * x.y(0); });
  ASSERT_EQ(times.size(), 11U);  // t = 0, 0.1, …, 1.0
  EXPECT_NEAR(times[3], 0.3, 1e-9);
  EXPECT_NEAR(times.back(), 1.0, 1e-12);
  EXPECT_EQ(summary.steps, 1000);
  EXPECT_TRUE(flexb::testing::near(summary.observable_start, 0.5, flexb::testing::kRoundOff));
  EXPECT_TRUE(flexb::testing::near(summary.observable_end, 0.5, 1e-10));  // conserved (R-INT-5)
  EXPECT_NEAR(summary.dt_min, 1e-3, 1e-12);
  EXPECT_GE(summary.cpu_seconds, 0.0);
}

// max_rows bounds the rows of a run with output_interval = 0: 1000 constant steps of 1e-3 s with
// max_rows = 10 give t_0, the first step end at or past each k·0.1 s (k = 1 … 10; the tenth is
// the end) — 11 rows, each a step end (dt = 1e-3 s, no interpolation) within one step after its
// grid time; a jerk run (thousands of steps) keeps ≤ max_rows + 2 rows and its last row at t_end;
// max_rows = 0 keeps every step.
// @req R-INT-13
TEST(TimeIntegration, MaxRowsThinsTheRowsOfEveryStep) {
  const auto s = flexb::testing::sdof(1.0, 0.0, 400.0);
  auto o = constant_options(1e-3, 1.0);
  o.max_rows = 10;
  std::vector<double> times;
  std::vector<double> dts;
  const auto rows = [&](const integ::Options& options) {
    times.clear();
    dts.clear();
    return integ::integrate(s, scalar(0.01), scalar(0.0), options, [&](const integ::Sample& x) {
      times.push_back(x.state.t);
      dts.push_back(x.dt);
    });
  };
  const auto constant = rows(o);
  ASSERT_EQ(constant.steps, 1000);
  ASSERT_EQ(times.size(), 11U);
  for (std::size_t k = 1; k < times.size(); ++k) {
    EXPECT_GE(times[k], 0.1 * static_cast<double>(k) - 1e-12) << k;  // round-off of k·0.1
    EXPECT_LT(times[k], 0.1 * static_cast<double>(k) + 1e-3) << k;
    EXPECT_NEAR(dts[k], 1e-3, 1e-15) << k;
  }
  o.control = integ::StepControl::jerk;
  o.dt = 1e-6;
  o.jerk_critical = 1e-12;
  o.max_rows = 50;
  const auto jerk = rows(o);
  ASSERT_GT(jerk.steps, 1000);
  EXPECT_LE(times.size(), 52U);
  EXPECT_GE(times.size(), 50U);  // every cell of 0.02 s holds many steps: one row each
  EXPECT_EQ(times.back(), 1.0);
  EXPECT_EQ(jerk.sink_calls, static_cast<long>(times.size()));
  o.max_rows = 0;
  const auto every = rows(o);
  EXPECT_EQ(times.size(), static_cast<std::size_t>(every.steps) + 1);
}

// History rows on the true output grid: with an output interval Δ the rows are at exactly
// t_0 + kΔ (interpolated within the step that contains each, interpolate() in recorder.hpp),
// whatever the steps. y = cos 3t with a constant step Δt = 0.03 that is not aligned with
// Δ = 0.1: each row agrees with the step-aligned run (Δt = 0.025, four steps per interval,
// rows at step ends) to the two runs' own global errors, bounded by the average-acceleration
// phase error ω³ t Δt² / 12 at t = 1 (ω = 3: 2.3e-3 and 1.4e-3; their sum 3.7e-3 is the bound;
// the Hermite interpolation adds (ωΔt)⁴/384 ≈ 1.7e-6). Rows taken at the first step after
// each kΔ (the rule before) are late by up to 0.03 s and off by up to ω·0.03 = 0.09. The
// adaptive run's rows are on the same grid, and both agree with the exact solution.
// @req R-INT-7 R-INT-9
TEST(TimeIntegration, RowsAreOnTheOutputGridByInterpolation) {
  const double omega = 3.0;
  const auto s = flexb::testing::sdof(1.0, 0.0, omega * omega);
  const auto rows = [&](const integ::Options& o) {
    std::vector<std::pair<double, double>> r;
    const auto summary = integ::integrate(s, scalar(1.0), scalar(0.0), o,
                                          [&](const integ::Sample& x) {
                                            r.emplace_back(x.state.t, x.state.y(0));
                                          });
    EXPECT_EQ(summary.status, integ::Status::completed);
    return r;
  };
  auto o = constant_options(0.025, 1.0);
  o.output_interval = 0.1;
  const auto aligned = rows(o);
  o.dt = 0.03;
  const auto interpolated = rows(o);
  o.control = integ::StepControl::error;
  o.tolerance = 1e-5;
  o.dt = 1e-3;
  const auto adaptive = rows(o);
  ASSERT_EQ(aligned.size(), 11U);
  ASSERT_EQ(interpolated.size(), 11U);
  ASSERT_EQ(adaptive.size(), 11U);
  for (std::size_t k = 0; k < 11; ++k) {
    const double t_k = k == 10 ? 1.0 : 0.0 + static_cast<double>(k) * 0.1;
    EXPECT_EQ(interpolated[k].first, t_k) << k;
    EXPECT_EQ(adaptive[k].first, t_k) << k;
    EXPECT_NEAR(interpolated[k].second, aligned[k].second, 3.7e-3) << "t = " << t_k;
    // Error control at 1e-5 per step: global error ≲ steps · tol (≈ 300 steps: 3e-3).
    EXPECT_NEAR(adaptive[k].second, std::cos(omega * t_k), 3e-3) << "t = " << t_k;
  }
}

// A constant step's times are t_0 + kΔt, not a sum of k steps: over 5·10⁴ steps of 2e-5 s every
// row of a 1e-3 s interval is at exactly t_0 + k·1e-3 (a sum drifts by ulps per step and
// puts rows a step late, or drops them) and the step count is exactly span/Δt.
// @req R-INT-9
TEST(TimeIntegration, ConstantStepTimesAreNotAccumulated) {
  const auto s = flexb::testing::sdof(1.0, 0.0, 1.0);
  auto o = constant_options(2e-5, 1.5);
  o.t_start = 0.5;
  o.output_interval = 1e-3;
  std::vector<double> times;
  const auto summary = integ::integrate(s, scalar(1.0), scalar(0.0), o,
                                        [&](const integ::Sample& x) { times.push_back(x.state.t); });
  EXPECT_EQ(summary.steps, 50000);
  ASSERT_EQ(times.size(), 1001U);
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_EQ(times[k], k == 1000 ? 1.5 : 0.5 + static_cast<double>(k) * 1e-3) << k;
  }
  // Every step's time is t_0 + kΔt (Δ = 0: a row per step).
  o.output_interval = 0.0;
  o.t_end = 0.5 + 1e-3 * 37.0;
  long k = 0;
  bool exact = true;
  (void)integ::integrate(s, scalar(1.0), scalar(0.0), o, [&](const integ::Sample& x) {
    exact = exact && (x.state.t == 0.5 + static_cast<double>(k) * 2e-5 || x.state.t == o.t_end);
    ++k;
  });
  EXPECT_TRUE(exact);
}

// Regression (hard case 1): a constant step that cannot move t must not hang. From t = 1000 s,
// Δt = 1e-14 s is below half the rounding unit of t (1.1e-13 s): the estimate (10¹⁴ steps)
// exceeds max_steps, refused before a step; with the budget raised past the estimate, the
// first step leaves t unchanged — time_stalled, at once. Δt = 1e-300 is refused by the
// estimate. An error-controlled step of 1e-14 s at t = 1000 s stalls the same way.
// @req R-INT-10
TEST(TimeIntegration, StepThatDoesNotAdvanceTimeNeverHangs) {
  const auto s = flexb::testing::sdof(1.0, 0.0, 1.0);
  auto o = constant_options(1e-14, 1001.0);
  o.t_start = 1000.0;
  EXPECT_NEAR(integ::estimated_steps(o), 1e14, 1e3);  // span/Δt in floating point
  const auto refused = integ::integrate(s, scalar(1.0), scalar(0.0), o);
  EXPECT_EQ(refused.status, integ::Status::budget_exceeded);
  EXPECT_EQ(refused.steps, 0);
  EXPECT_NE(refused.message.find("max_steps = 10000000"), std::string::npos) << refused.message;
  o.max_steps = 1'000'000'000'000'000L;
  const auto stalled = integ::integrate(s, scalar(1.0), scalar(0.0), o);
  EXPECT_EQ(stalled.status, integ::Status::time_stalled);
  EXPECT_EQ(stalled.steps, 0);
  EXPECT_EQ(integ::to_string(stalled.status), "stopped: time does not advance");
  o.dt = 1e-300;
  o.t_start = 0.0;
  o.t_end = 1.0;
  o.max_steps = 10'000'000;
  EXPECT_EQ(integ::integrate(s, scalar(1.0), scalar(0.0), o).status,
            integ::Status::budget_exceeded);
  o.control = integ::StepControl::error;
  o.t_start = 1000.0;
  o.t_end = 1001.0;
  o.dt = 1e-14;
  EXPECT_EQ(integ::estimated_steps(o), 0.0);  // adaptive: not known in advance
  EXPECT_EQ(integ::integrate(s, scalar(1.0), scalar(0.0), o).status,
            integ::Status::time_stalled);
}

// The budgets end a run with budget_exceeded, never a hang: max_steps counts step attempts
// (accepted + rejected); max_wall_seconds = 1e-9 s is used up before the first attempt.
// @req R-INT-10
TEST(TimeIntegration, BudgetsEndTheRun) {
  const auto s = flexb::testing::sdof(1.0, 0.0, 1.0);
  auto o = constant_options(1e-3, 1.0);
  o.control = integ::StepControl::jerk;
  o.jerk_critical = 1e-15;  // small steps: thousands of them over 1 s
  o.max_steps = 100;
  const auto r = integ::integrate(s, scalar(1.0), scalar(0.0), o);
  EXPECT_EQ(r.status, integ::Status::budget_exceeded);
  EXPECT_EQ(r.steps + r.rejected, 100);
  EXPECT_GT(r.last_dt, 0.0);  // the step that reached the last state (no nan in the last row)
  EXPECT_EQ(integ::to_string(r.status), "stopped: budget exceeded");
  o.max_steps = 10'000'000;
  o.max_wall_seconds = 1e-9;
  const auto w = integ::integrate(s, scalar(1.0), scalar(0.0), o);
  EXPECT_EQ(w.status, integ::Status::budget_exceeded);
  EXPECT_NE(w.message.find("max_wall_seconds"), std::string::npos) << w.message;
}

// A growth bound the caller sets: ÿ = y grows like cosh t; max_growth = 100 stops the run with
// growth_bound_exceeded at the first step past cosh t = 100 (t = 5.3 s, within one step 0.01 s);
// without a bound the same run completes (growth is physics, R-INT-6).
// @req R-INT-10
TEST(TimeIntegration, GrowthBoundEndsTheRun) {
  const auto s = flexb::testing::sdof(1.0, 0.0, -1.0);
  auto o = constant_options(0.01, 10.0);
  o.max_growth = 100.0;
  const auto r = integ::integrate(s, scalar(1.0), scalar(0.0), o);
  EXPECT_EQ(r.status, integ::Status::growth_bound_exceeded);
  EXPECT_NEAR(r.t_reached, std::acosh(100.0), 0.011);
  EXPECT_EQ(integ::to_string(r.status), "stopped: growth bound exceeded");
  o.max_growth = 0.0;
  EXPECT_EQ(integ::integrate(s, scalar(1.0), scalar(0.0), o).status, integ::Status::completed);
}

// A growing solution keeps its jerk step: ÿ = 100 y from y = 0.01 grows like cosh 10t, by
// cosh 30 = 5.3e12 over 3 s. With J_cr relative to ‖Y‖∞ above jerk_scale = 1 the step settles at
// λΔt = J_cr^{1/3} = 0.022 (about 1.3e3 steps); with the thesis's absolute J_cr
// (jerk_scale = +inf) J_n = λ³yΔt³ ≤ J_cr shrinks the step as y^{-1/3} (to 5e-7 s at y = 1e11)
// and the same run uses up a budget of 5000 steps before t = 3 s. The growth is cosh 30 to 1 %:
// Newmark's relative error in the growth rate is (λΔt)²/12 per unit λt; while y < 1 the absolute
// J_cr = 1e-5 allows λΔt = (J_cr/y)^{1/3} ≤ 0.1 (the first 4.6 e-folds, ≤ 4e-3), after it
// λΔt = 0.022 (4e-5 per e-fold, 1e-3 over the rest); measured 4.0e-3 and 1261 steps.
// @req R-INT-12
TEST(TimeIntegration, JerkRuleKeepsTheStepOfAGrowingSolution) {
  const auto s = flexb::testing::sdof(1.0, 0.0, -100.0);
  integ::Options o;
  o.control = integ::StepControl::jerk;
  o.dt = 1e-6;
  o.t_end = 3.0;
  o.jerk_critical = 1e-5;
  o.max_steps = 5000;
  const auto r = integ::integrate(s, scalar(0.01), scalar(0.0), o);
  ASSERT_EQ(r.status, integ::Status::completed) << r.message;
  EXPECT_LT(r.steps, 2000);
  EXPECT_TRUE(flexb::testing::near(r.growth, std::cosh(30.0), 0.01)) << r.growth;
  EXPECT_GT(r.dt_min_after_start, 1e-3);  // λΔt ≥ 0.01 throughout: the step did not shrink
  o.jerk_scale = HUGE_VAL;  // the absolute rule of App. C II
  const auto absolute = integ::integrate(s, scalar(0.01), scalar(0.0), o);
  EXPECT_EQ(absolute.status, integ::Status::budget_exceeded);
  EXPECT_LT(absolute.t_reached, 3.0);
  // Below the scale the rule is the thesis's: a state of 0.01 never reaches it, so the step
  // sequence with jerk_scale = 1 and +inf agree step by step on a bounded solution.
  const auto bounded = flexb::testing::sdof(1.0, 0.0, 100.0);
  o.max_steps = 10'000'000;
  o.t_end = 1.0;
  const auto absolute_rule = integ::integrate(bounded, scalar(0.01), scalar(0.0), o);
  o.jerk_scale = 1.0;
  const auto scaled_rule = integ::integrate(bounded, scalar(0.01), scalar(0.0), o);
  EXPECT_GT(scaled_rule.steps, 50);  // measured 83
  EXPECT_EQ(scaled_rule.steps, absolute_rule.steps);
  EXPECT_EQ(scaled_rule.dt_min, absolute_rule.dt_min);
  EXPECT_EQ(scaled_rule.final_state.y(0), absolute_rule.final_state.y(0));
}

// The last step is shortened to land on t_end; it does not count as Δt_min.
// @req R-INT-7
TEST(TimeIntegration, LastStepLandsOnEnd) {
  const auto s = flexb::testing::sdof(1.0, 0.0, 1.0);
  const auto summary = integ::integrate(s, scalar(1.0), scalar(0.0), constant_options(0.3, 1.0));
  EXPECT_EQ(summary.steps, 4);
  EXPECT_NEAR(summary.t_reached, 1.0, 1e-15);
  EXPECT_NEAR(summary.dt_min, 0.3, 1e-15);
  const auto one = integ::integrate(s, scalar(1.0), scalar(0.0), constant_options(5.0, 1.0));
  EXPECT_EQ(one.steps, 1);
  EXPECT_NEAR(one.dt_min, 1.0, 1e-15);
  EXPECT_EQ(one.growth, 1.0);
  const auto zero = integ::integrate(s, scalar(0.0), scalar(0.0), constant_options(0.5, 1.0));
  EXPECT_EQ(zero.growth, 0.0);  // Y(t_start) = 0: no growth ratio
  EXPECT_EQ(zero.error_estimate, 0.0);
}

// Contract violations name the option and its value.
// @req R-INT-8
TEST(TimeIntegration, InvalidOptionsThrow) {
  using flexb::testing::throws_with;
  const auto s = flexb::testing::sdof(1.0, 0.0, 1.0);
  const auto run = [&](const integ::Options& o) {
    (void)integ::integrate(s, scalar(1.0), scalar(0.0), o);
  };
  integ::Options o;
  o.newmark_alpha = 0.6;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "newmark_alpha = 0.6"));
  o = {};
  o.newmark_delta = 0.4;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "newmark_delta"));
  o = {};
  o.rho_infinity = 1.5;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "rho_infinity"));
  o = {};
  o.t_end = -1.0;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "t_end"));
  o = {};
  o.dt = 0.0;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "dt = 0"));
  o = {};
  o.jerk_critical = -1.0;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "jerk_critical"));
  o = {};
  o.max_rows = -1;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "max_rows = -1"));
  o = {};
  o.jerk_scale = 0.0;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "jerk_scale = 0"));
  o.jerk_scale = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "jerk_scale"));
  o = {};
  o.max_factor = 0.5;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "max_factor"));
  o = {};
  o.tolerance = 0.0;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "tolerance"));
  o = {};
  o.output_interval = -1.0;
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>([&] { run(o); }, "output_interval"));
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)integ::integrate(s, la::zeros(2), scalar(0.0), integ::Options{}); },
      "y0.size()"));
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)integ::integrate(s, scalar(NAN), scalar(0.0), integ::Options{}); }, "y0"));
  EXPECT_TRUE(throws_with<flexb::InvalidArgument>(
      [&] { (void)integ::integrate(s, scalar(0.0), la::zeros(3), integ::Options{}); },
      "v0.size()"));
  EXPECT_EQ(integ::to_string(integ::Method::generalized_alpha), "generalized-alpha");
  EXPECT_EQ(integ::to_string(integ::StepControl::error), "error");
  EXPECT_EQ(integ::to_string(integ::StepControl::jerk), "jerk");
  EXPECT_EQ(integ::to_string(integ::Status::step_collapse), "stopped: step collapse");
}
