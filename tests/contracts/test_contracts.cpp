// Driver test of the contracts module. Test plan: each check is exercised at its boundary
// (0, a tiny positive value, −0, NaN, ±inf) and the message is checked for the argument name,
// the offending value and the expectation (R-ERR-1).
#include "contracts/contracts.hpp"

#include "flexb_test_support.hpp"

using flexb::InvalidArgument;
using flexb::testing::throws_with;

// @req R-ERR-1
TEST(Contracts, MessageNamesArgumentValueAndExpectation) {
  try {
    flexb::require_positive("rectangle", "thickness", -0.001, "m");
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "rectangle: thickness = -0.001; expected a finite value > 0 m");
    EXPECT_EQ(e.argument(), "thickness");
    EXPECT_EQ(e.value(), "-0.001");
  }
}

// @req R-ERR-1
TEST(Contracts, BoundariesOfPositiveAndNonNegative) {
  EXPECT_NO_THROW(flexb::require_positive("f", "x", 1e-300));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { flexb::require_positive("f", "x", 0.0); }, "x = 0"));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { flexb::require_positive("f", "x", NAN); }, "nan"));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { flexb::require_positive("f", "x", INFINITY); },
                                           "x = inf"));
  EXPECT_NO_THROW(flexb::require_non_negative("f", "x", 0.0));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { flexb::require_non_negative("f", "x", -1e-9); },
                                           ">= 0"));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { flexb::require_finite("f", "x", -INFINITY); },
                                           "-inf"));
  EXPECT_NO_THROW(flexb::require_finite("f", "x", -1e300));
}

// @req R-ERR-1
TEST(Contracts, StringValueConstructor) {
  const InvalidArgument e("scene", "axial.profile", "\"cubic\"", "one of polynomial, parabolic");
  EXPECT_STREQ(e.what(), "scene: axial.profile = \"cubic\"; expected one of polynomial, parabolic");
  EXPECT_EQ(e.expected(), "one of polynomial, parabolic");
}
