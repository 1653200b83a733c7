// Allocation test of the assembly loop (NFR-ASSY-3): the global operator new of this
// executable counts calls, so a test can assert that forming element matrices and
// re-assembling into correctly sized outputs allocates nothing.
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "element_matrices/element_matrices.hpp"
#include "flexb_test_support.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// The replacement pair must hand malloc'ed storage to free; GCC 12 at -O1 flags the free in the
// replaced operator delete as "mismatched" (it pairs it with the operator new it replaces), a
// false positive for replacement allocation functions, silenced for these definitions only.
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

// One element's full set, and a second assembly of a 10-element root-force model with a tip
// mass (every element term formed) into outputs of the right size: zero allocations (exact).
// @req NFR-ASSY-3
TEST(AssemblyAllocations, SecondAssemblyAndElementsAllocateNothing) {
  flexb::db::ModelSpec spec = flexb::db::protruding_beam_spec(10, 0.0183, 0.098);
  spec.cause = flexb::db::Cause::root_force;
  spec.tip_mass = 0.002;
  spec.effects = flexb::db::implied_effects(spec);
  const flexb::dyn::BeamSystem sys{flexb::db::Model(spec)};
  flexb::dyn::SystemMatrices out;
  const flexb::db::AxialState s{1.0, 0.3, 0.4};
  (void)sys.assemble(s, out);  // sizes the outputs
  flexb::elem::ElementMatrices em;
  const long before = g_allocations.load();
  const flexb::dyn::FormedTerms f = sys.assemble(s, out);
  flexb::elem::element_matrices({0.1, 0.03, 0.04, 0.5, 0.2, 0.01, 0.4}, {0.0183, 0.098},
                                {true, 0.002, true}, em);
  const long after = g_allocations.load();
  EXPECT_EQ(f.k2_elements, 10);
  EXPECT_EQ(after - before, 0);
}
