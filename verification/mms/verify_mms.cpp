// Verification by the method of manufactured solutions (Roache 1998; Oberkampf & Roy 2010,
// Ch. 5–6): the finite-element model of the moving-domain PDE (2.5) — moving Hermite elements
// (Ch. 3), the load vector of a distributed source and tip loads (R-ASSY-10) — driven by the
// source that makes Y = ε sin(ωt + φ0)(1 − cos(κX/L(t))) the exact solution
// (manufactured_solution.hpp), for L(t) extending and retracting with L̇, L̈ ≠ 0 and both axial
// causes (a = L̈, a = 0). Observed orders of the error at t_end against the theory:
//  - space: 4 for the nodal deflections of cubic Hermite elements in this dynamic problem (the
//    Ritz projection of the bending form is the Hermite interpolant, nodally exact; what is left
//    is driven by the L² error O(h⁴) of the interpolant in the inertia and axial terms, so the
//    nodal error is O(h⁴): no superconvergence beyond the L² order here, unlike the static
//    beam, whose nodal values are exact);
//  - time, against the same mesh's semi-discrete solution (a fine-step Radau IIA run): 2 for
//    Newmark's average acceleration and for generalised-α; 5, the classical order, for
//    Radau IIA on a mesh whose excited modes are resolved or stiff (docs/verification-mms.md
//    says where it is not).
// Every run: Yuh & Young's beam, t from 0 to 0.2 s, constant step (mms_runs.hpp).
#include "manufactured_solution.hpp"
#include "mms_runs.hpp"

#include "flexb_test_support.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

using flexb::db::Cause;
using flexb::integ::Method;
using flexb::mms::ManufacturedSolution;
using flexb::testing::observed_order;

/// The two profiles, extending and retracting, with the cause given (both causes: four cases).
std::array<ManufacturedSolution, 2> mms_cases(const Cause cause) {
  return {ManufacturedSolution(flexb::mms::extending(), cause, flexb::mms::kRhoA,
                               flexb::mms::kEI),
          ManufacturedSolution(flexb::mms::retracting(), cause, flexb::mms::kRhoA,
                               flexb::mms::kEI)};
}

/// |p − expected| ≤ band for the observed order p of one refinement, both errors finite > 0.
::testing::AssertionResult order_within(const double coarse, const double fine,
                                        const double ratio, const double expected,
                                        const double band) {
  const double p = observed_order(coarse, fine, ratio);
  if (std::isfinite(p) && coarse > 0.0 && fine > 0.0 && std::abs(p - expected) <= band) {
    return ::testing::AssertionSuccess() << "p = " << p;
  }
  return ::testing::AssertionFailure() << "errors " << coarse << " → " << fine << " (ratio "
                                       << ratio << "): observed order " << p << ", expected "
                                       << expected << " ± " << band;
}

/// The space study of one cause: 2, 4, 8, 16 elements, Radau IIA at Δt = 6.25 ms, whose time
/// error on the 16-element beam (2.6e-12 m, against a 0.1 ms run) is 0.4 % of the spatial
/// error (6e-10 m): it moves the observed order by 0.006.
void check_space_order(const Cause cause) {
  constexpr double kDt = 0.00625;
  // The band ±0.3 around 4: the observed orders of the two finest refinements are 4.05–4.22
  // (pre-asymptotic terms O(h⁵) still visible at 4 → 8; 2 → 4, 4.51–4.65, is not asserted:
  // reported in docs/verification-mms.md); the 16-element error at most 2e-9 m,
  // 3× the largest measured (6.8e-10 m), so that an error constant far too large fails.
  constexpr double kBand = 0.3;
  constexpr double kFineBound = 2e-9;
  const std::array<std::string, 2> names{"extending", "retracting"};
  const std::array<ManufacturedSolution, 2> cases = mms_cases(cause);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const ManufacturedSolution& mms = cases[c];
    const std::string& profile = names[c];
    std::vector<flexb::mms::RunError> e;
    for (const int n : {2, 4, 8, 16}) {
      e.push_back(flexb::mms::mms_run(mms, n, Method::radau_iia, kDt));
      ASSERT_TRUE(e.back().completed) << n;
    }
    for (std::size_t k = 1; k + 1 < e.size(); ++k) {
      EXPECT_TRUE(order_within(e[k].tip, e[k + 1].tip, 2.0, 4.0, kBand)) << profile << " " << k;
      EXPECT_TRUE(order_within(e[k].nodal_max, e[k + 1].nodal_max, 2.0, 4.0, kBand))
          << profile << " " << k;
    }
    EXPECT_LT(e.back().nodal_max, kFineBound) << profile;
  }
}

}  // namespace

// The derivatives of the manufactured Y that build the source (chain rule through ξ = X/L(t))
// agree with central differences of the next lower one. Step h = 1e-5 (s or m): truncation
// h²/6·|next derivative| ≤ 2e-9 (the derivatives here are below 1e2 in SI units), round-off
// ε·|f|/h ≤ 1e-10; tolerance 1e-6 absolute, far above both and far below a wrong or dropped
// term of the chain rule (the smallest, e.g. ε s ψ' ξ_tt in Y_tt, is about 1e-2 away from the
// root). Both profiles; the root conditions (2.10) exactly; the tip loads' signs as (2.6).
// @req R-VER-2
TEST(ManufacturedSolution, DerivativesAgreeWithFiniteDifferences) {
  constexpr double h = 1e-5;
  constexpr double kTol = 1e-6;
  using P = flexb::mms::Partials;
  for (const ManufacturedSolution& mms : mms_cases(Cause::root_force)) {
    for (const double t : {0.01, 0.07, 0.2}) {
      const double L = mms.profile().at(t).L;
      for (const double X : {0.1 * L, 0.6 * L, L}) {
        const P d = mms.at(t, X);
        const auto in_t = [&](double P::*f) {
          return (mms.at(t + h, X).*f - mms.at(t - h, X).*f) / (2.0 * h);
        };
        const auto in_X = [&](double P::*f) {
          return (mms.at(t, X + h).*f - mms.at(t, X - h).*f) / (2.0 * h);
        };
        EXPECT_NEAR(d.Y_t, in_t(&P::Y), kTol) << t << " " << X;
        EXPECT_NEAR(d.Y_tt, in_t(&P::Y_t), kTol) << t << " " << X;
        EXPECT_NEAR(d.Y_X, in_X(&P::Y), kTol) << t << " " << X;
        EXPECT_NEAR(d.Y_tX, in_t(&P::Y_X), kTol) << t << " " << X;
        EXPECT_NEAR(d.Y_tX, in_X(&P::Y_t), kTol) << t << " " << X;
        EXPECT_NEAR(d.Y_XX, in_X(&P::Y_X), kTol) << t << " " << X;
        EXPECT_NEAR(d.Y_XXX, in_X(&P::Y_XX), kTol) << t << " " << X;
        EXPECT_NEAR(d.Y_XXXX, in_X(&P::Y_XXX), kTol) << t << " " << X;
      }
      EXPECT_EQ(mms.at(t, 0.0).Y, 0.0);
      EXPECT_EQ(mms.at(t, 0.0).Y_X, 0.0);
      const flexb::dyn::TipLoad tip = mms.tip(t);
      EXPECT_EQ(tip.force, -flexb::mms::kEI * mms.at(t, L).Y_XXX);
      EXPECT_EQ(tip.moment, flexb::mms::kEI * mms.at(t, L).Y_XX);
      EXPECT_NE(tip.force, 0.0);  // the tip conditions (2.11) do not hold: the loads are needed
    }
  }
}

// Space, the acceleration-field cause (a = 0): observed order 4 ± 0.3 of the tip and the
// largest nodal deflection error (check_space_order says why the band and the bound).
// @req R-VER-2
TEST(MmsSpace, AccelerationFieldConvergesAtOrderFour) { check_space_order(Cause::acceleration_field); }

// Space, the root-force cause (a = L̈: the axial load and k2 of (3.23) act).
// @req R-VER-2
TEST(MmsSpace, RootForceConvergesAtOrderFour) { check_space_order(Cause::root_force); }

// The study can fail: the source of the root-force cause (a = L̈) driving the model of the
// acceleration-field cause (no axial load, k2 absent) — an axial term of the wrong size, as a
// sign or factor error in k2 would be — leaves an error that does not fall with h (the model
// converges to another PDE's solution): measured, 3.5e-4 m on 2, 4, 8 and 16 elements alike
// (order ≈ 0). Asserted: the observed order 8 → 16 below 1, where the right pairing gives 4
// (above), and the 16-element error above 1e-6 m (500× the right pairing's bound).
// @req R-VER-2
TEST(MmsSpace, AWrongAxialTermDoesNotConverge) {
  const ManufacturedSolution mms(flexb::mms::extending(), Cause::root_force, flexb::mms::kRhoA,
                                 flexb::mms::kEI);
  const auto wrong = [&](const int n) {
    return flexb::mms::mms_run_on(mms, flexb::mms::mms_model(n, mms, Cause::acceleration_field),
                                  Method::radau_iia, 0.00625);
  };
  const flexb::mms::RunError coarse = wrong(8);
  const flexb::mms::RunError fine = wrong(16);
  ASSERT_TRUE(coarse.completed && fine.completed);
  EXPECT_LT(observed_order(coarse.tip, fine.tip, 2.0), 1.0);
  EXPECT_GT(fine.tip, 1e-6);
}

// Time, Newmark (α = 1/4, δ = 1/2) and generalised-α (ρ∞ = 0.8) on 4 elements, Δt = 12.5, 6.25,
// 3.125 ms: the error of the tip deflection against the same mesh's semi-discrete solution (a
// Radau IIA run at 1.5625 ms, whose own time error, 1.2e-11 m, is below 1e-5 of theirs: the
// spatial error is subtracted exactly). Both are second order (Newmark: the trapezoidal rule on
// [Y, Ẏ] with the equilibrium, and so the time-varying M, C, K, F, at both ends of the step;
// generalised-α: Chung & Hulbert's second-order condition γ = 1/2 − α_m + α_f, the matrices at
// t_{n+1−α_f}). Observed 1.99–2.01 for every case and refinement: band ±0.1.
// @req R-VER-2
TEST(MmsTime, NewmarkAndGeneralisedAlphaAreSecondOrder) {
  constexpr int kElements = 4;
  constexpr std::array<double, 3> kSteps{0.0125, 0.00625, 0.003125};
  constexpr double kBand = 0.1;
  for (const Cause cause : {Cause::acceleration_field, Cause::root_force}) {
    for (const ManufacturedSolution& mms : mms_cases(cause)) {
      const double reference =
          flexb::mms::mms_run(mms, kElements, Method::radau_iia, kSteps.back() / 2.0).tip_value;
      for (const Method method : {Method::newmark, Method::generalized_alpha}) {
        std::array<double, 3> e{};
        for (std::size_t k = 0; k < kSteps.size(); ++k) {
          const flexb::mms::RunError r = flexb::mms::mms_run(mms, kElements, method, kSteps[k]);
          ASSERT_TRUE(r.completed);
          e[k] = std::abs(r.tip_value - reference);
        }
        for (std::size_t k = 0; k + 1 < e.size(); ++k) {
          EXPECT_TRUE(order_within(e[k], e[k + 1], 2.0, 2.0, kBand))
              << flexb::integ::to_string(method) << " " << mms.profile().at(0.0).L_dot;
        }
      }
    }
  }
}

// Time, Radau IIA on 16 elements, Δt = 25 and 6.25 ms (a ratio of 4) against a 3.125 ms run
// (its error, 9e-14 m, 3.5 % of the 6.25 ms one: the order moves by ≤ 0.03). The classical
// order 5 is observed (4.80–5.05): the excited low modes are resolved (ω1 Δt ≤ 0.3) and the
// modes with ω Δt ≫ 1 (ω_max = 4.9e4 rad/s) carry too little of this smooth solution for the
// stage order 3 to show (Hairer & Wanner 1996, Sec. IV.15: the order reduction of stiff
// components to the stage order). On 2 or 4 elements, whose top mode has ω_max Δt between 1
// and 20 over these steps, the order is erratic (docs/verification-mms.md); it is not asserted
// there. Band ±0.3.
// @req R-VER-2
TEST(MmsTime, RadauIIAIsFifthOrderOnTheSixteenElementBeam) {
  constexpr int kElements = 16;
  constexpr double kCoarse = 0.025;
  constexpr double kFine = 0.00625;
  constexpr double kBand = 0.3;
  for (const Cause cause : {Cause::acceleration_field, Cause::root_force}) {
    for (const ManufacturedSolution& mms : mms_cases(cause)) {
      const double reference =
          flexb::mms::mms_run(mms, kElements, Method::radau_iia, kFine / 2.0).tip_value;
      const double coarse =
          std::abs(flexb::mms::mms_run(mms, kElements, Method::radau_iia, kCoarse).tip_value -
                   reference);
      const double fine =
          std::abs(flexb::mms::mms_run(mms, kElements, Method::radau_iia, kFine).tip_value -
                   reference);
      EXPECT_TRUE(order_within(coarse, fine, kCoarse / kFine, 5.0, kBand))
          << mms.profile().at(0.0).L_dot;
    }
  }
}
