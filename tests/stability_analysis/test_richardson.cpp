// Driver test of the Richardson extrapolation over three meshes (stability_analysis/
// richardson.hpp; test plan of interfaces/stability_analysis.md): synthetic critical values
// U(h) = U* + C h^p (+ D h^q) on n, 2n, 4n elements, whose extrapolation and error bar are
// known in closed form, and the matching by type and name of values that some meshes lack.
#include "stability_analysis/richardson.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace stab = flexb::stab;
using flexb::testing::near;

namespace {

stab::CriticalValue event_at(const std::string& name, const std::string& label,
                             const stab::EventType type, const double U) {
  stab::CriticalValue e;
  e.name = name;
  e.label = label;
  e.type = type;
  e.U = U;
  return e;
}

/// U* + C h^p + D h^q at h = 1/elements.
double model_value(const double exact, const double C, const double p, const double D,
                   const double q, const int elements) {
  const double h = 1.0 / elements;
  return exact + C * std::pow(h, p) + D * std::pow(h, q);
}

}  // namespace

// @req R-STAB-21
// A pure h² error is removed exactly (to round-off: the values are O(1), the differences
// O(1e-2), so a few ulp of U); the two extrapolations then agree, and the error bar is round-off.
TEST(Richardson, RemovesAPureOrderTwoError) {
  const auto u = [](const int n) { return model_value(4.0, 3.0, 2.0, 0.0, 4.0, n); };
  const std::array<std::vector<stab::CriticalValue>, 3> meshes{
      std::vector{event_at("U1", "U1", stab::EventType::divergence, u(2))},
      std::vector{event_at("U1", "U1", stab::EventType::divergence, u(4))},
      std::vector{event_at("U1", "U1", stab::EventType::divergence, u(8))}};
  const std::vector<stab::ExtrapolatedValue> r = stab::richardson(meshes, stab::kBeamOrder);
  ASSERT_EQ(r.size(), 1U);
  EXPECT_EQ(r[0].match, stab::MeshMatch::all);
  EXPECT_TRUE(near(r[0].extrapolated, 4.0, 1e-14));
  EXPECT_LT(r[0].error, 1e-14);
  EXPECT_TRUE(near(r[0].observed_order, 2.0, 1e-12));
}

// @req R-STAB-21
// With a next term D h³ the extrapolation keeps an error of order h³, and the error bar
// |R(2n,4n) − R(n,2n)| covers it: for U = U* + C h² + D h³ one step from h to h/2 leaves
// −(4/3) D (h/2)³ exactly, so R(n,2n) − U* = 8·(R(2n,4n) − U*) and the bar is 7 times the
// remaining error.
TEST(Richardson, ErrorBarCoversTheNextTerm) {
  const auto u = [](const int n) { return model_value(10.0, -5.0, 2.0, 8.0, 3.0, n); };
  const std::array<std::vector<stab::CriticalValue>, 3> meshes{
      std::vector{event_at("U2", "U2", stab::EventType::divergence, u(2))},
      std::vector{event_at("U2", "U2", stab::EventType::divergence, u(4))},
      std::vector{event_at("U2", "U2", stab::EventType::divergence, u(8))}};
  const stab::ExtrapolatedValue v = stab::richardson(meshes, 2.0).front();
  const double remaining = std::abs(v.extrapolated - 10.0);
  EXPECT_LT(remaining, std::abs(u(8) - 10.0));  // better than the finest mesh
  EXPECT_GT(v.error, remaining);
  EXPECT_TRUE(near(v.error, 7.0 * remaining, 1e-10));  // (2³ − 1), round-off of differences
}

// @req R-STAB-21 R-STAB-3
// Matching: by type and name (a coalescence and a divergence of one name stay apart, a primed
// repeat is its own value); a value on 2n and 4n only is extrapolated without an error bar; one
// on a single mesh, or on n and 4n, is listed with its U and nothing formed. Ascending in the
// finest mesh's U.
TEST(Richardson, MatchesByTypeAndNameAndReportsWhatIsMissing) {
  using T = stab::EventType;
  const std::array<std::vector<stab::CriticalValue>, 3> meshes{
      std::vector{event_at("U1", "U1", T::divergence, 4.1),
                  event_at("U1,2", "U1,2", T::coalescence, 3.6),
                  event_at("U1,2′", "U1,2", T::coalescence, 15.8),
                  event_at("U3", "U3", T::divergence, 31.6)},
      std::vector{event_at("U1,2", "U1,2", T::coalescence, 3.53),
                  event_at("U1", "U1", T::divergence, 4.02),
                  event_at("U4", "U4", T::divergence, 26.7)},
      std::vector{event_at("U1,2", "U1,2", T::coalescence, 3.515),
                  event_at("U1", "U1", T::divergence, 4.015),
                  event_at("U4", "U4", T::divergence, 23.1),
                  event_at("U3", "U3", T::divergence, 16.6),
                  event_at("U1", "U1", T::hopf, 5.0)}};
  const std::vector<stab::ExtrapolatedValue> r = stab::richardson(meshes, 2.0);
  ASSERT_EQ(r.size(), 6U);
  const std::vector<std::string> names{"U1,2", "U1", "U1", "U1,2′", "U3", "U4"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(r[i].name, names[i]) << i;
  }
  EXPECT_EQ(r[1].type, T::divergence);
  EXPECT_EQ(r[1].match, stab::MeshMatch::all);
  EXPECT_EQ(r[2].type, T::hopf);  // found on 4n only: reported, not extrapolated
  EXPECT_EQ(r[2].match, stab::MeshMatch::partial);
  EXPECT_TRUE(std::isnan(r[2].U[0]) && std::isnan(r[2].U[1]) && r[2].U[2] == 5.0);
  EXPECT_TRUE(std::isnan(r[2].extrapolated) && std::isnan(r[2].error));
  EXPECT_EQ(r[3].match, stab::MeshMatch::partial);  // U1,2′ on n only
  EXPECT_EQ(r[3].label, "U1,2");
  EXPECT_EQ(r[4].match, stab::MeshMatch::partial);  // U3 on n and 4n, not on 2n
  EXPECT_TRUE(std::isnan(r[4].U[1]) && std::isnan(r[4].extrapolated));
  EXPECT_EQ(r[5].match, stab::MeshMatch::finer_two);  // U4 on 2n and 4n
  EXPECT_TRUE(near(r[5].extrapolated, 23.1 + (23.1 - 26.7) / 3.0, 1e-14));
  EXPECT_TRUE(std::isnan(r[5].error) && std::isnan(r[5].observed_order));
  EXPECT_TRUE(near(r[0].observed_order, std::log2((3.6 - 3.53) / (3.53 - 3.515)), 1e-12));
  EXPECT_EQ(r[0].match, stab::MeshMatch::all);
}

// @req R-STAB-21
// Non-monotone differences have no observed order (the value is still extrapolated with the
// order given, and its error bar shows the disagreement).
TEST(Richardson, NonMonotoneValuesHaveNoObservedOrder) {
  using T = stab::EventType;
  const std::array<std::vector<stab::CriticalValue>, 3> meshes{
      std::vector{event_at("U2", "U2", T::divergence, 10.45)},
      std::vector{event_at("U2", "U2", T::divergence, 10.54)},
      std::vector{event_at("U2", "U2", T::divergence, 10.30)}};
  const stab::ExtrapolatedValue v = stab::richardson(meshes, 2.0).front();
  EXPECT_TRUE(std::isnan(v.observed_order));
  EXPECT_TRUE(near(v.extrapolated, 10.30 - 0.24 / 3.0, 1e-14));
  EXPECT_TRUE(near(v.error, std::abs(v.extrapolated - (10.54 + 0.09 / 3.0)), 1e-14));
}

// @req R-STAB-21
TEST(Richardson, RefusesAnOrderOutOfRange) {
  const std::array<std::vector<stab::CriticalValue>, 3> none{};
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&none] { (void)stab::richardson(none, 0.5); }, "order"));
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&none] { (void)stab::richardson(none, std::nan("")); }, "order"));
  EXPECT_TRUE(stab::richardson(none, 2.0).empty());
}
