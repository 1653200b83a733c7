// Convergence of the critical values under mesh refinement (R-STAB-15: assert the observed
// order, not a single error value).
//
// Expectation and its reason (docs/stability.md): Hermite cubics give O(h⁴) eigenvalues for a
// Galerkin discretisation with a fixed basis, self-adjoint or not, but the thesis's slope
// coordinates θ = ∂y/∂X scale with the element length l(t) (the slope functions l φ2(x/l)), a
// time-dependent change of coordinates under which the frozen system is not invariant: in θ it
// is consistent with the continuum only to O(h²). We therefore expect order 2, and order 4 for
// the same model in p = L θ and for the pipe (fixed elements). A study with 10 … 160 elements
// (divergences by det K_eq) shows it: successive differences of U1 shrink by 4.3, 4.1, 4.0
// (order 2.1, 2.0, 2.0); the higher values are still pre-asymptotic at 10 → 20 → 40 (U5
// shrinks by 7.6, U6 by 3.0), so the Table 5.1 test asserts the order on 10 → 20 → 40 to be at
// least 1.5 (and the differences to shrink), and reports each order; the cause is asserted on
// U1 and on the similarity value U1 → π (R-SIM-2) in both coordinates.
#include "beam_cases.hpp"

#include "flexb_test_support.hpp"
#include "stability_analysis/richardson.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>
#include <vector>

namespace stab = flexb::stab;
namespace la = flexb::la;
namespace vt = flexb::vtest;
using flexb::testing::converges_at_order;
using flexb::testing::observed_order;

namespace {
constexpr double kMinOrder = 1.5;  // see the header: order 2 expected, pre-asymptotic higher values

std::vector<double> divergences(const int n, const bool parabolic, const double U_max) {
  const flexb::dyn::BeamSystem beam = vt::make_beam({n});
  const stab::FrozenFamily f =
      parabolic ? stab::parabolic_family(beam, 1.0, vt::kRhoA, vt::kEI)
                : stab::fixed_length_family(beam, 1.0, stab::Direction::extrusion, 0.0, vt::kRhoA,
                                            vt::kEI);
  return stab::static_critical_values(f, 0.05, U_max, static_cast<int>(U_max * 10.0), 1e-12);
}
/// The same model in the coordinates p = L θ (each slope DOF times the beam's length, i.e. the
/// slope in ξ = X/L) instead of θ = ∂y/∂X: q = T p with T = diag(1, 1/L, 1, 1/L, …), a
/// time-dependent change of coordinates, so the frozen system becomes M T p̈ + (2 M Ṫ + C T) ṗ
/// + (M T̈ + C Ṫ + K T) p = 0 (at L = 1: T = I, Ṫ = −L̇ on the slopes, T̈ = 2L̇² − L̈). In p the
/// shape functions are fixed functions of ξ (the slope's l φ2(x/l) θ = φ2 p/n), so the frozen
/// operator is a Galerkin discretisation with a time-independent basis (docs/stability.md).
/// Slopes are the odd free DOFs of the clamped-free beam ([y1, θ1, y2, θ2, …]).
stab::FrozenFamily in_stretched_slopes(stab::FrozenFamily f, const bool parabolic) {
  const double speed = std::sqrt(vt::kEI / vt::kRhoA);  // L̇ per unit U at L = 1 m
  return [f = std::move(f), speed, parabolic](const double U, flexb::dyn::SystemMatrices& s) {
    f(U, s);
    const double Ld = U * speed;
    const double Ldd = parabolic ? -Ld * Ld : 0.0;
    // Ṫ and T̈ are diagonal: the products scale the slope columns (O(n²), no dense product).
    for (la::Index i = 1; i < s.M.rows(); i += 2) {
      const la::Vector c = s.C.col(i);
      s.C.col(i) += (-2.0 * Ld) * s.M.col(i);
      s.K.col(i) += (2.0 * Ld * Ld - Ldd) * s.M.col(i) - Ld * c;
    }
  };
}

/// The first divergence of the n-element beam (constant velocity or parabolic), in the thesis's
/// coordinates or in p = L θ, bracketed in [lo, hi] (det K_eq sampled on samples + 1 points).
double first_divergence(const int n, const bool parabolic, const bool stretched, const double lo,
                        const double hi, const int samples = 12) {
  const flexb::dyn::BeamSystem beam = vt::make_beam({n});
  stab::FrozenFamily f =
      parabolic ? stab::parabolic_family(beam, 1.0, vt::kRhoA, vt::kEI)
                : stab::fixed_length_family(beam, 1.0, stab::Direction::extrusion, 0.0, vt::kRhoA,
                                            vt::kEI);
  if (stretched) {
    f = in_stretched_slopes(std::move(f), parabolic);
  }
  const std::vector<double> u = stab::static_critical_values(f, lo, hi, samples, 1e-13);
  return u.empty() ? std::nan("") : u.front();
}

/// log2 of the ratio of successive differences of three values on h, h/2, h/4.
double order_of(const std::array<double, 3>& u) {
  return std::log2((u[0] - u[1]) / (u[1] - u[2]));
}
}  // namespace

// @req R-STAB-15
// The order-2 finding and its cause (docs/stability.md). U1 of Table 5.1 on 8, 16, 32 elements:
// successive differences shrink by 4.40 (order 2.14, measured; 4.10, order 2.04, on 16, 32,
// 64); the same model written in the slope coordinates p = L θ converges to the same limit at
// order 4 (ratio 15.3, order 3.94; 15.8 on 16, 32, 64), so the h² error is not in the physics
// of the frozen system (its convective, Coriolis and stretching terms are there in both) but
// in the length-scaled slope coordinates of the thesis's element. Band of the order: 2 ± 0.25
// (the next term still moves the 8-16-32 estimate by 0.14); order 4 asserted ≥ 3.7. Absolute
// bounds: the 16 → 32 change below 5e-4 in θ (measured 3.4e-4) and 1e-5 in p (4.3e-6).
TEST(StabilityConvergence, U1ConvergesAtOrderTwoBecauseOfTheSlopeCoordinates) {
  std::array<double, 3> theta{};
  std::array<double, 3> stretched{};
  for (std::size_t k = 0; k < 3; ++k) {
    const int n = 8 << k;
    // One sample interval: U1 lies in [4.0125, 4.015] from 8 elements on (measured).
    theta[k] = first_divergence(n, false, false, 4.005, 4.02, 1);
    stretched[k] = first_divergence(n, false, true, 4.005, 4.02, 1);
  }
  const double p_theta = order_of(theta);
  const double p_stretched = order_of(stretched);
  std::printf("U1 (8, 16, 32 elements): theta %.10f %.10f %.10f order %.3f; L*theta %.10f "
              "%.10f %.10f order %.3f\n", theta[0], theta[1], theta[2], p_theta, stretched[0],
              stretched[1], stretched[2], p_stretched);
  EXPECT_NEAR(p_theta, 2.0, 0.25);
  EXPECT_GE(p_stretched, 3.7);
  EXPECT_LT(std::abs(theta[2] - theta[1]), 5e-4);
  EXPECT_LT(std::abs(stretched[2] - stretched[1]), 1e-5);
  // One limit: the order-2 values extrapolated (Richardson, p = 2) meet the order-4 values
  // (measured 3.4e-6 apart; bound 1e-5; on 32, 64 elements 2.1e-7).
  const double r_theta = theta[2] + (theta[2] - theta[1]) / 3.0;
  EXPECT_NEAR(r_theta, stretched[2], 1e-5);
}

// @req R-STAB-15 R-SIM-2
// The case known in closed form: the similarity value U1 → π (4.9). In the thesis's coordinates
// the error falls by 4 per halving (2.94e-3, 7.13e-4, 1.77e-4 on 8, 16, 32 elements: order
// 2.01), in p = L θ by 16 (2.15e-5, 1.39e-6, 8.8e-8: order 3.96). Bands as above; absolute
// bounds on the 32-element errors with a factor 2 over the measured ones.
TEST(StabilityConvergence, SimilarityValueShowsTheSameOrders) {
  std::array<double, 3> e_theta{};
  std::array<double, 3> e_stretched{};
  for (std::size_t k = 0; k < 3; ++k) {
    const int n = 8 << k;
    e_theta[k] = std::abs(first_divergence(n, true, false, 3.0, 3.3) - std::numbers::pi);
    e_stretched[k] = std::abs(first_divergence(n, true, true, 3.0, 3.3) - std::numbers::pi);
  }
  std::printf("U1 - pi (8, 16, 32 elements): theta %.3e %.3e %.3e; L*theta %.3e %.3e %.3e\n",
              e_theta[0], e_theta[1], e_theta[2], e_stretched[0], e_stretched[1],
              e_stretched[2]);
  EXPECT_NEAR(observed_order(e_theta[1], e_theta[2], 2.0), 2.0, 0.2);
  EXPECT_TRUE(converges_at_order(e_theta[1], e_theta[2], 2.0, 1.8, 3.6e-4));
  EXPECT_TRUE(converges_at_order(e_stretched[1], e_stretched[2], 2.0, 3.7, 1.8e-7));
}

// @req R-STAB-15 R-STAB-21
// The pipe (Sec. 5.6.1) has elements of fixed length and no slope scaling in time: its U1 → π
// (pinned-pinned) converges at order 4 (errors 8.0e-4, 5.1e-5, 3.2e-6 on 4, 8, 16 elements: order
// 3.99), the order --richardson uses for pipes
// (stab::kPipeOrder). Band ±0.3; absolute bound on the 16-element
// error twice the measured 3.2e-6.
TEST(StabilityConvergence, PipeConvergesAtOrderFour) {
  std::array<double, 3> e{};
  for (std::size_t k = 0; k < 3; ++k) {
    stab::PipeSpec spec;
    spec.supports = stab::PipeSupports::pinned_pinned;
    spec.n_elements = 4 << k;
    const std::vector<double> u =
        stab::static_critical_values(stab::pipe_family(spec), 2.5, 3.5, 10, 1e-13);
    ASSERT_FALSE(u.empty());
    e[k] = std::abs(u.front() - std::numbers::pi);
  }
  std::printf("pipe U1 - pi (4, 8, 16 elements): %.3e %.3e %.3e\n", e[0], e[1], e[2]);
  EXPECT_NEAR(observed_order(e[1], e[2], 2.0), stab::kPipeOrder, 0.3);
  EXPECT_TRUE(converges_at_order(e[1], e[2], 2.0, 3.7, 6.4e-6));
}

// @req R-STAB-21
// Richardson on the cheap meshes 2, 4, 8 (full sweeps to U = 4.5, matched by type and label):
// U1's extrapolated value is nearer the fine reference than the 8-element value (measured
// 7.5e-4 against 1.96e-3), and its error bar |R(4,8) − R(2,4)| (8.2e-3) covers the difference.
// Reference: Richardson of 16 and 32 elements (3e-6 from the limit of the test above).
TEST(StabilityConvergence, RichardsonOfTwoFourEightElements) {
  std::array<std::vector<stab::CriticalValue>, 3> meshes;
  for (std::size_t k = 0; k < 3; ++k) {
    const stab::StabilityResult r =
        vt::sweep(vt::constant_velocity({2 << k}, stab::Direction::extrusion), 0.0, 4.5);
    ASSERT_EQ(r.status, la::Status::success) << r.message;
    meshes[k] = r.critical;
  }
  const std::vector<stab::ExtrapolatedValue> x = stab::richardson(meshes, stab::kBeamOrder);
  const auto u1 = std::find_if(x.begin(), x.end(), [](const stab::ExtrapolatedValue& v) {
    return v.name == "U1" && v.type == stab::EventType::divergence;
  });
  ASSERT_NE(u1, x.end());
  ASSERT_EQ(u1->match, stab::MeshMatch::all);
  const double u16 = first_divergence(16, false, false, 4.005, 4.02, 1);
  const double u32 = first_divergence(32, false, false, 4.005, 4.02, 1);
  const double reference = u32 + (u32 - u16) / 3.0;
  std::printf("U1: %.8f %.8f %.8f -> %.8f +- %.2e (reference %.8f)\n", u1->U[0], u1->U[1],
              u1->U[2], u1->extrapolated, u1->error, reference);
  EXPECT_LT(std::abs(u1->extrapolated - reference), std::abs(u1->U[2] - reference));
  EXPECT_GE(u1->error, std::abs(u1->extrapolated - reference));
  // The sweep's U1 is the root of det K_eq that the static search finds (R-STAB-5), 1e-10.
  EXPECT_NEAR(u1->U[2], first_divergence(8, false, false, 3.9, 4.2), 1e-10);
  // U1,2 (the first pair turning real, 3.51) is matched on all three meshes too.
  EXPECT_TRUE(std::any_of(x.begin(), x.end(), [](const stab::ExtrapolatedValue& v) {
    return v.name == "U1,2" && v.match == stab::MeshMatch::all;
  }));
}

// @req R-STAB-15
TEST(StabilityConvergence, Table5_1DivergencesConvergeAtOrderTwo) {
  const std::vector<double> u10 = divergences(10, false, 36.5);
  const std::vector<double> u20 = divergences(20, false, 36.5);
  const std::vector<double> u40 = divergences(40, false, 36.5);
  ASSERT_EQ(u10.size(), 6U);
  ASSERT_EQ(u20.size(), 6U);
  ASSERT_EQ(u40.size(), 6U);
  for (std::size_t i = 0; i < u10.size(); ++i) {
    const double d1 = std::abs(u10[i] - u20[i]);
    const double d2 = std::abs(u20[i] - u40[i]);
    const double p = observed_order(d1, d2, 2.0);
    std::printf("U%zu: %.8f (10) %.8f (20) %.8f (40)  observed order %.2f\n", i + 1, u10[i],
                u20[i], u40[i], p);
    EXPECT_LT(d2, d1);
    // Absolute bound: the 20 → 40 change below 0.5 % of the value (measured 0.005–0.26 %).
    EXPECT_TRUE(converges_at_order(d1, d2, 2.0, kMinOrder, 5e-3 * u40[i])) << "U" << i + 1;
  }
}

// @req R-STAB-15 R-STAB-4
TEST(StabilityConvergence, Table5_1CoalescencesConverge) {
  // The ten-element coalescences (flutter onsets) are re-located on 20 and 40 elements from the
  // coarser model's value (refine: same indicator, a window of ±0.3).
  const stab::StabilityResult r10 =
      vt::sweep(vt::constant_velocity({10}, stab::Direction::extrusion), 0.0, 36.5);
  ASSERT_EQ(r10.status, la::Status::success);
  for (const stab::CriticalValue& e : r10.critical) {
    if (e.type != stab::EventType::coalescence || e.after != stab::PhasePortrait::unstable_focus) {
      continue;
    }
    const stab::Refined f20 =
        stab::refine(vt::constant_velocity({20}, stab::Direction::extrusion), e, 0.3, 1e-12);
    ASSERT_EQ(f20.status, la::Status::success) << e.label;
    const stab::Refined f40 = stab::refine(vt::constant_velocity({40}, stab::Direction::extrusion),
                                           f20.value, 0.15, 1e-12);
    ASSERT_EQ(f40.status, la::Status::success) << e.label;
    const double d1 = std::abs(e.U - f20.value.U);
    const double d2 = std::abs(f20.value.U - f40.value.U);
    const double p = observed_order(d1, d2, 2.0);
    std::printf("%s: %.8f (10) %.8f (20) %.8f (40)  observed order %.2f\n", e.label.c_str(), e.U,
                f20.value.U, f40.value.U, p);
    EXPECT_LT(d2, d1) << e.label;
    // Absolute bound: the 20 → 40 change below 0.5 % of the value (measured 0.02–0.25 %).
    EXPECT_TRUE(converges_at_order(d1, d2, 2.0, kMinOrder, 5e-3 * f40.value.U)) << e.label;
  }
}

// @req R-SIM-2
TEST(StabilityConvergence, SimilarityValuesConvergeToOddMultiplesOfPi) {
  std::vector<std::vector<double>> u;
  const std::vector<int> meshes{4, 10, 20, 40};
  for (const int n : meshes) {
    u.push_back(divergences(n, true, 26.0));  // four elements: U4 = 25.13 (Table 5.10)
    ASSERT_GE(u.back().size(), 4U) << n << " elements";
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const double exact = (2.0 * static_cast<double>(i) + 1.0) * std::numbers::pi;
    std::printf("U%zu -> %.6f:", i + 1, exact);
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      std::printf("  %d el. %.6f (error %.2e)", meshes[k], u[k][i], std::abs(u[k][i] - exact));
    }
    const double e20 = std::abs(u[2][i] - exact);
    const double e40 = std::abs(u[3][i] - exact);
    const double p = observed_order(e20, e40, 2.0);
    std::printf("  order (20 -> 40) %.2f\n", p);
    EXPECT_LT(std::abs(u[1][i] - exact), std::abs(u[0][i] - exact));
    EXPECT_LT(e20, std::abs(u[1][i] - exact));
    EXPECT_LT(e40, e20);
    // Absolute bound: the 40-element value within 0.1 % of (2i − 1)π (measured ≤ 0.021 %).
    EXPECT_TRUE(converges_at_order(e20, e40, 2.0, kMinOrder, 1e-3 * exact)) << "U" << i + 1;
  }
}

// @req R-SIM-3
TEST(StabilityConvergence, SimilarityModesAreNullVectorsScaledToOne) {
  const flexb::dyn::BeamSystem beam = vt::make_beam({10});
  const stab::FrozenFamily f = stab::parabolic_family(beam, 1.0, vt::kRhoA, vt::kEI);
  const la::Index tip = beam.model().free_dof(beam.model().node_dof(beam.model().tip_node(), 0));
  const std::vector<stab::SimilarityPair> pairs =
      stab::similarity_pairs(f, tip, 10.0, 100, 1e-12);
  ASSERT_EQ(pairs.size(), 2U);
  flexb::dyn::SystemMatrices s;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const la::Vector& S = pairs[i].S;
    f(pairs[i].U, s);
    ASSERT_EQ(S.size(), s.K.rows());
    // A null vector of K_eq at the root-found U_i (residual relative to ‖K‖‖S‖: the root's
    // 1e-12 accuracy times the conditioning).
    EXPECT_LE((s.K * S).norm(), 1e-8 * s.K.norm() * S.norm());
    EXPECT_EQ(pairs[i].status, la::Status::success);
    EXPECT_DOUBLE_EQ(S.cwiseAbs().maxCoeff(), 1.0);  // the sign convention: |S|max = 1, tip > 0
    EXPECT_GT(S(tip), 0.0);
    // Deflections (even DOFs): S_1 does not change sign, S_2 once (Figs. 4.15, 4.16).
    int changes = 0;
    for (la::Index k = 2; k < S.size(); k += 2) {
      changes += (S(k) > 0.0) != (S(k - 2) > 0.0) ? 1 : 0;
    }
    EXPECT_EQ(changes, static_cast<int>(i)) << "S_" << i + 1;
  }
  const stab::SimilarityPair first = stab::first_similarity_pair(beam, 2.0, vt::kRhoA, vt::kEI);
  EXPECT_TRUE(flexb::testing::near(first.U, pairs[0].U, 1e-9));  // U_i does not depend on L
}
