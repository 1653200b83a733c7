// Driver test of the peer solvers (interfaces/peer_solvers.md, test plan): SUNDIALS CVODE and
// IDA on a damped two-DOF oscillator whose solution is known in closed form, the input checks,
// and, in a build without SUNDIALS, the message that says so.
#include "peer_solvers/peer_solvers.hpp"

#include "contracts/contracts.hpp"
#include "dynamic_equations/system.hpp"
#include "linear_algebra/linear_algebra.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <string>
#include <vector>

namespace peer = flexb::peer;
namespace la = flexb::la;

namespace {

constexpr double kOmega = 10.0;  // rad/s, the undamped frequency of each DOF
constexpr double kZeta = 0.05;   // damping ratio

/// Two uncoupled DOFs M = diag(1, 2), K = ω² M, C = 2ζω M: each y_i(t) = e^{−ζωt}(cos ω_d t +
/// ζω/ω_d sin ω_d t) y_i(0) from rest, ω_d = ω√(1 − ζ²).
class Oscillator final : public flexb::dyn::SecondOrderSystem {
public:
  [[nodiscard]] la::Index n_dofs() const override { return 2; }
  [[nodiscard]] flexb::dyn::FormResult matrices(const double /*t*/,
                                                flexb::dyn::SystemMatrices& out) const override {
    out.M = la::zeros(2, 2);
    out.M(0, 0) = 1.0;
    out.M(1, 1) = 2.0;
    out.K = kOmega * kOmega * out.M;
    out.C = 2.0 * kZeta * kOmega * out.M;
    out.F = la::zeros(2);
    return {};
  }
};

/// The oscillator whose matrices cannot be formed after t = 0.1 s (a failed sub-problem), or
/// that throws there (a violated pre-condition), or whose M is singular from the start.
class FailingOscillator final : public flexb::dyn::SecondOrderSystem {
public:
  enum class Mode { status, exception, singular_mass };
  explicit FailingOscillator(const Mode mode) : mode_(mode) {}
  [[nodiscard]] la::Index n_dofs() const override { return 2; }
  [[nodiscard]] flexb::dyn::FormResult matrices(const double t,
                                                flexb::dyn::SystemMatrices& out) const override {
    const Oscillator good;
    (void)good.matrices(t, out);
    if (mode_ == Mode::singular_mass) {
      out.M(1, 1) = 0.0;
    }
    if (t > 0.1 && mode_ == Mode::status) {
      return {flexb::dyn::FormStatus::numerical_failure, "the test's failure"};
    }
    if (t > 0.1 && mode_ == Mode::exception) {
      throw flexb::InvalidArgument("FailingOscillator", "t", std::to_string(t), "t <= 0.1 s");
    }
    return {};
  }

private:
  Mode mode_;
};

#if FLEXB_TEST_PEERS  // the runs need the library
double exact(const double t, const double y0) {
  const double wd = kOmega * std::sqrt(1.0 - kZeta * kZeta);
  return std::exp(-kZeta * kOmega * t) *
         (std::cos(wd * t) + kZeta * kOmega / wd * std::sin(wd * t)) * y0;
}

/// The max error of both DOFs on the output grid, and the summary.
struct OscillatorRun {
  peer::Summary summary;
  double error = 0.0;
  int outputs = 0;
};

OscillatorRun run_oscillator(const peer::Solver solver, const double tol) {
  const Oscillator sys;
  la::Vector y0(2);
  y0 << 1.0, -0.5;
  peer::Options o;
  o.solver = solver;
  o.t_end = 2.0;
  o.relative_tolerance = tol;
  o.absolute_tolerance_y = tol;
  o.absolute_tolerance_v = tol * kOmega;
  std::vector<double> grid;
  for (int k = 0; k <= 100; ++k) {
    grid.push_back(0.02 * k);
  }
  grid.back() = 2.0;
  OscillatorRun r;
  r.summary = peer::integrate(sys, y0, la::zeros(2), o, grid,
                              [&](const double t, const la::Vector& y, const la::Vector&) {
                                r.error = std::max({r.error, std::abs(y(0) - exact(t, 1.0)),
                                                    std::abs(y(1) - exact(t, -0.5))});
                                ++r.outputs;
                              });
  return r;
}

#endif

}  // namespace

#if FLEXB_TEST_PEERS  // built with SUNDIALS
// @req R-ACC-5
// CVODE (BDF) and IDA on the damped oscillator (exact solution above), 2 s (about 3 periods),
// rtol = atol = 1e-4, 1e-6, 1e-8: each run completes, calls the sink at all 101 output times,
// and its max error falls with the tolerance (by at least 10× per factor 100: a BDF code's
// global error follows its local tolerance roughly proportionally; measured CVODE 57×, 80×,
// IDA 31×, 66×) and stays below 100 × tol (the global error over three periods accumulates
// the local errors of a few hundred steps; measured CVODE 25, 43, 54 × tol, IDA 8, 25, 38).
TEST(PeerSolvers, ErrorFallsWithTheTolerance) {
  for (const peer::Solver s : peer::all_solvers()) {
    double previous = HUGE_VAL;
    for (const double tol : {1e-4, 1e-6, 1e-8}) {
      const OscillatorRun r = run_oscillator(s, tol);
      ASSERT_EQ(r.summary.status, peer::Status::completed) << r.summary.message;
      EXPECT_EQ(r.outputs, 101);
      EXPECT_GT(r.summary.steps, 0);
      EXPECT_GT(r.summary.formations, 0);
      EXPECT_GT(r.summary.dt_max, 0.0);
      EXPECT_NEAR(r.summary.t_reached, 2.0, 1e-12);
      EXPECT_LT(r.error, 100.0 * tol) << peer::to_string(s) << " tol " << tol;
      EXPECT_LT(r.error, previous / 10.0) << peer::to_string(s) << " tol " << tol;
      previous = r.error;
    }
  }
}
#endif

// @req R-ACC-5
// The library's version is named; the names of the solvers and statuses are stable; a run
// with a tiny step budget stops with budget_exceeded and says so.
TEST(PeerSolvers, NamesAndBudget) {
  EXPECT_EQ(peer::to_string(peer::Solver::cvode_bdf), "cvode-bdf");
  EXPECT_EQ(peer::solver_from_string("ida"), peer::Solver::ida);
  EXPECT_FALSE(peer::solver_from_string("lsoda").has_value());
  EXPECT_EQ(peer::to_string(peer::Status::budget_exceeded), "budget-exceeded");
#if FLEXB_TEST_PEERS  // built with SUNDIALS
  ASSERT_TRUE(peer::available());
  EXPECT_EQ(peer::description().rfind("SUNDIALS 6.", 0), 0U) << peer::description();
  const Oscillator sys;
  peer::Options o;
  o.max_steps = 3;
  const peer::Summary s = peer::integrate(sys, la::Vector::Ones(2), la::zeros(2), o, {}, {});
  EXPECT_EQ(s.status, peer::Status::budget_exceeded);
  EXPECT_NE(s.message.find("max_steps = 3"), std::string::npos) << s.message;
#else
  EXPECT_FALSE(peer::available());
#endif
}

#if !FLEXB_TEST_PEERS  // built without SUNDIALS
// @req R-ACC-5
// A build without SUNDIALS (CMake -DFLEXB_WITH_SUNDIALS=OFF, or libsundials-dev absent): the
// description names the missing package, and a run returns unavailable with that message.
TEST(PeerSolvers, WithoutTheLibraryTheRunSaysSo) {
  EXPECT_NE(peer::description().find("libsundials-dev"), std::string::npos);
  const Oscillator sys;
  const peer::Summary s = peer::integrate(sys, la::Vector::Ones(2), la::zeros(2), {}, {}, {});
  EXPECT_EQ(s.status, peer::Status::unavailable);
  EXPECT_EQ(s.message, peer::description());
}
#endif

// @req R-ACC-5
// Every pre-condition of check_run throws InvalidArgument naming the value.
TEST(PeerSolvers, RunIsCheckedAtTheBoundary) {
  const Oscillator sys;
  const la::Vector y = la::Vector::Ones(2);
  const la::Vector v = la::zeros(2);
  const auto refused = [&](const peer::Options& o, const la::Vector& y0,
                           const std::vector<double>& times, const std::string& name) {
    try {
      peer::check_run(sys, y0, v, o, times);
    } catch (const flexb::InvalidArgument& e) {
      return std::string(e.what()).find(name) != std::string::npos
                 ? ::testing::AssertionSuccess()
                 : ::testing::AssertionFailure() << e.what();
    }
    return ::testing::AssertionFailure() << "accepted (" << name << ")";
  };
  const peer::Options ok;
  EXPECT_TRUE(refused(ok, la::Vector::Ones(3), {}, "y0.size()"));
  peer::Options o = ok;
  o.t_end = 0.0;
  EXPECT_TRUE(refused(o, y, {}, "t_end"));
  o = ok;
  o.relative_tolerance = 0.0;
  EXPECT_TRUE(refused(o, y, {}, "relative_tolerance"));
  o = ok;
  o.absolute_tolerance_y = 0.0;
  EXPECT_TRUE(refused(o, y, {}, "absolute_tolerance_y"));
  o = ok;
  o.absolute_tolerance_v = -1.0;
  EXPECT_TRUE(refused(o, y, {}, "absolute_tolerance_v"));
  o = ok;
  o.max_steps = 0;
  EXPECT_TRUE(refused(o, y, {}, "max_steps"));
  o = ok;
  o.initial_dt = -1.0;
  EXPECT_TRUE(refused(o, y, {}, "initial_dt"));
  EXPECT_TRUE(refused(ok, y, {0.5, 0.4}, "output_times[1]"));
  EXPECT_TRUE(refused(ok, y, {1.5}, "output_times[0]"));
  EXPECT_NO_THROW(peer::check_run(sys, y, v, ok, std::vector<double>{0.0, 0.5, 1.0}));
}

#if FLEXB_TEST_PEERS  // built with SUNDIALS
// @req R-ACC-5
// A failure of the system is a status, never an exception through the library: matrices that
// cannot be formed after 0.1 s, a pre-condition violated there (InvalidArgument inside the
// callback) and a singular M at the start each end the run of both solvers with
// system_failure, its message naming the cause; the output times before 0.1 s were delivered.
TEST(PeerSolvers, SystemFailuresAreStatuses) {
  using Mode = FailingOscillator::Mode;
  const std::vector<double> grid{0.0, 0.05, 0.5};
  for (const peer::Solver solver : peer::all_solvers()) {
    for (const auto& [mode, cause] : {std::pair{Mode::status, "the test's failure"},
                                      std::pair{Mode::exception, "t <= 0.1 s"},
                                      std::pair{Mode::singular_mass, "numerically singular"}}) {
      const FailingOscillator sys(mode);
      peer::Options o;
      o.solver = solver;
      int outputs = 0;
      const peer::Summary s = peer::integrate(
          sys, la::Vector::Ones(2), la::zeros(2), o, grid,
          [&](double, const la::Vector&, const la::Vector&) { ++outputs; });
      EXPECT_EQ(s.status, peer::Status::system_failure) << peer::to_string(solver) << " " << cause;
      EXPECT_NE(s.message.find(cause), std::string::npos) << s.message;
      EXPECT_EQ(outputs, mode == Mode::singular_mass ? 1 : 2) << s.message;
    }
  }
}
#endif
