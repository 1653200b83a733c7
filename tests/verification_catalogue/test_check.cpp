// Driver test of the verification catalogue's comparison rule. Test plan: values exactly at,
// inside and outside the tolerance; a known disagreement inside the tolerance still passes.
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
TEST(VerificationCheck, KnownDisagreementKeepsEvidence) {
  const auto c = v::compare_known("b", "R-VER-1", "T5.4", "U5", 29.57, 29.45, 0.01, "digit", "typo");
  EXPECT_EQ(c.verdict, v::Verdict::known_disagreement);
  EXPECT_EQ(c.evidence, "typo");
  EXPECT_STREQ(v::to_string(c.verdict), "known disagreement");
  EXPECT_EQ(v::compare_known("b", "R-VER-1", "T", "q", 1.0, 1.0, 0.0, "d", "e").verdict, v::Verdict::pass);
  EXPECT_EQ(v::compare_known("b", "R-VER-1", "T", "q", 1.0, NAN, 0.0, "d", "e").verdict, v::Verdict::fail);
}

// @req R-VER-1
// checks_of_chapter(3) is chapter 3's list; a chapter without published values is refused.
// all_checks() (every chapter in order) costs the whole catalogue: it is computed once, by the
// CLI test FlexbCommand.VerifyWritesTheReport, which finds chapters 3, 4 and 5 in its output,
// and by the content rules of tests/documents (NFR-TRACE-7).
TEST(VerificationCheck, ChaptersOfTheCatalogue) {
  const auto ch3 = v::checks_of_chapter(3);
  ASSERT_FALSE(ch3.empty());
  EXPECT_EQ(ch3.front().id.rfind("C3", 0), 0U) << ch3.front().id;
  EXPECT_EQ(ch3.size(), v::chapter3_checks().size());
  EXPECT_THROW((void)v::checks_of_chapter(6), flexb::InvalidArgument);
  EXPECT_THROW((void)v::checks_of_chapter(2), flexb::InvalidArgument);
}
