// Allocation test of the time-stepping loop (NFR-INT-3): this executable links the
// allocation-counting operator new of tests/support (allocation_counter.hpp), so a test can assert
// that a step — forming M, C, K at t + Δt, the effective matrix, its factorisation, the solve,
// the update and the step control — allocates nothing: a run of 2N steps makes exactly as many
// allocations as a run of N steps (the per-run set-up is the same).
#include "allocation_counter.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb_test_support.hpp"
#include "step_test_beam.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "time_integration/time_integration.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace {

namespace integ = flexb::integ;

using flexb::testing::step_test_beam;

/// Allocations of one run ending at t_end.
long allocations(const flexb::dyn::BeamSystem& sys, integ::Options o, const double t_end) {
  o.t_end = o.t_start + t_end;
  flexb::la::Vector y0 = flexb::la::zeros(sys.n_dofs());
  y0(sys.n_dofs() - 2) = 0.024;
  const flexb::la::Vector v0 = flexb::la::zeros(sys.n_dofs());
  long steps = 0;
  const long before = flexb::testing::allocation_count();
  const integ::Summary s = integ::integrate(sys, y0, v0, o, [&](const integ::Sample&) { ++steps; });
  const long after = flexb::testing::allocation_count();
  EXPECT_EQ(s.status, integ::Status::completed);
  EXPECT_GE(steps, 10);
  return after - before;
}

}  // namespace

// Newmark and generalised-α, constant and jerk/error-controlled steps, damped and undamped on
// 4 elements (dense matrices); on 16 (32 DOFs: the matrices in band storage, NFR-INT-4)
// undamped, constant and error-controlled steps at a loose tolerance (1e-1: about 200 steps;
// the jerk rule and 1e-4 take thousands on this mesh, seconds under the sanitizers, and
// add no path: the error rule already takes the banded energy measure, and C_p enters through
// the same element matrices): the number of allocations does not depend on the number of
// steps (exact).
// @req NFR-INT-3 NFR-INT-4
TEST(StepAllocations, AStepAllocatesNothing) {
  for (const auto& [damped, elements] :
       {std::pair{false, 4}, std::pair{true, 4}, std::pair{false, 16}}) {
    const flexb::dyn::BeamSystem sys =
        step_test_beam(damped, flexb::kin::polynomial(0.525, -0.1145, 0.0), elements);
    for (const auto method : {integ::Method::newmark, integ::Method::generalized_alpha}) {
      for (const auto control :
           {integ::StepControl::constant, integ::StepControl::jerk, integ::StepControl::error}) {
        const bool fine = elements > 4;
        if (fine && control == integ::StepControl::jerk) {
          continue;
        }
        const integ::Options o =
            flexb::testing::step_test_options(method, control, 1e-4, fine ? 1e-1 : 1e-4, 1e-5);
        // Short runs (≥ 10 steps each, asserted): the count is exact, so a few steps suffice,
        // and the test stays fast in the coverage and ASan builds.
        const long n = allocations(sys, o, 0.001);
        const long two_n = allocations(sys, o, 0.002);
        EXPECT_EQ(two_n, n) << integ::to_string(method) << " " << integ::to_string(control)
                            << (damped ? " damped" : "") << ", " << elements << " elements";
      }
    }
  }
}

/// Every axial profile (4.3), (4.4) with and without hold (6.66), (4.8), (4.16): L, L̇, L̈, L⃛ and
/// their pre-condition checks at a time in the profile's domain.
std::vector<std::pair<const char*, flexb::kin::AxialProfile>> every_profile() {
  return {{"polynomial", flexb::kin::polynomial(0.525, -0.1145, 0.0)},
          {"smooth-ramp", flexb::kin::smooth_ramp(0.525, 0.2, 0.5, false)},
          {"smooth-ramp hold", flexb::kin::smooth_ramp(0.525, 0.2, 0.5, true)},
          {"parabolic", flexb::kin::parabolic(0.5)},
          {"perturbed", flexb::kin::perturbed(0.525, 0.05, 0.0133, 79.08)}};
}

// Evaluating any profile allocates nothing (its checks build their message only on failure),
// and neither does a time step of a beam driven by it: exact counts.
// @req NFR-INT-3
TEST(StepAllocations, EveryProfileAndItsStepAllocateNothing) {
  for (const auto& [name, profile] : every_profile()) {
    const long before = flexb::testing::allocation_count();
    double sum = 0.0;
    for (int i = 1; i <= 100; ++i) {
      const flexb::kin::AxialState a = profile.at(0.01 * i);
      sum += a.L + a.L_dot + a.L_ddot + a.L_dddot;
    }
    EXPECT_EQ(flexb::testing::allocation_count(), before) << name;
    EXPECT_TRUE(std::isfinite(sum)) << name;
    const flexb::dyn::BeamSystem sys = step_test_beam(false, profile);
    integ::Options o;
    o.dt = 1e-4;
    o.t_start = 0.1;  // inside every profile's domain (the parabolic one needs t > 0)
    const long n = allocations(sys, o, 0.001);
    const long two_n = allocations(sys, o, 0.002);
    EXPECT_EQ(two_n, n) << name;
  }
}
