// The time step in band storage (NFR-INT-4): a system that forms its matrices banded
// (dyn::SecondOrderSystem::forms_banded) is stepped with M, C, K and the effective matrix in
// band storage when the step's LU stores the matrix banded; otherwise dense. Both take the same
// operations on the same numbers, so a run gives the same history bit for bit either way.
#include "dynamic_equations/beam_system.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "time_integration/time_integration.hpp"

#include "flexb_test_support.hpp"
#include "step_test_beam.hpp"

#include <utility>

namespace {

namespace integ = flexb::integ;

/// A BeamSystem seen through SecondOrderSystem, with or without its banded form; counts the
/// banded formings (a test's own counter, one per instance).
class BandView final : public flexb::dyn::SecondOrderSystem {
public:
  BandView(const flexb::dyn::BeamSystem& beam, const bool banded) : beam_(beam), banded_(banded) {}
  [[nodiscard]] flexb::la::Index n_dofs() const override { return beam_.n_dofs(); }
  [[nodiscard]] flexb::dyn::FormResult matrices(const double t,
                                                flexb::dyn::SystemMatrices& out) const override {
    return beam_.matrices(t, out);
  }
  [[nodiscard]] flexb::la::Index bandwidth() const override { return beam_.bandwidth(); }
  [[nodiscard]] bool forms_banded() const override { return banded_; }
  [[nodiscard]] flexb::dyn::FormResult banded_matrices(
      const double t, flexb::dyn::BandedSystemMatrices& out) const override {
    ++banded_formings_;
    return beam_.banded_matrices(t, out);
  }
  [[nodiscard]] long banded_formings() const { return banded_formings_; }

private:
  const flexb::dyn::BeamSystem& beam_;
  bool banded_;
  mutable long banded_formings_ = 0;
};

}  // namespace

// 16 elements (32 DOFs, half-bandwidth 3: the step's LU stores S banded), Newmark with the
// error-controlled step and generalised-α with the jerk rule, 0.005 s from the tip node
// displaced by 0.024 m: the run with the matrices in band storage and the run through the dense ones give the
// same steps and final state bit for bit (EXPECT_EQ, no tolerance: the same sums in the same
// order), and the banded run formed banded matrices at every step (and the dense run never).
// On 4 elements (8 DOFs, the fixed-loop dense LU) the stepper keeps the dense matrices.
// @req NFR-INT-4 R-LA-4
TEST(BandStorage, BandedAndDenseStepsGiveTheSameHistoryBitForBit) {
  const flexb::dyn::BeamSystem beam =
      flexb::testing::step_test_beam(true, flexb::kin::polynomial(0.525, -0.1145, 0.0), 16);
  flexb::la::Vector y0 = flexb::la::zeros(beam.n_dofs());
  y0(beam.n_dofs() - 2) = 0.024;
  const flexb::la::Vector v0 = flexb::la::zeros(beam.n_dofs());
  for (const auto& [method, control] :
       {std::pair{integ::Method::newmark, integ::StepControl::error},
        std::pair{integ::Method::generalized_alpha, integ::StepControl::jerk}}) {
    // Short (about 125 steps each, so cheap under the sanitizers): bit-for-bit equality needs
    // no long run, and both rules vary the step.
    integ::Options o = flexb::testing::step_test_options(method, control, 1e-4, 1e-4, 1e-4);
    o.t_end = 0.005;
    const BandView banded(beam, true);
    const BandView dense(beam, false);
    const integ::Summary a = integ::integrate(banded, y0, v0, o);
    const integ::Summary b = integ::integrate(dense, y0, v0, o);
    ASSERT_EQ(a.status, integ::Status::completed) << a.message;
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.final_state.t, b.final_state.t);
    EXPECT_EQ(a.final_state.y, b.final_state.y);
    EXPECT_EQ(a.final_state.v, b.final_state.v);
    EXPECT_EQ(a.final_state.a, b.final_state.a);
    EXPECT_GE(banded.banded_formings(), a.steps);
    EXPECT_EQ(dense.banded_formings(), 0);
  }
  const flexb::dyn::BeamSystem small = flexb::testing::step_test_beam(true);
  const BandView small_view(small, true);
  integ::Options o;
  o.dt = 1e-4;
  o.t_end = 0.001;
  const integ::Summary s = integ::integrate(small_view, flexb::la::zeros(small.n_dofs()),
                                            flexb::la::zeros(small.n_dofs()), o);
  EXPECT_EQ(s.status, integ::Status::completed);
  EXPECT_EQ(small_view.banded_formings(), 0);
}
