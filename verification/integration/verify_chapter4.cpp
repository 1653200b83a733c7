// Verification of the thesis's Chapter 4 runs (Sec. 4.1–4.4, App. C Table 1, App. F): each test
// names its requirement, its inputs (BeamCase data from the verification catalogue, which cites
// Tables 4.1–4.3) and how the expected value was derived (published table, identity, exact FE
// solution). Runs are shortened or use a constant step where the published quantity does not
// depend on the step control, so that every test stays fast in the coverage and ASan builds;
// each such choice is stated where it is made.
#include "dynamic_equations/beam_system.hpp"
#include "flexb_test_support.hpp"
#include "invariants/invariants.hpp"
#include "rayleigh_damping/rayleigh_damping.hpp"
#include "stability_analysis/families.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "time_integration/time_integration.hpp"
#include "verification_catalogue/beam_runs.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace verify = flexb::verify;
namespace integ = flexb::integ;
namespace inv = flexb::inv;
namespace la = flexb::la;
namespace kin = flexb::kin;
using flexb::testing::observed_order;

namespace {

/// Max |LHS − RHS| and the range of the reference side over a run's rows.
using BalanceStats = verify::BalanceGap;

struct Balances {
  BalanceStats tangential;       // (4.6)
  BalanceStats transverse_shear;  // (4.7), EI Y_XXX(0) of element 1
  BalanceStats transverse_root;   // (4.7), consistent root reaction
  BalanceStats hamiltonian;      // (2.41)/(2.42)
  double energy_start = 0.0;
  double energy_end = 0.0;
  integ::Summary summary;
};

/// Runs a case with a constant step (every output_interval a row) and collects the balances;
/// with_damping: each right-hand side with the damping's power (inv::Options α_c, β_c: the
/// Rayleigh coefficients the system fits at L(t)).
Balances balances(const verify::BeamCase& c, const double dt, const double output_interval,
                  const bool with_damping = false) {
  const flexb::db::Model model = verify::make_model(c);
  const flexb::dyn::BeamSystem system(model);
  integ::Options o = verify::thesis_options(c);
  o.control = integ::StepControl::constant;
  o.dt = dt;
  o.output_interval = output_interval;
  Balances b;
  bool first = true;
  const auto r = verify::run_case(c, o, [&](const verify::RunRow& row) {
    const auto& s = row.sample.state;
    const inv::StateView x{s.t, s.y, s.v, s.a};
    inv::Options damped;
    if (with_damping) {
      flexb::dyn::SystemParts parts;
      const flexb::dyn::FormedTerms f = system.assemble_parts(model.axial_state(s.t), true, parts);
      damped.alpha_c = f.alpha_c;
      damped.beta_c = f.beta_c;
    }
    const inv::Balance q = inv::tangential_momentum(model, x, damped);
    const inv::Balance p = inv::transverse_momentum(model, x, damped);
    const inv::Balance h = inv::hamiltonian_tt(model, x, damped);
    b.tangential.add(q.lhs, q.rhs);
    b.transverse_shear.add(p.rhs, p.lhs);
    b.transverse_root.add(inv::root_reaction(model, x, damped) + p.damping, p.lhs);
    b.hamiltonian.add(h.lhs, h.rhs);
    if (first) {
      b.energy_start = row.energy;
      first = false;
    }
    b.energy_end = row.energy;
  });
  b.summary = r.summary;
  return b;
}

}  // namespace

// App. C Table 1: the jerk-adaptive Newmark runs (J_cr = 1e-5, Δt_0 = 1e-6 s, Yuh–Young's
// modal damping (5.13), root force, 0.024 m initial tip deflection) take the published number
// of steps within ±10 % and the published Δt_min (read as the smallest step after the ×4
// start-up ramp from 1e-6 s) within ±2 %. Here simulation 7 (the shortest run; the eight rows
// together take too long in the coverage build); all eight rows are checks of the catalogue
// (flexb verify), and all pass.
// @req R-RUN-5 R-INT-2
TEST(Chapter4, TableOneStepCountsAndMinimumStep) {
  struct Row {
    bool simulation;
    int k;
    long steps;
    double dt_min;  // s
  };
  // App. C, Table 1 (Δt_min printed in 10⁻³ s with 3–4 digits).
  constexpr std::array<Row, 1> kTable{{{true, 7, 297, 0.2410e-3}}};
  for (const Row& row : kTable) {
    const verify::BeamCase c = row.simulation ? verify::yuh_young_simulation(row.k, true)
                                              : verify::yuh_young_test_case(row.k, true);
    const auto r = verify::run_case(c, verify::thesis_options(c));
    ASSERT_EQ(r.summary.status, integ::Status::completed) << c.id;
    const double steps = static_cast<double>(r.summary.steps);
    EXPECT_TRUE(flexb::testing::near(steps, static_cast<double>(row.steps), 0.10)) << c.id;
    EXPECT_TRUE(flexb::testing::near(r.summary.dt_min_after_start, row.dt_min, 0.02)) << c.id;
  }
}

// Sec. 4.1.2, Figs. 4.9, 4.10: without damping the energy (4.5) rises in retraction (test
// case 1) and falls in extrusion (test case 2). Shortened to 0.5 s with a constant Δt = 1e-3 s
// (the trend does not depend on the step control; measured ×1.27 and ×0.8 over 1.4 s). Not only
// the end values: the energy's minimum and maximum over each 0.1 s window rise (fall) from
// window to window — the steady trend the figures show (measured over the full 1.4 s too).
// @req R-RUN-2 R-INV-1
TEST(Chapter4, EnergyRisesInRetractionFallsInExtrusion) {
  const auto windows = [](const int k) {
    verify::BeamCase c = verify::yuh_young_test_case(k, false);
    c.t_end = 0.5;
    integ::Options o = verify::thesis_options(c);
    o.control = integ::StepControl::constant;
    o.dt = 1e-3;
    o.output_interval = 5e-3;
    std::array<std::array<double, 2>, 5> w{};  // {min, max} per 0.1 s
    for (auto& x : w) {
      x = {HUGE_VAL, -HUGE_VAL};
    }
    (void)verify::run_case(c, o, [&](const verify::RunRow& row) {
      const auto i = std::min<std::size_t>(4, static_cast<std::size_t>(row.sample.state.t / 0.1));
      w[i] = {std::min(w[i][0], row.energy), std::max(w[i][1], row.energy)};
    });
    return w;
  };
  const auto retraction = windows(1);
  const auto extrusion = windows(2);
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_GT(retraction[i][0], retraction[i - 1][0]) << "window " << i;
    EXPECT_GT(retraction[i][1], retraction[i - 1][1]) << "window " << i;
    EXPECT_LT(extrusion[i][0], extrusion[i - 1][0]) << "window " << i;
    EXPECT_LT(extrusion[i][1], extrusion[i - 1][1]) << "window " << i;
  }
  EXPECT_GT(retraction[4][1], 1.1 * retraction[0][1]);
}

// Sec. 4.1.3, Figs. 4.11–4.14, test case 1 without damping: the two sides of (4.6) agree within
// 5 % (4 elements) and 2 % (10 elements) of the right-hand side's range; (4.7) with the cubic's
// shear EI·Y_XXX(0) is visibly worse with 4 elements than with 10, while the consistent root
// reaction balances the momentum rate to round-off (an identity of the FE equations when the
// free rows are in equilibrium, as Newmark's equilibrium at t + Δt makes them). Shortened to
// 0.3 s (1.4 periods of mode 1) with a constant Δt = 5e-4 s and rows every 5 ms: with
// 5e-5 … 5e-4 s the balances move by < 0.5 %-points (the mesh error dominates); over the full 1.4 s they are 2.3 %/0.3 %
// ((4.6)) and 8.4 %/3.5 % ((4.7), shear).
// @req R-INV-2 R-INV-3 R-INV-4
TEST(Chapter4, MomentumBalancesOfTestCaseOne) {
  verify::BeamCase tc1 = verify::yuh_young_test_case(1, false, 4);
  tc1.t_end = 0.3;
  const Balances b4 = balances(tc1, 5e-4, 5e-3);
  tc1.elements = 10;
  const Balances b10 = balances(tc1, 5e-4, 5e-3);
  EXPECT_LE(b4.tangential.relative(), 0.05);
  EXPECT_LE(b10.tangential.relative(), 0.02);
  // Shear-based (4.7): visibly off with 4 elements, less with 10 (measured 7.8 % and 5.3 % here;
  // 8.4 % and 3.5 % over the full run with Δt = 2e-4 s): the text's claim is qualitative, so the
  // 10-element error must be below 0.8 of the 4-element one.
  EXPECT_GT(b4.transverse_shear.relative(), 0.05);
  EXPECT_LT(b10.transverse_shear.relative(), 0.8 * b4.transverse_shear.relative());
  // Consistent reaction: round-off of the Richardson difference (≈ 1e-11 of the range).
  EXPECT_LE(b4.transverse_root.relative(), 1e-8);
  EXPECT_LE(b10.transverse_root.relative(), 1e-8);
  // (2.41) with L̈ = 0: mesh error only (measured 0.14 %, 0.02 %).
  EXPECT_LE(b4.hamiltonian.relative(), 0.01);
  EXPECT_LE(b10.hamiltonian.relative(), 0.01);
}

// The balances with physical damping: test case 1 with Yuh–Young's damping (5.13) as the thesis
// ran it (C_p = α_c M + β_c K refitted at each L, Eq. 4.2), 4 elements, shortened to 0.3 s with
// Δt = 5e-4 s as the undamped test above. The statements (2.35), (2.46), (2.41) have no damping;
// the FE equations do, so each right-hand side gains the damping force's power on the
// balance's test function (interfaces/invariants.md). Without that term (2.41) misses by more
// than the signal's whole range (the full run: a gap of 1.1e-3 W against dH/dt of at most
// 7.8e-4 W, the two sides of opposite sign); with it the three balances agree as the undamped
// ones do: (2.41) within 1 % of the range (the undamped bound, the mesh error), (4.6) within
// 5 %, and (4.7) with the damped root reaction to 1e-8 of the range (the identity of the FE
// equations, now with C_p in the free rows).
// @req R-INV-2 R-INV-3 R-INV-4 R-INV-5
TEST(Chapter4, DampedBalancesOfTestCaseOne) {
  verify::BeamCase tc1 = verify::yuh_young_test_case(1, true, 4);
  tc1.t_end = 0.3;
  const Balances without = balances(tc1, 5e-4, 5e-3, false);
  const Balances with = balances(tc1, 5e-4, 5e-3, true);
  EXPECT_GT(without.hamiltonian.relative(), 1.0);
  EXPECT_GT(without.transverse_root.relative(), 1e-3);
  EXPECT_LE(with.hamiltonian.relative(), 0.01);
  EXPECT_LE(with.tangential.relative(), 0.05);
  EXPECT_LE(with.transverse_root.relative(), 1e-8);
}

// Sec. 4.1.3: with 10 elements the balances also hold at 10 m/s and 1 g (L = 0.5 + 10t +
// 9.81t²/2 over 0.05 s, constant Δt = 1e-4 s, rows every 1 ms). (4.6) with the root-force term of the SRS (IM:tangentialMomentum)
// within 5 % of the range (measured 3.2 %; the mesh error: 9.7 % with 4 elements, so it falls
// with the mesh); (4.7) with the consistent reaction to round-off; (2.42) for the
// acceleration-field cause (the statement's Lagrangian (2.24)) within 3 % (time-step error
// included: 2.05 % at Δt = 1e-4 s, 1.1 % at 2e-5 s).
// @req R-INV-2 R-INV-3 R-INV-4
TEST(Chapter4, BalancesAtTenMetresPerSecondAndOneG) {
  verify::BeamCase c = verify::yuh_young_test_case(1, false, 10);
  c.profile = kin::polynomial(0.5, 10.0, 9.81);
  c.t_end = 0.05;
  const Balances b10 = balances(c, 1e-4, 1e-3);
  verify::BeamCase c4 = c;
  c4.elements = 4;
  const Balances b4 = balances(c4, 1e-4, 1e-3);
  EXPECT_LE(b10.tangential.relative(), 0.05);
  EXPECT_LT(b10.tangential.relative(), 0.5 * b4.tangential.relative());
  EXPECT_LE(b10.transverse_root.relative(), 1e-8);
  c.cause = flexb::db::Cause::acceleration_field;
  const Balances field = balances(c, 1e-4, 1e-3);
  EXPECT_LE(field.hamiltonian.relative(), 0.03);  // measured 2.05 % with Δt = 1e-4 s, 1.1 % with 2e-5 s
  EXPECT_LE(field.tangential.relative(), 0.05);
}

// R-INT-5 on the beam: a constant-length undamped beam (L = 0.6 m) conserves the energy (4.5)
// to 1e-8 relative over 10⁴ steps, constant and jerk-adaptive (average acceleration conserves it
// exactly in exact arithmetic; the bound allows 10⁴ steps of round-off). One element, so that
// 2·10⁴ steps stay fast in the coverage build (the identity does not depend on the mesh).
// @req R-INT-5 R-INV-1
TEST(Chapter4, ConstantLengthBeamConservesEnergy) {
  verify::BeamCase c;
  c.elements = 1;
  c.profile = kin::polynomial(0.6, 0.0, 0.0);
  c.cause = flexb::db::Cause::acceleration_field;
  c.t_end = 1.0;
  for (const auto control : {integ::StepControl::constant, integ::StepControl::jerk}) {
    integ::Options o = verify::thesis_options(c);
    o.control = control;
    o.dt = 1e-4;
    o.jerk_critical = 3e-8;  // ≥ 10⁴ variable steps (asserted below)
    // Every step end (interval 0): the identity is the method's, at its step ends; rows on a
    // grid are interpolated within the steps and carry the interpolant's O(h⁴) error too.
    o.output_interval = 0.0;
    double e0 = -1.0;
    double worst = 0.0;
    const auto r = verify::run_case(c, o, [&](const verify::RunRow& row) {
      if (e0 < 0.0) {
        e0 = row.energy;
      }
      worst = std::max(worst, std::abs(row.energy - e0) / e0);
    });
    EXPECT_GE(r.summary.steps, 10000) << integ::to_string(control);
    EXPECT_LE(worst, 1e-8) << integ::to_string(control);
    if (control == integ::StepControl::jerk) {
      EXPECT_LT(r.summary.dt_min_after_start, 0.7 * r.summary.dt_max);
    }
  }
}

// Sec. 4.1.4: the similarity run. U_1 of the FE model tends to the continuum's π (within 1 %
// with 4 elements, closer with 10; Table 5.10 prints 3.16 and 3.14, we find 3.1547 and 3.1435 —
// the four-element value rounds to 3.15, a last-digit disagreement with the table, which the
// stability analysis checks); the generator of the exact FE solution in
// τ = ln L does not depend on L (identity, round-off); the exact solution's maximum tip
// deviation from L = 1 m to 38.8 m with S_1 scaled to a largest component of 1: 0.09 m and
// 0.01 m (±0.005 m, half a unit of the printed digit).
// @req R-RUN-3
TEST(Chapter4, SimilarityRunExactSolution) {
  constexpr double kPi = 3.14159265358979323846;
  double previous_gap = HUGE_VAL;
  const std::array<double, 2> kDeviation{0.09, 0.01};
  const std::array<int, 2> kElements{4, 10};
  for (std::size_t i = 0; i < 2; ++i) {
    const int n = kElements[i];
    const auto p = flexb::stab::first_similarity_pair(n, verify::kYuhYoungRhoA, verify::kYuhYoungEI);
    ASSERT_EQ(p.status, la::Status::success) << n;
    const double eta = flexb::stab::similarity_eta(p.U, verify::kYuhYoungRhoA, verify::kYuhYoungEI);
    EXPECT_LT(std::abs(p.U - kPi), 0.01 * kPi) << n;
    EXPECT_LT(std::abs(p.U - kPi), previous_gap) << n;
    previous_gap = std::abs(p.U - kPi);
    EXPECT_DOUBLE_EQ(p.S.cwiseAbs().maxCoeff(), 1.0);
    const la::Matrix g1 =
        verify::similarity_generator(n, verify::kYuhYoungRhoA, verify::kYuhYoungEI, eta, 1.0);
    const la::Matrix g7 =
        verify::similarity_generator(n, verify::kYuhYoungRhoA, verify::kYuhYoungEI, eta, 7.0);
    EXPECT_LE(la::max_abs(g1 - g7), 1e-12 * la::max_abs(g1));
    const auto e =
        verify::similarity_exact(n, verify::kYuhYoungRhoA, verify::kYuhYoungEI, eta, 1.0, p.S);
    std::vector<double> Ls;
    for (int k = 0; k <= 2000; ++k) {
      Ls.push_back(std::exp(std::log(38.8) * k / 2000.0));
    }
    const auto tips = verify::similarity_exact_tip(e, Ls);
    double deviation = 0.0;
    for (const double t : tips) {
      deviation = std::max(deviation, std::abs(t - tips.front()));
    }
    EXPECT_NEAR(deviation, kDeviation[i], 0.005) << n;  // computed 0.0909, 0.0107
  }
}

// Newmark converges at order 2 to the exact FE solution of the similarity run (constant steps
// in t; shortened to L = 1 … 1.1 m so that the test is fast; 150, 300, 600 steps are in the
// asymptotic range — coarser steps are not, because of the model's high modes; order ≥ 2 − 0.1).
// @req R-RUN-3 R-INT-1
TEST(Chapter4, NewmarkConvergesToExactSimilaritySolution) {
  const int n = 4;
  const auto p = flexb::stab::first_similarity_pair(n, verify::kYuhYoungRhoA, verify::kYuhYoungEI);
  const double eta = flexb::stab::similarity_eta(p.U, verify::kYuhYoungRhoA, verify::kYuhYoungEI);
  verify::BeamCase c;
  c.elements = n;
  c.profile = kin::parabolic(eta);
  c.cause = flexb::db::Cause::acceleration_field;
  c.initial = verify::InitialKind::similarity_1;
  c.tip_deflection = 1.0;
  c.t_start = 1.0 / (eta * eta);
  c.t_end = 1.1 * 1.1 / (eta * eta);
  const auto exact =
      verify::similarity_exact(n, verify::kYuhYoungRhoA, verify::kYuhYoungEI, eta, 1.0, p.S);
  std::vector<double> errors;
  for (const int steps : {150, 300, 600}) {
    integ::Options o = verify::thesis_options(c);
    o.control = integ::StepControl::constant;
    o.dt = (c.t_end - c.t_start) / steps;
    std::vector<double> Ls;
    std::vector<double> tips;
    (void)verify::run_case(c, o, [&](const verify::RunRow& row) {
      Ls.push_back(std::max(row.L, 1.0));
      tips.push_back(row.tip_y);
    });
    const auto ref = verify::similarity_exact_tip(exact, Ls);
    double e = 0.0;
    for (std::size_t k = 0; k < tips.size(); ++k) {
      e = std::max(e, std::abs(tips[k] - ref[k]));
    }
    errors.push_back(e);
  }
  // Absolute bounds (the tip of S_1 is 1): 1.6e-5 at 300 steps and 4e-6 at 600, four times the
  // errors measured (4.0e-6, 9.9e-7).
  EXPECT_TRUE(flexb::testing::converges_at_order(errors[0], errors[1], 2.0, 1.9, 1.6e-5));
  EXPECT_TRUE(flexb::testing::converges_at_order(errors[1], errors[2], 2.0, 1.9, 4e-6));
}

// Sec. 4.2: a tip mass of 10 % of the protruding beam's mass at t = 0 lowers the frequency: the
// mean half period of test case 4 grows (damped thesis run: 0.078 s → 0.093 s). Shortened to
// 0.6 s with a constant Δt = 1e-3 s and no damping (the period does not depend on either).
// @req R-RUN-4
TEST(Chapter4, TipMassLowersTheFrequency) {
  const auto half_period = [](const verify::RunResult& r) {
    const auto& z = r.tip_crossings;
    return (z.back() - z.front()) / static_cast<double>(z.size() - 1);
  };
  verify::BeamCase tc4 = verify::yuh_young_test_case(4, false);
  tc4.t_end = 0.6;
  integ::Options o = verify::thesis_options(tc4);
  o.control = integ::StepControl::constant;
  o.dt = 1e-3;
  const auto plain = verify::run_case(tc4, o);
  tc4.tip_mass = 0.1 * tc4.rho_A * tc4.profile.at(0.0).L;
  const auto heavy = verify::run_case(tc4, o);
  ASSERT_GE(plain.tip_crossings.size(), 3U);
  ASSERT_GE(heavy.tip_crossings.size(), 3U);
  EXPECT_GT(half_period(heavy), 1.1 * half_period(plain));
}

// App. F: L = 0.2 + t runs through the divergence at U_1 ≈ 4.01 (t ≈ 9.1 s) and is reported as
// completed, with the tip amplitude growing after the onset: from the 0.024 m tip-load shape
// (the text does not give the initial deflection), U from 0.087 to 6.14 (t = 0 … 14 s), the
// maximum |tip| of each second from t = 10 s to 13 s exceeds that of the second before (measured
// 0.072 → 0.121 m). Jerk rule with J_cr = 1e-2 instead of 1e-5 (4846 steps instead of 24368;
// the amplitudes move by < 15 %, the growth is physics, not step control).
// @req R-RUN-6 R-INT-6
TEST(Chapter4, DivergenceRunCompletesWithGrowth) {
  verify::BeamCase c;
  c.id = "AppF";
  c.profile = kin::polynomial(0.2, 1.0, 0.0);
  c.cause = flexb::db::Cause::acceleration_field;
  c.t_end = 14.0;
  integ::Options o = verify::thesis_options(c);
  o.jerk_critical = 1e-2;
  std::array<double, 14> amplitude{};  // max |tip| in each second
  const auto r = verify::run_case(c, o, [&](const verify::RunRow& row) {
    const auto k = static_cast<std::size_t>(std::min(13.0, std::floor(row.sample.state.t)));
    amplitude[k] = std::max(amplitude[k], std::abs(row.tip_y));
  });
  EXPECT_EQ(r.summary.status, integ::Status::completed);
  for (std::size_t k = 10; k < 14; ++k) {
    EXPECT_GT(amplitude[k], amplitude[k - 1]) << "second " << k;
  }
  EXPECT_GT(r.max_abs_tip, 4.0 * 0.024);
}


// A run through a divergence under the jerk rule completes: the root-force cause with
// L = 0.5 + 500 t² (L̈ = 1000 m/s², starting at rest) buckles under its axial inertia load and
// grows by 2.4e9 over 0.2 s. J_cr relative to the state above 1 (R-INT-12) completes it in 1690
// steps (measured), within a budget of 3000; the thesis's absolute J_cr (jerk_scale = +inf) shrinks
// the step as the amplitude grows (2e-8 s at t = 0.27 s in the full run) and uses the budget up
// before t = 0.2 s. The growth agrees with a constant-step run of 1e-4 s to 2 %: measured
// against 1e-5 s steps (2.4000e9), the jerk run is 0.5 % off and the 1e-4 s run 0.3 %.
// @req R-INT-12 R-INT-6
TEST(Chapter4, RootForceDivergenceCompletesUnderTheJerkRule) {
  verify::BeamCase c;
  c.id = "RootForceDivergence";
  c.profile = kin::polynomial(0.5, 0.0, 1000.0);
  c.cause = flexb::db::Cause::root_force;
  c.t_end = 0.2;
  integ::Options o = verify::thesis_options(c);
  o.max_steps = 3000;
  const auto jerk = verify::run_case(c, o);
  ASSERT_EQ(jerk.summary.status, integ::Status::completed) << jerk.summary.message;
  integ::Options constant = o;
  constant.control = integ::StepControl::constant;
  constant.dt = 1e-4;
  const auto reference = verify::run_case(c, constant);
  ASSERT_EQ(reference.summary.status, integ::Status::completed);
  EXPECT_GT(reference.summary.growth, 1e9);
  EXPECT_TRUE(flexb::testing::near(jerk.summary.growth, reference.summary.growth, 0.02));
  o.jerk_scale = HUGE_VAL;  // the absolute rule of App. C II
  const auto absolute = verify::run_case(c, o);
  EXPECT_EQ(absolute.summary.status, integ::Status::budget_exceeded);
  EXPECT_LT(absolute.summary.t_reached, c.t_end);
}

// R-RUN-1: the shipped scenes scenes/ch4-yuh-young-*.toml carry the data of the catalogue's
// cases (Tables 4.1, 4.2), so `flexb run` on a scene and `flexb verify` run the same thing.
// @req R-RUN-1
TEST(Chapter4, ScenesCarryTheCatalogueData) {
  const std::string dir = std::string(FLEXB_SOURCE_DIR) + "/scenes/";
  for (int k = 1; k <= 4; ++k) {
    const toml::table t = toml::parse_file(dir + "ch4-yuh-young-tc" + std::to_string(k) + ".toml");
    const verify::BeamCase c = verify::yuh_young_test_case(k, true);
    const auto& p = std::get<kin::Polynomial>(c.profile.parameters());
    EXPECT_EQ(t["axial"]["L0"].value<double>(), p.L0) << k;
    EXPECT_EQ(t["axial"]["v"].value<double>(), p.v) << k;
    EXPECT_EQ(t["axial"]["a"].value<double>(), p.a) << k;
    EXPECT_EQ(t["time"]["end"].value<double>(), c.t_end) << k;
    EXPECT_EQ(t["initial"]["tip_deflection"].value<double>(), c.tip_deflection) << k;
    EXPECT_EQ(t["beam"]["rho_A"].value<double>(), c.rho_A) << k;
    EXPECT_EQ(t["beam"]["EI"].value<double>(), c.EI) << k;
    EXPECT_EQ(t["damping"]["model"].value<std::string>(), "yuh-young") << k;
  }
  for (const int k : {1, 3, 5, 7}) {
    const toml::table t =
        toml::parse_file(dir + "ch4-yuh-young-sim" + std::to_string(k) + ".toml");
    const verify::BeamCase c = verify::yuh_young_simulation(k, true);
    const auto& p = std::get<kin::SmoothRamp>(c.profile.parameters());
    EXPECT_EQ(t["axial"]["L0"].value<double>(), p.L0) << k;
    EXPECT_EQ(t["axial"]["c"].value<double>(), p.c) << k;
    EXPECT_EQ(t["axial"]["tau"].value<double>(), p.tau) << k;
    EXPECT_EQ(t["time"]["end"].value<double>(), c.t_end) << k;
  }
  for (const char* name : {"ch4-similarity-n4", "ch4-similarity-n10", "ch4-tip-mass-tc4",
                           "ch4-tip-mass-sim7", "ch4-suppression-tc1", "ch4-suppression-tc2",
                           "ch4-divergence-appf"}) {
    EXPECT_NO_THROW((void)toml::parse_file(dir + name + ".toml")) << name;
  }
}

// The catalogue's Chapter 4 checks (the similarity run) pass; the long ones are exercised by
// flexb verify (their Table 1 rows pass, Table 4.3 is a documented disagreement).
// @req R-RUN-3 R-VER-1
TEST(Chapter4, CatalogueChecksPass) {
  const auto checks = verify::chapter4_checks();
  ASSERT_EQ(checks.size(), 2U);
  for (const auto& c : checks) {
    EXPECT_EQ(c.verdict, verify::Verdict::pass) << c.id << ": " << c.computed;
  }
}

// NFR-INT-1's speed-up of the damped runs: ω1, ω2 of the Rayleigh damping come from the exact
// scaling ω ∝ 1/L² (one eigen-solve per model) instead of an eigen-solve at every L. The
// damping coefficients the assembly uses must equal those from a direct eigen-solve at L to
// round-off, for 4 and 10 elements over test case 1's lengths and beyond. Round-off here is
// that of a backward-stable symmetric eigen-solve: the absolute error of λ is ~ε·λ_max, so
// λ1 = ω1² carries a relative error ~ε·λ_max/λ1 (measured differences 1e-13 … 1e-12 with 10
// elements); the bound is 64·ε·λ_max/λ1. With a tip mass (no such scaling: the tip mass does
// not grow with L) the assembly must not use it — the comparison would fail by percents there.
// @req NFR-INT-1 R-INT-1
TEST(Chapter4, ScaledFrequenciesEqualDirectSolve) {
  for (const int n : {4, 10}) {
    for (const double tip_mass : {0.0, 0.002}) {
      verify::BeamCase c = verify::yuh_young_test_case(1, true, n);
      c.tip_mass = tip_mass;
      const flexb::db::Model model = verify::make_model(c);
      const flexb::dyn::BeamSystem sys(model);
      flexb::dyn::SystemMatrices m;
      for (const double L : {0.2, 0.365, 0.525, 1.0, 3.7}) {
        const flexb::dyn::FormedTerms f = sys.assemble(flexb::db::AxialState{L, -0.1, 0.0}, m);
        const flexb::dyn::ModalResult modes = flexb::dyn::natural_frequencies(model, L);
        const auto xi = flexb::damp::yuh_young_ratios(L, modes.omega(0), modes.omega(1));
        const auto rc =
            flexb::damp::rayleigh_coefficients(xi.xi1, xi.xi2, modes.omega(0), modes.omega(1));
        ASSERT_TRUE(f.damping);
        const double w_ratio = modes.omega(modes.omega.size() - 1) / modes.omega(0);
        const double tol = 64.0 * std::numeric_limits<double>::epsilon() * w_ratio * w_ratio;
        EXPECT_TRUE(flexb::testing::near(f.alpha_c, rc.alpha, tol))
            << n << " elements, m = " << tip_mass << ", L = " << L;
        EXPECT_TRUE(flexb::testing::near(f.beta_c, rc.beta, tol))
            << n << " elements, m = " << tip_mass << ", L = " << L;
      }
    }
  }
}

// NFR-INT-2: at equal accuracy the error-controlled Newmark needs fewer steps than the jerk
// rule. Test case 1 with its damping, shortened to 0.3 s so that the test stays seconds long in
// the coverage build (the full 1.4 s run is bench_integration's BM_ErrorVsJerkStepRatio).
// Accuracy = the max tip error, sampled every 10 ms, against a converged reference (Richardson
// extrapolation R(h) of constant steps, h = 5e-4 s). The reference's error estimate |R(h) − R(2h)|
// bounds the error of R(2h); R(h) is O(h⁴), 16× better, so an estimate < 20 % of the jerk run's
// error leaves the reference < 1.3 % of it: it cannot decide the comparison (the ratio is the
// same to 3 digits with h = 2.5e-4 and 1e-3 s). The error-controlled steps at exactly the jerk
// run's error are interpolated in (log error, log steps) between the two bracketing tolerances
// of a quarter-decade sequence (the earlier benchmark matched errors only within 10 %, which
// for a second-order method is a 5 % difference in steps — as large as the effect). Measured:
// jerk 411 steps, error control 374 (ratio 0.91), a constant step 0.78; over 1.4 s: 1289,
// 1228 (0.953), 0.76. The assertion is the requirement's: ratio < 1.
// @req NFR-INT-2 R-INT-3
TEST(Chapter4, ErrorControlNeedsFewerStepsThanJerkAtEqualAccuracy) {
  constexpr double kInterval = 0.01;  // s
  verify::BeamCase c = verify::yuh_young_test_case(1, true);
  c.t_end = 0.3;
  const verify::TipReference reference = verify::converged_tip_reference(c, 5e-4, kInterval);
  const verify::TipSamples jerk = verify::sampled_tip(c, verify::thesis_options(c), kInterval);
  ASSERT_EQ(jerk.summary.status, integ::Status::completed);
  const double jerk_error = verify::max_difference(jerk.tip, reference.tip);
  EXPECT_LT(reference.error_estimate, 0.2 * jerk_error);
  std::vector<double> tolerances;
  for (int k = 16; k <= 24; ++k) {
    tolerances.push_back(std::pow(10.0, -0.25 * k));  // 1e-4 … 1e-6
  }
  const verify::WorkAtError w = verify::work_at_error(
      [&](const double tol) {
        integ::Options o = verify::thesis_options(c);
        o.control = integ::StepControl::error;
        o.tolerance = tol;
        return verify::sampled_tip(c, o, kInterval);
      },
      tolerances, reference.tip, jerk_error);
  ASSERT_TRUE(w.bracketed);
  // The interpolation is local: the bracketing runs lie within a factor 1.5 of the jerk's error.
  EXPECT_LT(w.error_coarse, 1.5 * jerk_error);
  EXPECT_GT(w.error_fine, jerk_error / 1.5);
  EXPECT_LT(w.steps, static_cast<double>(jerk.summary.steps))
      << "error control " << w.steps << " steps, jerk " << jerk.summary.steps;
}

// R-RUN-8: App. C Table 1's runs, the part the table does not print — their accuracy, and
// what the step count would be without damping. Simulation 7 here (the shortest run); all eight
// rows are checks of the catalogue's long list (TableC1/*/tip_error). Accuracy: max tip error
// (every 10 ms) against a Richardson reference (h = 5e-4 s; estimate < 20 % of the error, so
// the reference is < 1.3 % of it — see the test above; measured 13 %) below 2 % of the run's
// largest |tip| (the Ch. 4 figures resolve about 1 % of their full scale; measured 0.13 %).
// Without damping the jerk rule resolves the high modes that Yuh–Young's β_c K damps out, and
// needs > 5× the steps (measured 1987 against 316; test cases: ≈ 21×), evidence that Table 1's
// counts (297 here) come from damped runs, as Sec. 4.1.1 says.
// @req R-RUN-8 R-RUN-5
TEST(Chapter4, TableOneRunsAccuracyAndUndampedSteps) {
  constexpr double kInterval = 0.01;  // s
  const verify::BeamCase damped = verify::yuh_young_simulation(7, true);
  const verify::TipReference reference = verify::converged_tip_reference(damped, 5e-4, kInterval);
  const verify::TipSamples run =
      verify::sampled_tip(damped, verify::thesis_options(damped), kInterval);
  const double error = verify::max_difference(run.tip, reference.tip);
  double amplitude = 0.0;
  for (const double y : reference.tip) {
    amplitude = std::max(amplitude, std::abs(y));
  }
  EXPECT_LT(reference.error_estimate, 0.2 * error);
  EXPECT_LT(error, 0.02 * amplitude);
  const verify::BeamCase undamped = verify::yuh_young_simulation(7, false);
  const auto free = verify::run_case(undamped, verify::thesis_options(undamped));
  ASSERT_EQ(free.summary.status, integ::Status::completed);
  EXPECT_GT(free.summary.steps, 5 * run.summary.steps);
}
