// Tests of the mode shapes at the nodes (dyn::mode_shapes; db::beam_nodes, db::node_positions,
// db::nodal_value). Inputs: a uniform cantilever (Yuh & Young's beam, ρA = 0.018389 kg/m,
// EI = 0.098288 N m², Sec. 4.1.1) of 10 elements at L = 1 m against the Euler–Bernoulli
// cantilever's modes φ(X) = cosh βX − cos βX − σ (sinh βX − sin βX), σ = (cosh βL + cos βL) /
// (sinh βL + sin βL) (Blevins 1979, Table 8-1: β_nL = 1.875104069, 4.694091133, 7.854757438);
// a pinned tip (no tip deflection: the scale is an interior node's); the nested beams of
// Sec. 4.3 (cantilevered and simply-supported envelope), whose two beams share the nested nodes.
#include "dynamic_equations/mode_shapes.hpp"

#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "data_base/nested.hpp"
#include "data_base/nodes.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb_test_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace {

using flexb::db::Model;
using flexb::db::ModelSpec;
using flexb::testing::near;

constexpr double kShapeRhoA = 0.018389;
constexpr double kShapeEI = 0.098288;
constexpr std::array<double, 3> kBetaL{1.8751040687119611, 4.6940911329741745,
                                       7.8547574382376126};

/// The Euler–Bernoulli cantilever's mode n (0-based) at X, L = 1 m, scaled to φ(L) = 1.
double cantilever_mode(const int n, const double X) {
  const double b = kBetaL[static_cast<std::size_t>(n)];
  const double sigma = (std::cosh(b) + std::cos(b)) / (std::sinh(b) + std::sin(b));
  const auto phi = [&](const double x) {
    return std::cosh(b * x) - std::cos(b * x) - sigma * (std::sinh(b * x) - std::sin(b * x));
  };
  return phi(X) / phi(1.0);
}

/// Its slope dφ/dX, same scale.
double cantilever_slope(const int n, const double X) {
  const double b = kBetaL[static_cast<std::size_t>(n)];
  const double sigma = (std::cosh(b) + std::cos(b)) / (std::sinh(b) + std::sin(b));
  const double tip =
      std::cosh(b) - std::cos(b) - sigma * (std::sinh(b) - std::sin(b));
  return b * (std::sinh(b * X) + std::sin(b * X) - sigma * (std::cosh(b * X) - std::cos(b * X))) /
         tip;
}

Model cantilever(const int n) {
  return Model(flexb::db::protruding_beam_spec(n, kShapeRhoA, kShapeEI));
}

/// The largest nodal error of mode k's y and slope against the analytic shape.
std::array<double, 2> shape_error(const flexb::dyn::BeamShape& b, const int k) {
  std::array<double, 2> e{0.0, 0.0};
  for (std::size_t i = 0; i < b.nodes.size(); ++i) {
    const auto kk = static_cast<std::size_t>(k);
    e[0] = std::max(e[0], std::abs(b.y[kk][i] - cantilever_mode(k, b.X[i])));
    e[1] = std::max(e[1], std::abs(b.slope[kk][i] - cantilever_slope(k, b.X[i])) /
                              kBetaL[kk]);
  }
  return e;
}

}  // namespace

// @req R-MODES-8
// The nodal error of modes 1–3 falls as h⁶ from 10 to 20 elements (the Hermite element's nodal
// values superconverge; measured orders 6.4, 6.0, 6.0, errors at 20 elements 5.2e-12, 8.4e-9,
// 1.9e-7): observed order ≥ 5.5 and the 20-element error within 5 times the measured one. A
// shape off by the element's interpolation error (O(h⁴)) or a wrong scale fails it.
TEST(ModeShapes, NodalErrorFallsAsTheSixthPower) {
  std::array<std::array<double, 3>, 2> error{};
  for (std::size_t m = 0; m < 2; ++m) {
    const Model model = cantilever(m == 0 ? 10 : 20);
    const flexb::dyn::ModeShapes s =
        flexb::dyn::mode_shapes(model, 1.0, flexb::dyn::natural_frequencies(model, 1.0), 3);
    for (int k = 0; k < 3; ++k) {
      error[m][static_cast<std::size_t>(k)] = shape_error(s.beams.front(), k)[0];
    }
  }
  const std::array<double, 3> fine_bound{2.6e-11, 4.2e-8, 9.5e-7};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(flexb::testing::converges_at_order(error[0][k], error[1][k], 2.0, 5.5,
                                                   fine_bound[k]))
        << "mode " << k + 1;
  }
}

namespace {

/// The free-DOF vector of mode k rebuilt from a beam's nodal y and slopes (every free DOF of
/// the model lies on the "beam" chain: the envelope shares its nodes).
flexb::la::Vector rebuilt(const Model& m, const flexb::dyn::BeamShape& b, const int k) {
  flexb::la::Vector v = flexb::la::zeros(m.n_dofs());
  for (std::size_t i = 0; i < b.nodes.size(); ++i) {
    const std::array<double, 2> values{b.y[static_cast<std::size_t>(k)][i],
                                       b.slope[static_cast<std::size_t>(k)][i]};
    for (const int dof : {0, 1}) {
      const flexb::la::Index f = m.free_dof(m.node_dof(b.nodes[i], dof));
      if (f >= 0) {
        v(f) = values[static_cast<std::size_t>(dof)];
      }
    }
  }
  return v;
}

/// max over i ≠ j of |s_iᵀ M s_j| / √(s_iᵀ M s_i · s_jᵀ M s_j) for the first `count` modes, and
/// max over k of |s_kᵀ M s_k / scale_k² − 1|.
std::array<double, 2> mass_orthogonality(const Model& m, const double L,
                                         const flexb::dyn::ModeShapes& s, const int count) {
  const flexb::dyn::BeamSystem system(m);
  flexb::dyn::SystemParts parts;
  (void)system.assemble_parts(flexb::db::AxialState{L, 0.0, 0.0}, true, parts);
  std::vector<flexb::la::Vector> v;
  for (int k = 0; k < count; ++k) {
    v.push_back(rebuilt(m, s.beams.front(), k));
  }
  std::array<double, 2> worst{0.0, 0.0};
  for (int i = 0; i < count; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const double mii = v[ii].dot(parts.M * v[ii]);
    worst[1] = std::max(worst[1], std::abs(mii / (s.scale[ii] * s.scale[ii]) - 1.0));
    for (int j = 0; j < i; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const double mjj = v[jj].dot(parts.M * v[jj]);
      worst[0] = std::max(worst[0], std::abs(v[ii].dot(parts.M * v[jj])) / std::sqrt(mii * mjj));
    }
  }
  return worst;
}

}  // namespace

// @req R-MODES-8
// Modes 1–3 of the 10-element uniform cantilever against the Euler–Bernoulli shapes scaled to a
// tip deflection of 1 (the largest |φ| of a clamped–free mode is at the tip, |φ(L)| = 2 in the
// cosh/cos form, so the max-|y| scaling is the tip's). Bounds: about 5 times the nodal errors
// measured at 10 elements (y 4.4e-10, 5.4e-7, 1.2e-5; slope/β_n 1.2e-9, 7.6e-7, 1.7e-5), the
// consistent-mass Hermite element's mode error at the nodes (falling as h⁶, below); a wrong DOF
// (a slope read as y), a wrong node order or scale misses them by orders of magnitude. The
// root's y and slope are 0 exactly (clamped: constrained DOFs), the tip's y is +1 exactly (the
// division by the tip's value) and X runs from 0 to L (round-off of 10 summed lengths).
TEST(ModeShapes, CantileverModesMatchTheEulerBernoulliShapes) {
  const Model m = cantilever(10);
  const flexb::dyn::ModalResult modal = flexb::dyn::natural_frequencies(m, 1.0);
  ASSERT_EQ(modal.status, flexb::la::Status::success);
  const flexb::dyn::ModeShapes s = flexb::dyn::mode_shapes(m, 1.0, modal, 3);
  ASSERT_EQ(s.beams.size(), 1U);
  const flexb::dyn::BeamShape& b = s.beams.front();
  EXPECT_EQ(b.name, "beam");
  ASSERT_EQ(b.nodes.size(), 11U);
  EXPECT_EQ(b.X.front(), 0.0);
  EXPECT_TRUE(near(b.X.back(), 1.0, flexb::testing::kRoundOff));
  const std::array<double, 3> y_bound{2.2e-9, 2.7e-6, 6e-5};
  const std::array<double, 3> slope_bound{6e-9, 3.8e-6, 8.5e-5};
  for (int k = 0; k < 3; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    EXPECT_EQ(b.y[kk].back(), 1.0) << "mode " << k + 1;
    EXPECT_EQ(b.y[kk].front(), 0.0);
    EXPECT_EQ(b.slope[kk].front(), 0.0);
    const auto e = shape_error(b, k);
    EXPECT_LE(e[0], y_bound[kk]) << "mode " << k + 1;
    EXPECT_LE(e[1], slope_bound[kk]) << "mode " << k + 1;
  }
}

// @req R-MODES-8
// The nodal shapes keep the modes' M-orthogonality: rebuilt over the free DOFs from the nodal y
// and slopes, s_iᵀ M s_j = 0 for i ≠ j to the eigen-solver's round-off (kSolverRoundOff, the
// dense generalized solve of a well-conditioned 20-DOF pencil, relative to the norms), and
// s_kᵀ M s_k = scale_k² (φ_k M-orthonormal). A slope put in a y DOF or a node out of order
// breaks both by O(1). All 20 modes of the 10-element cantilever; 6 of a simply-supported nested
// beam (24 free DOFs).
TEST(ModeShapes, NodalShapesAreMassOrthogonal) {
  const Model m = cantilever(10);
  const flexb::dyn::ModalResult modal = flexb::dyn::natural_frequencies(m, 1.0);
  const flexb::dyn::ModeShapes s = flexb::dyn::mode_shapes(m, 1.0, modal, 20);
  const auto w = mass_orthogonality(m, 1.0, s, 20);
  EXPECT_LE(w[0], flexb::testing::kSolverRoundOff);
  EXPECT_LE(w[1], flexb::testing::kSolverRoundOff);
}

// @req R-MODES-8
// A pinned tip holds the tip's y at 0, so the scaling takes an interior node: y = 0 at the tip
// exactly, +1 at one node, |y| ≤ 1 everywhere.
TEST(ModeShapes, PinnedTipScalesAtAnInteriorNode) {
  ModelSpec spec = flexb::db::protruding_beam_spec(6, kShapeRhoA, kShapeEI);
  spec.tip = flexb::db::TipSupport::pinned;
  spec.effects.tip_support = true;
  const Model m(spec);
  const flexb::dyn::ModeShapes s =
      flexb::dyn::mode_shapes(m, 0.8, flexb::dyn::natural_frequencies(m, 0.8), 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::vector<double>& y = s.beams.front().y[k];
    EXPECT_EQ(y.back(), 0.0);
    EXPECT_EQ(*std::max_element(y.begin(), y.end()), 1.0);
    EXPECT_GE(*std::min_element(y.begin(), y.end()), -1.0);
  }
}

// @req R-MODES-8
// Nested beams (Sec. 4.3): two beams, the envelope's nodes the nested part's, so its y and
// slopes equal the beam's at them exactly; X from the root (the envelope's left end): the
// extruding tip at L_E + L, a simply-supported beam's left end at −(L_B − L − L_E) (the left
// part's length, (4.12)), both to round-off of the summed element lengths. The shapes stay
// M-orthogonal (same reason as above).
TEST(ModeShapes, NestedBeamsGiveBothBeams) {
  constexpr double kLE = 0.3;
  constexpr double kLB = 1.7;
  constexpr double kL = 0.6;
  for (const auto support :
       {flexb::db::EnvelopeSupport::cantilever, flexb::db::EnvelopeSupport::simply_supported}) {
    flexb::db::NestedSpec n;
    n.support = support;
    n.beam = {kShapeRhoA, kShapeEI};
    n.envelope = {0.05, 1.5};
    n.envelope_length = kLE;
    n.beam_length = kLB;
    n.nested_elements = 3;
    n.extruding_elements = 3;
    n.left_elements = 2;
    const Model m(flexb::db::nested_beam_spec(n));
    const flexb::dyn::ModeShapes s =
        flexb::dyn::mode_shapes(m, kL, flexb::dyn::natural_frequencies(m, kL), 6);
    ASSERT_EQ(s.beams.size(), 2U);
    const flexb::dyn::BeamShape& beam = s.beams[0];
    const flexb::dyn::BeamShape& envelope = s.beams[1];
    EXPECT_EQ(beam.name, "beam");
    EXPECT_EQ(envelope.name, "envelope");
    EXPECT_EQ(static_cast<int>(beam.nodes.size()), m.n_nodes());
    ASSERT_EQ(envelope.nodes.size(), 4U);
    EXPECT_TRUE(near(beam.X.back(), kLE + kL, flexb::testing::kRoundOff));
    const bool simply = support == flexb::db::EnvelopeSupport::simply_supported;
    EXPECT_TRUE(near(beam.X.front(), simply ? -(kLB - kL - kLE) : 0.0, flexb::testing::kRoundOff,
                     flexb::testing::kRoundOff));
    EXPECT_EQ(envelope.X.front(), 0.0);
    EXPECT_TRUE(near(envelope.X.back(), kLE, flexb::testing::kRoundOff));
    for (std::size_t i = 0; i < envelope.nodes.size(); ++i) {
      const auto at = static_cast<std::size_t>(
          std::find(beam.nodes.begin(), beam.nodes.end(), envelope.nodes[i]) -
          beam.nodes.begin());
      ASSERT_LT(at, beam.nodes.size());
      for (std::size_t k = 0; k < 6; ++k) {
        EXPECT_EQ(envelope.y[k][i], beam.y[k][at]);
        EXPECT_EQ(envelope.slope[k][i], beam.slope[k][at]);
      }
    }
    const auto w = mass_orthogonality(m, kL, s, 6);
    EXPECT_LE(w[0], flexb::testing::kSolverRoundOff);
    EXPECT_LE(w[1], flexb::testing::kSolverRoundOff);
  }
}

// @req R-MODES-8
// Pre-conditions: a failed solve, a count beyond the modes solved, modes of another model, and a
// non-positive L are InvalidArgument naming the argument.
TEST(ModeShapes, PreconditionsAreChecked) {
  const Model m = cantilever(4);
  const flexb::dyn::ModalResult modal = flexb::dyn::natural_frequencies(m, 1.0);
  using flexb::InvalidArgument;
  using flexb::testing::throws_with;
  flexb::dyn::ModalResult failed;
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)flexb::dyn::mode_shapes(m, 1.0, failed, 1); },
                                           "modal.status"));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)flexb::dyn::mode_shapes(m, 1.0, modal, 9); },
                                           "count"));
  const flexb::dyn::ModalResult other = flexb::dyn::natural_frequencies(cantilever(3), 1.0);
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)flexb::dyn::mode_shapes(m, 1.0, other, 1); },
                                           "modal.modes.rows()"));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)flexb::db::node_positions(m, 0.0); }, "L"));
  EXPECT_TRUE(throws_with<InvalidArgument>(
      [&] { (void)flexb::db::nodal_value(m, flexb::la::zeros(3), 0, 0); }, "y.size()"));
}
