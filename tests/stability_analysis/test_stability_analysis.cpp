// Driver test of the stability analysis module on small analytic families whose critical values
// are known in closed form (test plan of interfaces/stability_analysis.md):
//  - one DOF, ÿ + c ẏ + (1 − U) y = 0 with c = 0.2: the pair turns real where c² = 4(1 − U),
//    U = 0.99 (coalescence), and one eigenvalue vanishes at U = 1 (divergence);
//  - one DOF with c = 0.2 − 0.4 U, k = 1: a Hopf crossing at U = 0.5;
//  - two DOF, C = 0, K = [1 U; −U 2] (circulatory): the eigenvalues ±i, ±i√2 collide on the
//    imaginary axis where the eigenvalues of K meet, 1 − 4U² = 0, U = 0.5, at λ = i√1.5;
//  - two uncoupled DOF whose frequencies 1 and √(4 − 3U) cross at U = 1: continuity tracking
//    must keep each label on its own branch (sorting would swap them);
//  - one DOF with c = 0.55 − U, k = 0.0025: coalescence (0.45), Hopf (0.55), coalescence (0.65)
//    in two steps of 0.25 — the step is not refined at a coalescence, the Hopf crossing beside
//    it is still found.
#include "stability_analysis/stability_analysis.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <cmath>

namespace la = flexb::la;
namespace stab = flexb::stab;
using flexb::dyn::SystemMatrices;
using flexb::testing::near;

namespace {
// Root-finding tolerance asked of the analysis and the tolerance the tests allow: the roots are
// found to 1e-12 relative; 1e-10 allows for the round-off of the indicator near the root.
constexpr double kRootTol = 1e-10;

SystemMatrices sdof(const double c, const double k) {
  return SystemMatrices{la::Matrix::Constant(1, 1, 1.0), la::Matrix::Constant(1, 1, c),
                        la::Matrix::Constant(1, 1, k), la::zeros(1)};
}
void divergence_family(const double U, SystemMatrices& out) { out = sdof(0.2, 1.0 - U); }
void hopf_family(const double U, SystemMatrices& out) { out = sdof(0.2 - 0.4 * U, 1.0); }
void collision_family(const double U, SystemMatrices& out) {
  la::Matrix k(2, 2);
  k << 1.0, U, -U, 2.0;
  out = SystemMatrices{la::identity(2), la::zeros(2, 2), k, la::zeros(2)};
}
void crossing_family(const double U, SystemMatrices& out) {
  la::Matrix k = la::zeros(2, 2);
  k(0, 0) = 1.0;
  k(1, 1) = 4.0 - 3.0 * U;
  out = SystemMatrices{la::identity(2), 0.01 * la::identity(2), k, la::zeros(2)};
}

// ÿ + (0.55 − U) ẏ + 0.0025 y = 0: the pair turns complex where (0.55 − U)² = 4·0.0025, U = 0.45
// (λ = −0.05), crosses the imaginary axis where the damping vanishes, U = 0.55, and turns real
// again at U = 0.65 (λ = +0.05): three events within 0.2 of U, the last two in one step of 0.25.
void flutter_window_family(const double U, SystemMatrices& out) { out = sdof(0.55 - U, 0.0025); }

stab::SweepOptions sweep(const double from, const double to) {
  stab::SweepOptions o;
  o.U_begin = from;
  o.U_end = to;
  o.step = 0.05;
  return o;
}
}  // namespace

// @req R-STAB-2 R-STAB-3
TEST(StabilityAnalysis, DivergenceAndCoalescenceOfOneDof) {
  const stab::StabilityResult r = stab::analyse(divergence_family, sweep(0.0, 1.5));
  ASSERT_EQ(r.status, la::Status::success) << r.message;
  ASSERT_EQ(r.critical.size(), 2U);
  const stab::CriticalValue& co = r.critical[0];
  EXPECT_EQ(co.type, stab::EventType::coalescence);
  EXPECT_EQ(co.label, "U1,2");
  EXPECT_TRUE(near(co.U, 0.99, kRootTol));
  EXPECT_TRUE(near(co.eigenvalue.real(), -0.1, 1e-6));  // double root −c/2 (interpolated)
  EXPECT_EQ(co.before, stab::PhasePortrait::stable_focus);
  EXPECT_EQ(co.after, stab::PhasePortrait::stable_node);
  const stab::CriticalValue& dv = r.critical[1];
  EXPECT_EQ(dv.type, stab::EventType::divergence);
  EXPECT_EQ(dv.label, "U1");  // the eigenvalue nearer zero after the split is number 1
  EXPECT_TRUE(near(dv.U, 1.0, kRootTol));
  EXPECT_EQ(dv.before, stab::PhasePortrait::stable_node);
  EXPECT_EQ(dv.after, stab::PhasePortrait::saddle);
  // Loci: labels 1 and 2 are the conjugate pair at U = 0, Im λ1 > 0 (5.7).
  ASSERT_FALSE(r.loci.lambda.empty());
  EXPECT_GT(r.loci.lambda.front()(0).imag(), 0.0);
  EXPECT_LT(r.loci.lambda.front()(1).imag(), 0.0);
  EXPECT_DOUBLE_EQ(r.loci.U.front(), 0.0);
  EXPECT_DOUBLE_EQ(r.loci.U.back(), 1.5);
}

// @req R-STAB-3 R-STAB-4
TEST(StabilityAnalysis, CriticalValuesAgreeWhicheverSideTheSweepStarts) {
  const stab::StabilityResult up = stab::analyse(divergence_family, sweep(0.0, 1.5));
  const stab::StabilityResult down = stab::analyse(divergence_family, sweep(1.5, 0.0));
  ASSERT_EQ(down.status, la::Status::success);
  ASSERT_EQ(up.critical.size(), down.critical.size());
  for (std::size_t i = 0; i < up.critical.size(); ++i) {
    // R-STAB-4: reproducible to 1e-8 relative from either side.
    EXPECT_TRUE(near(down.critical[i].U, up.critical[i].U, 1e-8));
    EXPECT_EQ(down.critical[i].type, up.critical[i].type);
  }
}

// @req R-STAB-3
TEST(StabilityAnalysis, HopfCrossingOfOneDof) {
  const stab::StabilityResult r = stab::analyse(hopf_family, sweep(0.0, 1.0));
  ASSERT_EQ(r.status, la::Status::success);
  ASSERT_EQ(r.critical.size(), 1U);
  const stab::CriticalValue& h = r.critical[0];
  EXPECT_EQ(h.type, stab::EventType::hopf);
  EXPECT_EQ(h.label, "U1,2");
  EXPECT_TRUE(near(h.U, 0.5, kRootTol));
  EXPECT_TRUE(near(h.eigenvalue.imag(), 1.0, 1e-3));  // ω = √(1 − c²/4) ≈ 1 near U = 0.5
  EXPECT_EQ(h.before, stab::PhasePortrait::stable_focus);
  EXPECT_EQ(h.after, stab::PhasePortrait::unstable_focus);
}

// @req R-STAB-3
TEST(StabilityAnalysis, CollisionOnTheImaginaryAxis) {
  stab::SweepOptions o = sweep(0.0, 0.8);
  const stab::StabilityResult r = stab::analyse(collision_family, o);
  ASSERT_EQ(r.status, la::Status::success);
  ASSERT_EQ(r.critical.size(), 1U);
  EXPECT_EQ(r.critical[0].type, stab::EventType::coalescence);
  EXPECT_EQ(r.critical[0].label, "U1,3");
  EXPECT_TRUE(near(r.critical[0].U, 0.5, kRootTol));
  EXPECT_TRUE(near(r.critical[0].eigenvalue.imag(), std::sqrt(1.5), 1e-4));
  EXPECT_EQ(r.critical[0].before, stab::PhasePortrait::centre);
  EXPECT_EQ(r.critical[0].after, stab::PhasePortrait::unstable_focus);  // σ ± iω, −σ ± iω
  o.labelling = stab::Labelling::mode;
  EXPECT_EQ(stab::analyse(collision_family, o).critical.at(0).label, "U1,2");
}

// @req R-STAB-2
TEST(StabilityAnalysis, BranchesAreTrackedByContinuityNotSorted) {
  const stab::StabilityResult r = stab::analyse(crossing_family, sweep(0.0, 1.2));
  ASSERT_EQ(r.status, la::Status::success);
  // At U = 0 the pairs are ω = 1 (labels 1, 2) and ω = 2 (labels 3, 4).
  EXPECT_TRUE(near(std::abs(r.loci.lambda.front()(0)), 1.0, 1e-9));
  EXPECT_TRUE(near(std::abs(r.loci.lambda.front()(2)), 2.0, 1e-9));
  // At U = 1.2 label 3 has followed ω = √(4 − 3U) = √0.4 below label 1's ω = 1 (damping 0.01
  // changes |λ| by O(1e-5)).
  EXPECT_TRUE(near(std::abs(r.loci.lambda.back()(2)), std::sqrt(0.4), 1e-4));
  EXPECT_TRUE(near(std::abs(r.loci.lambda.back()(0)), 1.0, 1e-4));
  EXPECT_TRUE(r.critical.empty());
}

// A coalescence is located without refining the step down to min_step (the matching inside the
// coalescing pair is ambiguous by nature there), and a Hopf crossing in the step of a
// coalescence, before the split or after the merge, is still found, from either side. Expected
// values in closed form (above); kRootTol as above. The count of eigen-analyses bounds the
// cost: 5 sweep points, three roots of about 10 evaluations each, 2 classifications per event;
// refining each coalescence step to min_step = 1e-7 (2 × log2(0.25/1e-7) ≈ 42 rejected and
// accepted steps per coalescence) would exceed 100.
// @req R-STAB-2 R-STAB-3
TEST(StabilityAnalysis, CoalescenceStepsAreNotRefinedAndAHopfBesideOneIsFound) {
  for (const bool upwards : {true, false}) {
    stab::SweepOptions o = upwards ? sweep(0.0, 1.0) : sweep(1.0, 0.0);
    o.step = 0.25;
    const stab::StabilityResult r = stab::analyse(flutter_window_family, o);
    ASSERT_EQ(r.status, la::Status::success) << r.message;
    ASSERT_EQ(r.critical.size(), 3U) << (upwards ? "upwards" : "downwards");
    EXPECT_EQ(r.critical[0].type, stab::EventType::coalescence);
    EXPECT_EQ(r.critical[1].type, stab::EventType::hopf);
    EXPECT_EQ(r.critical[2].type, stab::EventType::coalescence);
    EXPECT_TRUE(near(r.critical[0].U, 0.45, kRootTol));
    EXPECT_TRUE(near(r.critical[1].U, 0.55, kRootTol));
    EXPECT_TRUE(near(r.critical[2].U, 0.65, kRootTol));
    EXPECT_TRUE(near(r.critical[0].eigenvalue.real(), -0.05, 1e-9));  // −c/2 at the root
    EXPECT_TRUE(near(r.critical[2].eigenvalue.real(), 0.05, 1e-9));
    EXPECT_EQ(r.critical[1].before, stab::PhasePortrait::stable_focus);
    EXPECT_EQ(r.critical[1].after, stab::PhasePortrait::unstable_focus);
    EXPECT_EQ(r.critical[2].after, stab::PhasePortrait::unstable_node);
    EXPECT_LT(r.eigen_solves, 60) << (upwards ? "upwards" : "downwards");
  }
}

// @req R-STAB-5
TEST(StabilityAnalysis, StaticStabilityFindsSingularStiffness) {
  const std::vector<double> roots =
      stab::static_critical_values(divergence_family, 0.0, 3.0, 7, 1e-12);
  ASSERT_EQ(roots.size(), 1U);
  EXPECT_TRUE(near(roots[0], 1.0, kRootTol));
}

// @req R-STAB-4
TEST(StabilityAnalysis, RefineRelocatesCriticalValues) {
  const stab::StabilityResult r = stab::analyse(divergence_family, sweep(0.0, 1.5));
  ASSERT_EQ(r.critical.size(), 2U);
  for (stab::CriticalValue approx : r.critical) {
    approx.U += 0.003;  // as a coarser model would give it
    const stab::Refined f = stab::refine(divergence_family, approx, 0.02, 1e-12);
    ASSERT_EQ(f.status, la::Status::success);
    EXPECT_TRUE(near(f.value.U, approx.type == stab::EventType::divergence ? 1.0 : 0.99, kRootTol));
  }
  stab::CriticalValue h = stab::analyse(hopf_family, sweep(0.0, 1.0)).critical.at(0);
  h.U = 0.49;
  EXPECT_TRUE(near(stab::refine(hopf_family, h, 0.05, 1e-12).value.U, 0.5, kRootTol));
  h.U = 0.2;  // no crossing within ±0.05
  EXPECT_EQ(stab::refine(hopf_family, h, 0.05, 1e-12).status, la::Status::numerical_issue);
}

// @req R-STAB-6
TEST(StabilityAnalysis, PhasePortraitClasses) {
  using P = stab::PhasePortrait;
  const double tol = 1e-12;
  EXPECT_EQ(stab::classify({0.0, 1.0}, {0.0, -1.0}, tol), P::centre);
  EXPECT_EQ(stab::classify({-0.1, 1.0}, {-0.1, -1.0}, tol), P::stable_focus);
  EXPECT_EQ(stab::classify({0.1, 1.0}, {0.1, -1.0}, tol), P::unstable_focus);
  EXPECT_EQ(stab::classify({-1.0, 0.0}, {-2.0, 0.0}, tol), P::stable_node);
  EXPECT_EQ(stab::classify({1.0, 0.0}, {2.0, 0.0}, tol), P::unstable_node);
  EXPECT_EQ(stab::classify({-1.0, 0.0}, {-1.0, 0.0}, tol), P::stable_inflected_node);
  EXPECT_EQ(stab::classify({1.0, 0.0}, {1.0, 0.0}, tol), P::unstable_inflected_node);
  EXPECT_EQ(stab::classify({-1.0, 0.0}, {2.0, 0.0}, tol), P::saddle);
  EXPECT_EQ(stab::classify({0.0, 0.0}, {2.0, 0.0}, tol), P::degenerate);
  for (const P p : {P::centre, P::stable_focus, P::unstable_focus, P::stable_node,
                    P::unstable_node, P::stable_inflected_node, P::unstable_inflected_node,
                    P::saddle, P::degenerate}) {
    EXPECT_STRNE(stab::to_string(p), "?");
  }
  EXPECT_STREQ(stab::to_string(stab::EventType::divergence), "divergence");
  EXPECT_STREQ(stab::to_string(stab::EventType::coalescence), "coalescence");
  EXPECT_STREQ(stab::to_string(stab::EventType::hopf), "hopf");
}

// @req R-STAB-1
TEST(StabilityAnalysis, FrozenEigenvaluesAndFailureStatus) {
  SystemMatrices s = sdof(0.0, 4.0);
  const stab::FrozenSpectrum f = stab::frozen_eigenvalues(s);
  ASSERT_EQ(f.status, la::Status::success);
  EXPECT_TRUE(near(std::abs(f.eigenvalues(0)), 2.0, 1e-12));
  s.M(0, 0) = 0.0;
  EXPECT_EQ(stab::frozen_eigenvalues(s).status, la::Status::numerical_issue);
  const auto singular = [](const double, SystemMatrices& out) {
    out = sdof(1.0, 1.0);
    out.M(0, 0) = 0.0;
  };
  const stab::StabilityResult r = stab::analyse(singular, sweep(0.0, 1.0));
  EXPECT_EQ(r.status, la::Status::numerical_issue);
  EXPECT_NE(r.message.find("U = 0"), std::string::npos) << r.message;
}

// @req R-STAB-2 R-ERR-1
TEST(StabilityAnalysis, MisuseThrowsNamingTheOption) {
  stab::SweepOptions o = sweep(0.0, 0.0);
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)stab::analyse(hopf_family, o); }, "options.U_end"));
  o = sweep(0.0, 1.0);
  o.min_step = 1.0;
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)stab::analyse(hopf_family, o); }, "options.min_step"));
  o = sweep(0.0, 1.0);
  o.ambiguity = 1.0;
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)stab::analyse(hopf_family, o); }, "options.ambiguity"));
  o = sweep(0.0, 1.0);
  o.tolerance = 1e-3;
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)stab::analyse(hopf_family, o); }, "tolerance"));
  EXPECT_THROW((void)stab::static_critical_values(hopf_family, 1.0, 0.0, 4, 1e-10),
               flexb::InvalidArgument);
  EXPECT_THROW((void)stab::static_critical_values(hopf_family, 0.0, 1.0, 0, 1e-10),
               flexb::InvalidArgument);
  EXPECT_THROW((void)stab::refine(hopf_family, stab::CriticalValue{}, 0.0, 1e-10),
               flexb::InvalidArgument);
  EXPECT_THROW((void)stab::classify({0.0, 0.0}, {0.0, 0.0}, -1.0), flexb::InvalidArgument);
}
