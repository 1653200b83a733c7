// Verification: natural frequencies of the stationary beam (K φ = ω² M φ) against exact values.
//
// Expected values and how they were derived:
// - Cantilever: ω_n = (β_nL)²√(EI/ρA)/L² with β_nL = 1.875104069, 4.694091133, 7.854757438,
//   10.99554073, the roots of 1 + cos βL cosh βL = 0 (to 10 digits, Blevins 1979, Table 8-1).
// - Cantilever with a tip mass m̂ = μ ρA L: the first root of
//   (1 + cos βL cosh βL) + μ βL (cos βL sinh βL − sin βL cosh βL) = 0, found by the catalogue's
//   verify::cantilever_tip_mass_root (TOMS 748; its own test is in tests/verification_catalogue).
// - Clamped–pinned β₁L = 3.926602, clamped–clamped β₁L = 4.730041 (7 digits,
//   Blevins 1979, Table 8-1).
// Discretisation: the Hermite cubic element with consistent mass has an eigenvalue error
// O(h^{2(p+1−m)}) = O(h⁴) for p = 3 (cubic), m = 2 (bending): the frequency error falls as h⁴,
// so the observed order under 4 → 8 → 16 elements must be 4 (± 0.2 pre-asymptotic slack).
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb_test_support.hpp"
#include "verification_catalogue/beam_data.hpp"
#include "verification_catalogue/check.hpp"

#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace {

using flexb::testing::near;
using flexb::testing::observed_order;
using flexb::testing::relative_error;

// Yuh & Young's strip (SRS Sec. 5.3.1); any beam would do: ω scales with √(EI/ρA).
constexpr double kRhoA = flexb::verify::kYuhYoungRhoA;  // kg/m
constexpr double kEI = flexb::verify::kYuhYoungEI;      // N m²
constexpr double kL = 1.0;                              // m

constexpr std::array<double, 4> kBetaL{1.875104069, 4.694091133, 7.854757438, 10.99554073};

double exact_omega(const double beta_L, const double L) {
  return beta_L * beta_L * std::sqrt(kEI / kRhoA) / (L * L);
}

flexb::la::Vector frequencies(const int n, const double L, const flexb::db::TipSupport tip,
                              const double tip_mass) {
  flexb::db::ModelSpec spec = flexb::db::protruding_beam_spec(n, kRhoA, kEI);
  spec.tip = tip;
  spec.tip_mass = tip_mass;
  spec.effects = flexb::db::implied_effects(spec);
  const flexb::dyn::ModalResult r = flexb::dyn::natural_frequencies(flexb::db::Model(spec), L);
  EXPECT_EQ(r.status, flexb::la::Status::success);
  return r.omega;
}

}  // namespace

// Cantilever, 10 elements: ω1 within 1e-6, ω2 within 5e-5, ω4 within 1.5e-3 relative (bounds on
// the O(h⁴) discretisation error of each mode at h = L/10, with margin). Checked at two lengths (ω scales as 1/L², so both must hold).
// @req R-MODES-1 R-MODES-2
TEST(ElementFrequencies, CantileverTenElementsMatchExactFrequencies) {
  for (const double L : {kL, 2.5}) {
    const flexb::la::Vector w = frequencies(10, L, flexb::db::TipSupport::free, 0.0);
    ASSERT_EQ(w.size(), 20);
    EXPECT_TRUE(near(w(0), exact_omega(kBetaL[0], L), 1e-6));
    EXPECT_TRUE(near(w(1), exact_omega(kBetaL[1], L), 5e-5));
    EXPECT_TRUE(near(w(3), exact_omega(kBetaL[3], L), 1.5e-3));
    // The FE frequencies are upper bounds (consistent mass, conforming element: Rayleigh–Ritz).
    for (std::size_t i = 0; i < kBetaL.size(); ++i) {
      EXPECT_GT(w(static_cast<flexb::la::Index>(i)), exact_omega(kBetaL[i], L));
    }
  }
}

// Observed order of the frequency error under 4 → 8 → 16 elements: 4 ± 0.2 (theory above).
// Modes 1 and 2 (mode 4 is not yet asymptotic on 4 elements, 8 DOFs). The finest errors
// (≈1e-8 for ω1 at 16 elements) are far above round-off (1e-13), so the order is meaningful.
// @req R-MODES-3
TEST(ElementFrequencies, FrequencyErrorConvergesWithOrderFour) {
  std::array<std::array<double, 3>, 2> err{};
  const std::array<int, 3> ns{4, 8, 16};
  for (std::size_t k = 0; k < ns.size(); ++k) {
    const flexb::la::Vector w = frequencies(ns[k], kL, flexb::db::TipSupport::free, 0.0);
    for (std::size_t mode = 0; mode < 2; ++mode) {
      err[mode][k] =
          relative_error(w(static_cast<flexb::la::Index>(mode)), exact_omega(kBetaL[mode], kL));
    }
  }
  for (std::size_t mode = 0; mode < 2; ++mode) {
    for (std::size_t k = 0; k + 1 < ns.size(); ++k) {
      const double p = observed_order(err[mode][k], err[mode][k + 1], 2.0);
      EXPECT_NEAR(p, 4.0, 0.2) << "mode " << mode + 1 << ", " << ns[k] << " -> " << ns[k + 1];
      // Absolute bound: twice the leading term of the cubic element's eigenvalue error, δω/ω ≈
      // (β_n h)⁴/1440 (Strang & Fix 1973; measured 0.97–1.0 of it).
      const double bh = kBetaL[mode] / ns[k + 1];
      EXPECT_TRUE(flexb::testing::converges_at_order(err[mode][k], err[mode][k + 1], 2.0, 3.8,
                                                     2.0 * std::pow(bh, 4) / 1440.0));
    }
  }
}

// Cantilever with a tip mass of 10 % and 50 % of the beam's mass: ω1 against the root of the
// exact frequency equation. Tolerance 1e-6 relative: the O(h⁴) discretisation error of ω1
// with 10 elements, the same bound as the bare cantilever's (the tip mass lowers the
// curvature of mode 1, not its smoothness).
// @req R-MODES-4 R-MODEL-3
TEST(ElementFrequencies, TipMassFirstFrequencyMatchesExactFrequencyEquation) {
  for (const double mu : {0.1, 0.5}) {
    const double beta_L = flexb::verify::cantilever_tip_mass_root(mu);
    const flexb::la::Vector w = frequencies(10, kL, flexb::db::TipSupport::free, mu * kRhoA * kL);
    EXPECT_TRUE(near(w(0), exact_omega(beta_L, kL), 1e-6)) << "mu = " << mu;
    EXPECT_LT(w(0), exact_omega(kBetaL[0], kL));  // a tip mass lowers ω1
  }
}

// Fine meshes: ω1 of the cantilever with 200 and 500 elements, and with a 50 % tip mass with
// 200 elements, against the exact root (TOMS 748 to full precision; μ = 0 is the bare
// cantilever's 1 + cos βL cosh βL = 0). Tolerance 1e-9 relative: the discretisation error is
// below 1e-11 there ((β₁h)⁴/1440 ≤ 5e-12), and the round-off of the factored eigen-solve is
// bounded by ε σ_max/σ₁ = ε √(λ_max/λ₁) ≤ 2.2e-16 · 4.3e6 = 9.5e-10 (measured ≤ 2e-11). A
// solve on the assembled K, whose round-off grows as ε λ_max/λ₁ ~ ε n⁴, was 7e-7 and 4e-6 off.
// @req R-MODES-7
TEST(ElementFrequencies, FineMeshFirstFrequencyStaysAtTheExactValue) {
  const double beta_L = flexb::verify::cantilever_tip_mass_root(0.0);
  for (const int n : {200, 500}) {
    const flexb::la::Vector w = frequencies(n, kL, flexb::db::TipSupport::free, 0.0);
    EXPECT_TRUE(near(w(0), exact_omega(beta_L, kL), 1e-9))
        << n << " elements: relative error " << relative_error(w(0), exact_omega(beta_L, kL));
  }
  const double tip_beta_L = flexb::verify::cantilever_tip_mass_root(0.5);
  const flexb::la::Vector wm = frequencies(200, kL, flexb::db::TipSupport::free, 0.5 * kRhoA * kL);
  EXPECT_TRUE(near(wm(0), exact_omega(tip_beta_L, kL), 1e-9))
      << "relative error " << relative_error(wm(0), exact_omega(tip_beta_L, kL));
}

// Tip supports: ω1 against β₁L = 3.926602 (clamped–pinned) and 4.730041 (clamped–clamped)
// with 10 elements within 5e-5 relative (the O(h⁴) error bound of R-MODES-5; the published
// 7 digits add at most 2·0.5e-6/3.9 = 2.6e-7 to ω ∝ (βL)²).
// @req R-MODES-5 R-MODEL-2
TEST(ElementFrequencies, PinnedAndClampedTipFirstFrequency) {
  const flexb::la::Vector wp = frequencies(10, kL, flexb::db::TipSupport::pinned, 0.0);
  const flexb::la::Vector wc = frequencies(10, kL, flexb::db::TipSupport::clamped, 0.0);
  EXPECT_EQ(wp.size(), 19);  // root clamped (2 DOFs) and the tip's y removed
  EXPECT_EQ(wc.size(), 18);
  EXPECT_TRUE(near(wp(0), exact_omega(3.926602, kL), 5e-5));
  EXPECT_TRUE(near(wc(0), exact_omega(4.730041, kL), 5e-5));
}

// The chapter 3 verification catalogue (what `flexb verify` prints) passes every check, with
// unique ids, a requirement, a source and a tolerance reason each.
// @req R-MODES-6
TEST(ElementFrequencies, Chapter3CatalogueChecksAllPass) {
  const std::vector<flexb::verify::Check> checks = flexb::verify::chapter3_checks();
  EXPECT_GE(checks.size(), 11U);
  std::set<std::string> ids;
  for (const flexb::verify::Check& c : checks) {
    EXPECT_EQ(c.verdict, flexb::verify::Verdict::pass)
        << c.id << ": published " << c.published << ", computed " << c.computed << ", tol "
        << c.tolerance;
    EXPECT_TRUE(ids.insert(c.id).second) << c.id;
    EXPECT_FALSE(c.requirement.empty());
    EXPECT_FALSE(c.tolerance_reason.empty());
    EXPECT_FALSE(c.source.empty());
  }
}
