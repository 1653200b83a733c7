// Allocation test of the time-stepping loop (NFR-INT-3): this executable replaces the global
// operator new to count calls (the approach of tests/dynamic_equations), so a test can assert
// that a step — forming M, C, K at t + Δt, the effective matrix, its factorisation, the solve,
// the update and the step control — allocates nothing: a run of 2N steps makes exactly as many
// allocations as a run of N steps (the per-run set-up is the same).
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb_test_support.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "time_integration/time_integration.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// The replacement pair must hand malloc'ed storage to free; GCC 12 at -O1 flags the free in the
// replaced operator delete as "mismatched", a false positive for replacement allocation
// functions, silenced for these definitions only (as in tests/dynamic_equations).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(const std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t /*size*/) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

namespace integ = flexb::integ;

/// Test case 1's beam (Table 4.1 profile L = 0.525 − 0.1145 t, root force, 4 elements), with or
/// without Yuh–Young's damping.
flexb::dyn::BeamSystem beam(const bool damped) {
  flexb::db::ModelSpec spec = flexb::db::protruding_beam_spec(4, 0.018389, 0.098288);
  spec.profile = flexb::kin::polynomial(0.525, -0.1145, 0.0);
  spec.cause = flexb::db::Cause::root_force;
  if (damped) {
    spec.damping.kind = flexb::db::DampingKind::yuh_young;
  }
  spec.effects = flexb::db::implied_effects(spec);
  return flexb::dyn::BeamSystem{flexb::db::Model(spec)};
}

/// Allocations of one run ending at t_end.
long allocations(const flexb::dyn::BeamSystem& sys, integ::Options o, const double t_end) {
  o.t_end = t_end;
  flexb::la::Vector y0 = flexb::la::zeros(sys.n_dofs());
  y0(sys.n_dofs() - 2) = 0.024;
  const flexb::la::Vector v0 = flexb::la::zeros(sys.n_dofs());
  long steps = 0;
  const long before = g_allocations.load();
  const integ::Summary s = integ::integrate(sys, y0, v0, o, [&](const integ::Sample&) { ++steps; });
  const long after = g_allocations.load();
  EXPECT_EQ(s.status, integ::Status::completed);
  EXPECT_GE(steps, 10);
  return after - before;
}

}  // namespace

// Newmark and generalised-α, constant and jerk/error-controlled steps, damped and undamped: the
// number of allocations does not depend on the number of steps (exact).
// @req NFR-INT-3
TEST(StepAllocations, AStepAllocatesNothing) {
  for (const bool damped : {false, true}) {
    const flexb::dyn::BeamSystem sys = beam(damped);
    for (const auto method : {integ::Method::newmark, integ::Method::generalized_alpha}) {
      for (const auto control :
           {integ::StepControl::constant, integ::StepControl::jerk, integ::StepControl::error}) {
        integ::Options o;
        o.method = method;
        o.control = control;
        o.dt = 1e-4;
        o.jerk_critical = 1e-5;
        o.tolerance = 1e-4;
        // Short runs (≥ 10 steps each, asserted): the count is exact, so a few steps suffice,
        // and the test stays fast in the coverage and ASan builds.
        const long n = allocations(sys, o, 0.001);
        const long two_n = allocations(sys, o, 0.002);
        EXPECT_EQ(two_n, n) << integ::to_string(method) << " " << integ::to_string(control)
                            << (damped ? " damped" : "");
      }
    }
  }
}
