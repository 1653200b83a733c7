// Driver test of the verification catalogue's comparison rule. Test plan: values exactly at,
// inside and outside the tolerance; a known disagreement inside the published tolerance passes,
// at its evidence's value is a known disagreement, and on either side of that fails.
#include "verification_catalogue/beam_data.hpp"
#include "verification_catalogue/check.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <cmath>

namespace v = flexb::verify;

// @req R-VER-1
TEST(VerificationCheck, VerdictFollowsTolerance) {
  EXPECT_EQ(v::compare("a", "R-VER-1", "T", "U1", 4.01, 4.015, 0.01, "digit").verdict, v::Verdict::pass);
  EXPECT_EQ(v::compare("a", "R-VER-1", "T", "U1", 4.01, 4.03, 0.01, "digit").verdict, v::Verdict::fail);
  EXPECT_EQ(v::compare("a", "R-VER-1", "T", "U1", 4.01, NAN, 0.01, "digit").verdict, v::Verdict::fail);
  EXPECT_THROW((void)v::compare("a", "R-VER-1", "T", "U1", 1.0, 1.0, -1.0, "x"), flexb::InvalidArgument);
  EXPECT_STREQ(v::to_string(v::Verdict::fail), "FAIL");
  EXPECT_STREQ(v::to_string(v::Verdict::pass), "pass");
}

// @req R-VER-1
// A known disagreement is a check in both directions: outside the published tolerance it is a
// known disagreement only where the evidence puts it (29.45 ± 0.01 here), and a failure anywhere
// else — on either side of the evidence's value, and when not finite.
TEST(VerificationCheck, KnownDisagreementMustBeWhereItsEvidencePutsIt) {
  const v::Expectation table51{29.45, 0.01, "Table 5.1's value, one unit"};
  const auto known = [&](const double computed) {
    return v::compare_known("b", "R-VER-1", "T5.4", "U5", 29.57, computed, 0.01, "digit", table51,
                            "typo");
  };
  const auto c = known(29.453);
  EXPECT_EQ(c.verdict, v::Verdict::known_disagreement);
  EXPECT_EQ(c.evidence, "typo");
  ASSERT_TRUE(c.expected.has_value());
  EXPECT_EQ(c.expected->value, 29.45);
  EXPECT_EQ(c.expected->reason, "Table 5.1's value, one unit");
  EXPECT_EQ(c.published, 29.57);  // the published value stays beside the expectation
  EXPECT_STREQ(v::to_string(c.verdict), "known disagreement");
  EXPECT_EQ(known(29.57).verdict, v::Verdict::pass);  // inside the published tolerance
  EXPECT_EQ(known(29.30).verdict, v::Verdict::fail);  // drifted below the evidence's value
  EXPECT_EQ(known(29.50).verdict, v::Verdict::fail);  // drifted above it (but not to 29.57)
  EXPECT_EQ(known(NAN).verdict, v::Verdict::fail);
  EXPECT_FALSE(v::compare("a", "R-VER-1", "T", "q", 1.0, 1.0, 0.0, "d").expected.has_value());
  // An expectation without a reason, with a negative tolerance or a non-finite value, or a
  // disagreement without evidence, is refused.
  EXPECT_THROW((void)v::compare_known("b", "R-VER-1", "T", "q", 1.0, 2.0, 0.0, "d",
                                      {2.0, 0.1, ""}, "e"),
               flexb::InvalidArgument);
  EXPECT_THROW((void)v::compare_known("b", "R-VER-1", "T", "q", 1.0, 2.0, 0.0, "d",
                                      {2.0, -0.1, "r"}, "e"),
               flexb::InvalidArgument);
  EXPECT_THROW((void)v::compare_known("b", "R-VER-1", "T", "q", 1.0, 2.0, 0.0, "d",
                                      {NAN, 0.1, "r"}, "e"),
               flexb::InvalidArgument);
  EXPECT_THROW((void)v::compare_known("b", "R-VER-1", "T", "q", 1.0, 2.0, 0.0, "d",
                                      {2.0, 0.1, "r"}, ""),
               flexb::InvalidArgument);
}

// @req R-VER-1
// checks_of_chapter(3) is chapter 3's list; a chapter without published values is refused.
// all_checks() (every chapter in order) costs the whole catalogue: it is computed once per test
// run, by `flexb verify --json --short --report` in the CTest fixture verify_report (tests/flexb), whose
// output FlexbCommand.VerifyWritesTheReport (chapters 3 to 6 in it) and the content rules
// of tests/documents (NFR-TRACE-7) read.
TEST(VerificationCheck, ChaptersOfTheCatalogue) {
  const auto ch3 = v::checks_of_chapter(3);
  ASSERT_FALSE(ch3.empty());
  EXPECT_EQ(ch3.front().id.rfind("C3", 0), 0U) << ch3.front().id;
  EXPECT_EQ(ch3.size(), v::chapter3_checks().size());
  EXPECT_THROW((void)v::checks_of_chapter(7), flexb::InvalidArgument);
  EXPECT_THROW((void)v::checks_of_chapter(2), flexb::InvalidArgument);
}

// @req R-MODES-4
// The exact tip-mass root: μ = 0 gives the clamped–free root 1.875104069 (Blevins 1979), to the
// root finder's full precision (a few ulps: 1e-12 relative); at μ = 0.1 and 0.5 the root is a
// zero of the frequency equation (|f| at round-off of terms of size cosh βL ≈ 3) and lower than
// the bare root; a negative or non-finite μ is refused.
TEST(ExactSolutions, CantileverTipMassRoot) {
  EXPECT_NEAR(v::cantilever_tip_mass_root(0.0), 1.875104069, 1e-9 * 1.875104069);
  double previous = v::cantilever_tip_mass_root(0.0);
  for (const double mu : {0.1, 0.5}) {
    const double b = v::cantilever_tip_mass_root(mu);
    const double f = 1.0 + std::cos(b) * std::cosh(b) +
                     mu * b * (std::cos(b) * std::sinh(b) - std::sin(b) * std::cosh(b));
    EXPECT_LT(std::abs(f), 1e-12) << "mu = " << mu;
    EXPECT_LT(b, previous) << "mu = " << mu;
    previous = b;
  }
  EXPECT_THROW((void)v::cantilever_tip_mass_root(-0.1), flexb::InvalidArgument);
  EXPECT_THROW((void)v::cantilever_tip_mass_root(NAN), flexb::InvalidArgument);
}
