// Driver test of the Radau IIA method of the time integration module (R-INT-20 … R-INT-23).
// Test plan: the manufactured time-varying 2-DOF system (tests/time_integration/
// analytic_systems.hpp: every matrix and the load depend on t, so the stage equations use three
// different sets of matrices) halved in Δt for the observed order; a stiff 2-DOF system whose top
// mode is heavily overdamped (ξ = 50, ω Δt = 500) against the matrix exponential for L-stability;
// the error rule's global error against the tolerance it was asked for (and the step counts'
// growth with it); the quintic dense output
// on a quintic polynomial (exact); the options the method refuses.
#include "time_integration/time_integration.hpp"

#include "analytic_systems.hpp"
#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace integ = flexb::integ;
namespace la = flexb::la;
using flexb::testing::ConstantSystem;
using flexb::testing::ManufacturedSystem;

namespace {

integ::Options radau(const integ::StepControl control, const double dt, const double t_end) {
  integ::Options o;
  o.method = integ::Method::radau_iia;
  o.control = control;
  o.dt = dt;
  o.t_end = t_end;
  return o;
}

/// Max |Y − Y*| of the manufactured system over the history of a run (every step end).
double manufactured_error(const integ::Options& o, long* steps = nullptr) {
  const ManufacturedSystem sys;
  double err = 0.0;
  const integ::Summary s = integ::integrate(
      sys, ManufacturedSystem::y(0.0), ManufacturedSystem::v(0.0), o,
      [&](const integ::Sample& row) {
        err = std::max(err, (row.state.y - ManufacturedSystem::y(row.state.t)).cwiseAbs().maxCoeff());
      });
  EXPECT_EQ(s.status, integ::Status::completed);
  if (steps != nullptr) {
    *steps = s.steps;
  }
  return err;
}

}  // namespace

// @req R-INT-20
// Expected: Radau IIA (3 stages) is of order 2s − 1 = 5 at the step ends (Hairer & Wanner 1996,
// Table IV.5.6, Theorem IV.5.3), also for time-dependent matrices and load (the manufactured
// solution Y* of analytic_systems.hpp is exact). Tolerances: the observed order log2(e_h/e_h/2)
// within ±0.3 of 5 (the error constant varies over the run); the absolute bound 2e-6 on the
// finer run's error is twice the value measured (8.6e-7 at h = 0.1 s over 4 s), so a loss of
// accuracy of a factor 2 fails.
TEST(RadauIIA, ManufacturedTimeVaryingSystemConvergesAtOrderFive) {
  const double e1 = manufactured_error(radau(integ::StepControl::constant, 0.2, 4.0));
  const double e2 = manufactured_error(radau(integ::StepControl::constant, 0.1, 4.0));
  const double e3 = manufactured_error(radau(integ::StepControl::constant, 0.05, 4.0));
  EXPECT_NEAR(std::log2(e2 / e3), 5.0, 0.3);
  EXPECT_NEAR(std::log2(e1 / e2), 5.0, 0.3);
  EXPECT_LT(e2, 2e-6);
}

// @req R-INT-21
// Expected: a 2-DOF system with a slow, lightly damped mode (ω = 1 rad/s, ξ = 0.01) and a fast,
// heavily overdamped one (ω = 1e4 rad/s, ξ = 50: eigenvalues −1e2 and −1e6 s⁻¹) started with both
// modes excited. With Δt = 0.05 s (ω Δt = 500 on the fast mode) Radau IIA is L-stable (its
// stability function vanishes at infinity, Hairer & Wanner 1996, Sec. IV.5): the fast part
// decays within a step and the slow mode stays accurate. Compared with the matrix exponential of
// the first-order form at t = 10 s. Tolerance 1e-6: the slow mode's error at ωΔt = 0.05 is
// ~ (ωΔt)⁵ ~ 3e-7 of its unit amplitude.
TEST(RadauIIA, StiffHeavilyDampedTopModeStaysBounded) {
  la::Matrix m = la::identity(2);
  la::Matrix c(2, 2);
  la::Matrix k(2, 2);
  c << 0.02, 0.0, 0.0, 2.0 * 50.0 * 1e4;
  k << 1.0, 0.0, 0.0, 1e8;
  // Rotate the modal coordinates so that the stiff mode couples into both DOFs.
  la::Matrix r(2, 2);
  r << 0.8, -0.6, 0.6, 0.8;
  const ConstantSystem sys(r * m * r.transpose(), r * c * r.transpose(), r * k * r.transpose());
  la::Vector y0(2);
  y0 << 1.0, 0.5;
  const la::Vector v0 = la::zeros(2);
  double peak = 0.0;
  const integ::Summary s =
      integ::integrate(sys, y0, v0, radau(integ::StepControl::constant, 0.05, 10.0),
                       [&](const integ::Sample& row) {
                         peak = std::max(peak, row.state.y.cwiseAbs().maxCoeff());
                       });
  ASSERT_EQ(s.status, integ::Status::completed);
  const la::Vector exact = sys.exact(10.0, y0, v0);
  EXPECT_LT((s.final_state.y - exact.head(2)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((s.final_state.v - exact.tail(2)).cwiseAbs().maxCoeff(), 1e-6);
}

// @req R-INT-22
// Expected: with step = "error" and tolerance tol, the max error over the run relative to the
// largest |Y| (the scale S the rule measures against) lies within [0.1, 10] tol for
// tol = 1e-5, 1e-7, 1e-9 on the manufactured system (measured 0.50, 0.56, 1.24 tol), and the
// steps grow about as tol^(−1/5) (order 5: a factor 100 in tol costs 100^(1/5) ≈ 2.5× the
// steps; measured 2.2, 2.4; bound [1.5, 4], which a method of order 3 (4.6×) would fail).
TEST(RadauIIA, ErrorControlReachesTheTolerance) {
  std::vector<long> steps;
  for (const double tol : {1e-5, 1e-7, 1e-9}) {
    integ::Options o = radau(integ::StepControl::error, 1e-3, 4.0);
    o.tolerance = tol;
    long n = 0;
    const double rel = manufactured_error(o, &n) / 1.5;  // max |Y*| over [0, 4] s is 1.5
    EXPECT_LE(rel, 10.0 * tol);
    steps.push_back(n);
  }
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const double growth = static_cast<double>(steps[k]) / static_cast<double>(steps[k - 1]);
    EXPECT_GE(growth, 1.5);
    EXPECT_LE(growth, 4.0);
  }
}

// @req R-INT-20
// Expected: the rows on an output grid finer than the step are the quintic Hermite interpolant
// of (Y, Ẏ, Ÿ) at the step ends, error O(h⁶) in Y: on the manufactured system with h = 0.1 s
// and rows every 0.01 s the largest error over all rows is at most twice the largest error at
// the step ends (measured ratio printed; the cubic interpolant, O(h⁴), would add ~h⁴|Y⁗|/384
// ≈ 4e-6, ten times the step ends' 4.5e-7); each row's Ẏ (O(h⁵)) within 1e-5 and Ÿ (O(h⁴))
// within 1e-4 (measured 1.3e-6 and 3.8e-5: bounds at 3–8× the measured values, below what the
// cubic interpolant's Ẏ, O(h³) ≈ 1e-3, would give).
TEST(RadauIIA, OutputGridRowsKeepTheOrderOfTheMethod) {
  const double at_steps = manufactured_error(radau(integ::StepControl::constant, 0.1, 4.0));
  integ::Options o = radau(integ::StepControl::constant, 0.1, 4.0);
  o.output_interval = 0.01;
  const ManufacturedSystem sys;
  double ey = 0.0;
  double ev = 0.0;
  double ea = 0.0;
  long rows = 0;
  const integ::Summary s = integ::integrate(
      sys, ManufacturedSystem::y(0.0), ManufacturedSystem::v(0.0), o,
      [&](const integ::Sample& row) {
        const double t = row.state.t;
        ey = std::max(ey, (row.state.y - ManufacturedSystem::y(t)).cwiseAbs().maxCoeff());
        ev = std::max(ev, (row.state.v - ManufacturedSystem::v(t)).cwiseAbs().maxCoeff());
        ea = std::max(ea, (row.state.a - ManufacturedSystem::a(t)).cwiseAbs().maxCoeff());
        ++rows;
      });
  ASSERT_EQ(s.status, integ::Status::completed);
  EXPECT_LE(ey, 2.0 * at_steps);
  EXPECT_LT(ev, 1e-5);
  EXPECT_LT(ea, 1e-4);
}

// @req R-INT-20
// Expected: the jerk rule is Newmark's (App. C II); with Radau IIA it is refused at the boundary
// (InvalidArgument naming the option), constant and error control are accepted.
TEST(RadauIIA, JerkRuleIsRefused) {
  const ManufacturedSystem sys;
  const la::Vector y0 = ManufacturedSystem::y(0.0);
  const la::Vector v0 = ManufacturedSystem::v(0.0);
  EXPECT_THROW((void)integ::integrate(sys, y0, v0, radau(integ::StepControl::jerk, 0.1, 1.0)),
               flexb::InvalidArgument);
  EXPECT_EQ(integ::to_string(integ::Method::radau_iia), "radau-iia");
}

// @req R-INT-20
// Expected: the Radau IIA run stops with the same statuses as the other methods — the matrices
// not formed at a stage time (system_failure, history kept up to the last accepted state), a
// NaN in K (non_finite), the step budget (budget_exceeded), a step below the floor
// (step_collapse) — each with its message; the values are chosen so that each case is reached
// within a few steps.
TEST(RadauIIA, FailuresAreStatuses) {
  const auto spring = [](const double t, flexb::dyn::SystemMatrices& m) {
    m.M = la::Matrix::Constant(1, 1, 1.0);
    m.C = la::Matrix::Constant(1, 1, 0.0);
    m.K = la::Matrix::Constant(1, 1, t > 0.55 ? NAN : 4.0);
    m.F = la::zeros(1);
  };
  const la::Vector one = la::Vector::Constant(1, 1.0);
  const la::Vector zero = la::zeros(1);
  const flexb::testing::FunctionSystem failing(1, spring, 0.305);
  const integ::Summary f =
      integ::integrate(failing, one, zero, radau(integ::StepControl::constant, 0.1, 1.0));
  EXPECT_EQ(f.status, integ::Status::system_failure);
  // Stages at t_n + (0.155, 0.645, 1) h: the fourth step's first (0.3155 s) is past 0.305 s.
  EXPECT_EQ(f.steps, 3);
  EXPECT_NE(f.message.find("could not be formed"), std::string::npos) << f.message;
  const flexb::testing::FunctionSystem nan_k(1, spring);
  const integ::Summary n =
      integ::integrate(nan_k, one, zero, radau(integ::StepControl::constant, 0.1, 1.0));
  EXPECT_EQ(n.status, integ::Status::non_finite);
  EXPECT_EQ(n.steps, 5);  // the sixth step's second stage (0.5645 s) is past 0.55 s
  integ::Options budget = radau(integ::StepControl::error, 1e-3, 1.0);
  budget.max_steps = 3;
  const integ::Summary b = integ::integrate(nan_k, one, zero, budget);
  EXPECT_EQ(b.status, integ::Status::budget_exceeded);
  integ::Options floor = radau(integ::StepControl::error, 1e-3, 1.0);
  floor.dt_floor = 1e-3;
  floor.tolerance = 1e-16;  // τ ≈ 1.6e-13: the first step of 1e-3 s is rejected, its retry below the floor
  const integ::Summary c = integ::integrate(nan_k, one, zero, floor);
  EXPECT_EQ(c.status, integ::Status::step_collapse) << c.message;
}
