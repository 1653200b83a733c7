// Allocation test of the assembly loop (NFR-ASSY-3): this executable links the
// allocation-counting operator new of tests/support (allocation_counter.hpp), so a test can
// assert that forming element matrices and re-assembling into correctly sized outputs allocates
// nothing.
#include "allocation_counter.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "element_matrices/element_matrices.hpp"
#include "flexb_test_support.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"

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
  const long before = flexb::testing::allocation_count();
  const flexb::dyn::FormedTerms f = sys.assemble(s, out);
  flexb::elem::element_matrices({0.1, 0.03, 0.04, 0.5, 0.2, 0.01, 0.4}, {0.0183, 0.098},
                                {true, 0.002, true}, em);
  const long after = flexb::testing::allocation_count();
  EXPECT_EQ(f.k2_elements, 10);
  EXPECT_EQ(after - before, 0);
}

// The banded forming (BeamSystem::banded_matrices, NFR-INT-4) of the same kind of model at a
// time t of its motion: a second forming into band storage of the right size allocates nothing
// (exact).
// @req NFR-ASSY-3 NFR-INT-4
TEST(AssemblyAllocations, SecondBandedFormingAllocatesNothing) {
  flexb::db::ModelSpec spec = flexb::db::protruding_beam_spec(10, 0.0183, 0.098);
  spec.cause = flexb::db::Cause::root_force;
  spec.tip_mass = 0.002;
  spec.profile = flexb::kin::polynomial(1.0, 0.3, 0.4);
  spec.effects = flexb::db::implied_effects(spec);
  const flexb::dyn::BeamSystem sys{flexb::db::Model(spec)};
  flexb::dyn::BandedSystemMatrices out;
  ASSERT_TRUE(sys.banded_matrices(0.1, out).formed());  // sizes the outputs
  const long before = flexb::testing::allocation_count();
  const bool formed = sys.banded_matrices(0.2, out).formed();
  const long after = flexb::testing::allocation_count();
  EXPECT_TRUE(formed);
  EXPECT_EQ(after - before, 0);
}
