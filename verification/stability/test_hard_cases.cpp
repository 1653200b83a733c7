// Hard cases of the stability analysis (SRS Sec. 4.5), on the ten-element
// beam of Ch. 5 (EI/ρA = 5.345 m⁴/s², L = 1 m):
//  - critical values near coalescence (defective D) reproducible to 1e-8 from either side;
//  - retraction: the same critical |U| and mirrored real parts (Sec. 5.3.1);
//  - option (b) of App. F gives option (a)'s critical values (Sec. 5.2);
//  - static (Euler) stability: det K_eq = 0 gives the divergences, tip mass or not (Sec. 5.2.4);
//  - heavy damping in retraction: the Hopf crossings and the cluster of events near 16.5 and
//    24.2 (Sec. 5.3.2; the text reads them off plots, here they are computed);
//  - 50 % tip mass: coupled-mode flutter by the coalescence of eigenvalues 1 and 3 (Sec. 5.2.4).
#include "beam_cases.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace stab = flexb::stab;
namespace la = flexb::la;
namespace vt = flexb::vtest;
using flexb::testing::near;

namespace {
// R-STAB-4's reproducibility requirement for a critical value: 1e-8 relative.
constexpr double kReproducible = 1e-8;

void print(const char* title, const stab::StabilityResult& r) {
  std::printf("%s\n", title);
  for (const stab::CriticalValue& e : r.critical) {
    std::printf("  %-7s %-12s %12.8f  %s -> %s\n", e.label.c_str(), stab::to_string(e.type), e.U,
                stab::to_string(e.before), stab::to_string(e.after));
  }
}

/// Every critical value of b has one of the same type in a within rel, and b has at least
/// min_found of them. (A sweep started from the other end numbers the branches there, and the
/// modes it follows are the three lowest at its start; the values it finds must be the same.)
void expect_same_values(const stab::StabilityResult& a, const stab::StabilityResult& b,
                        const double rel, const std::size_t min_found) {
  EXPECT_GE(b.critical.size(), min_found);
  for (const stab::CriticalValue& e : b.critical) {
    const auto hit = std::find_if(a.critical.begin(), a.critical.end(), [&](const auto& o) {
      return o.type == e.type && std::abs(o.U - e.U) <= rel * e.U;
    });
    EXPECT_NE(hit, a.critical.end()) << e.label << " " << stab::to_string(e.type) << " at "
                                     << e.U << " has no counterpart";
  }
}
}  // namespace

// @req R-STAB-4
TEST(StabilityHardCases, CriticalValuesReproducibleFromEitherSide) {
  const stab::FrozenFamily f = vt::constant_velocity({}, stab::Direction::extrusion);
  const stab::StabilityResult up = vt::sweep(f, 0.0, 37.0);
  const stab::StabilityResult down = vt::sweep(f, 37.0, 0.0);
  ASSERT_EQ(up.status, la::Status::success) << up.message;
  ASSERT_EQ(down.status, la::Status::success) << down.message;
  print("sweep 0 -> 37", up);
  print("sweep 37 -> 0", down);
  // Coalescences are the defective points (a Jordan block of D): the indicator Re (λa − λb)²
  // is analytic there, so both sides root-find the same value.
  expect_same_values(up, down, kReproducible, 10);
  EXPECT_GE(vt::of_type(up, stab::EventType::coalescence).size(), 6U);
}

// The coalescences of the ten-element Table 5.1 sweep do not depend on the sweep's step: steps
// 0.1, 0.2 and 0.3 put the root-finder's bracket in different places, and every coalescence
// agrees with the step-0.1 value to 1e-11 relative. Reason for the bound: the indicator comes
// from the cluster's restriction h (tr h² − 4 det h, R-LA-5), accurate to round-off through the
// defective point, and TOMS 748 stops at a 2⁻⁴⁰ ≈ 9e-13 relative bracket (tolerance 1e-12).
// With the pair's QR eigenvalues (O(√ε) each) the same values spread by 5e-11, and by 1.5e-8
// at 40 elements (now 3e-10 there: the matrices' own round-off).
// @req R-STAB-4 R-LA-5
TEST(StabilityHardCases, CoalescencesDoNotDependOnTheSweepStep) {
  const stab::FrozenFamily f = vt::constant_velocity({}, stab::Direction::extrusion);
  std::vector<std::vector<double>> values;
  for (const double step : {0.1, 0.2, 0.3}) {
    stab::SweepOptions o;
    o.U_end = 37.0;
    o.step = step;
    const stab::StabilityResult r = stab::analyse(f, o);
    ASSERT_EQ(r.status, la::Status::success) << r.message;
    std::vector<double> u;
    for (const stab::CriticalValue& e : vt::of_type(r, stab::EventType::coalescence)) {
      u.push_back(e.U);
    }
    values.push_back(u);
  }
  ASSERT_EQ(values[0].size(), 6U);
  for (std::size_t s = 1; s < values.size(); ++s) {
    ASSERT_EQ(values[s].size(), values[0].size());
    for (std::size_t i = 0; i < values[0].size(); ++i) {
      EXPECT_TRUE(near(values[s][i], values[0][i], 1e-11)) << "step " << s << ", value " << i;
    }
  }
}

// @req R-STAB-13
TEST(StabilityHardCases, RetractionMirrorsExtrusion) {
  const stab::FrozenFamily ext = vt::constant_velocity({}, stab::Direction::extrusion);
  const stab::FrozenFamily ret = vt::constant_velocity({}, stab::Direction::retraction);
  // C_eq is odd in L̇ and K_eq even (ṁ, c2 ∝ L̇; k1, ċ2 ∝ L̇²), so λ ↦ −λ maps the spectra.
  flexb::dyn::SystemMatrices se;
  flexb::dyn::SystemMatrices sr;
  for (const double U : {0.5, 3.6, 5.0, 10.4, 20.0}) {
    ext(U, se);
    ret(U, sr);
    const stab::FrozenSpectrum a = stab::frozen_eigenvalues(se);
    const stab::FrozenSpectrum b = stab::frozen_eigenvalues(sr);
    std::vector<la::Complex> mirrored(a.eigenvalues.data(), a.eigenvalues.data() + a.eigenvalues.size());
    std::vector<la::Complex> got(b.eigenvalues.data(), b.eigenvalues.data() + b.eigenvalues.size());
    double scale = 0.0;
    for (la::Complex& z : mirrored) {
      z = -z;
      scale = std::max(scale, std::abs(z));
    }
    // Compare the lowest eigenvalues (the spectrum's top is only accurate relative to ω_max):
    // each mirrored one has a retraction eigenvalue within round-off of the balanced solve.
    std::sort(mirrored.begin(), mirrored.end(),
              [](const la::Complex& x, const la::Complex& y) { return std::abs(x) < std::abs(y); });
    for (std::size_t i = 0; i < 12; ++i) {
      double best = 1e300;
      for (const la::Complex& z : got) {
        best = std::min(best, std::abs(z - mirrored[i]));
      }
      EXPECT_LE(best, 1e-9 * scale) << "U = " << U << ", eigenvalue " << mirrored[i];
    }
  }
  expect_same_values(vt::sweep(ext, 0.0, 24.0), vt::sweep(ret, 0.0, 24.0), kReproducible, 8);
}

// @req R-STAB-7
TEST(StabilityHardCases, OptionBGivesOptionACriticalValues) {
  const flexb::dyn::BeamSystem beam = vt::make_beam({});
  // App. F: v = 10 m/s fixed, L = U √(EI/ρA)/v varies (U = 0.5 … 24: L from 0.12 to 5.6 m).
  const stab::FrozenFamily b = stab::fixed_velocity_family(beam, 10.0, 0.0, vt::kRhoA, vt::kEI);
  const stab::FrozenFamily a = vt::constant_velocity({}, stab::Direction::extrusion);
  const stab::StabilityResult rb = vt::sweep(b, 0.5, 24.0);
  const stab::StabilityResult ra = vt::sweep(a, 0.5, 24.0);
  ASSERT_EQ(rb.status, la::Status::success) << rb.message;
  print("option (b), v = 10 m/s", rb);
  expect_same_values(ra, rb, kReproducible, 7);
  flexb::dyn::SystemMatrices unused;
  EXPECT_THROW(b(0.0, unused), flexb::InvalidArgument);  // L would be 0
}

// @req R-STAB-5
TEST(StabilityHardCases, StaticStabilityEqualsTheDivergencesWithOrWithoutTipMass) {
  for (const double ratio : {0.0, 0.5}) {
    const stab::FrozenFamily f = vt::constant_velocity({10, ratio}, stab::Direction::extrusion);
    const std::vector<double> statics = stab::static_critical_values(f, 0.05, 36.0, 360, 1e-12);
    const std::vector<stab::CriticalValue> dyn =
        vt::of_type(vt::sweep(f, 0.0, 36.0), stab::EventType::divergence);
    ASSERT_EQ(statics.size(), dyn.size());
    ASSERT_EQ(statics.size(), 6U);  // Table 5.1 ten elements: U1 … U6
    for (std::size_t i = 0; i < statics.size(); ++i) {
      EXPECT_TRUE(near(statics[i], dyn[i].U, kReproducible));
    }
  }
}

// @req R-STAB-10
TEST(StabilityHardCases, HeavyDampingInRetraction) {
  const stab::FrozenFamily f =
      vt::constant_velocity({10, 0.0, 149.9e-3, 153.3e-3}, stab::Direction::retraction);
  const stab::StabilityResult r = vt::sweep(f, 0.0, 25.0);
  ASSERT_EQ(r.status, la::Status::success) << r.message;
  print("heavy damping, retraction (Sec. 5.3.2)", r);
  const std::vector<stab::CriticalValue> hopf = vt::of_type(r, stab::EventType::hopf);
  ASSERT_GE(hopf.size(), 3U);
  // Item 3/4: the first mode's Hopf crossing (read as ≈ 1.04 off Fig. 5.20), stable → unstable.
  EXPECT_EQ(hopf[0].label, "U1,2");
  EXPECT_GT(hopf[0].U, 1.0);
  EXPECT_LT(hopf[0].U, 1.1);
  EXPECT_EQ(hopf[0].before, stab::PhasePortrait::stable_focus);
  EXPECT_EQ(hopf[0].after, stab::PhasePortrait::unstable_focus);
  // Item 12: the second mode's Hopf crossing near 6.38.
  EXPECT_EQ(hopf[1].label, "U3,4");
  EXPECT_TRUE(near(hopf[1].U, 6.38, 0.0, 0.01));
  // Item 7: near 16.5, three events in 0.09 of U — the real parts vanish (hopf, 16.49), the
  // imaginary parts vanish (split, 16.58) and an eigenvalue passes zero (U3 of det K_eq) —
  // resolved, distinct and in this order.
  const auto in = [&](const double lo, const double hi) {
    std::vector<stab::CriticalValue> v;
    for (const auto& e : r.critical) {
      if (e.U > lo && e.U < hi && e.first <= 2) {
        v.push_back(e);
      }
    }
    return v;
  };
  const std::vector<stab::CriticalValue> cluster = in(16.4, 16.7);
  ASSERT_EQ(cluster.size(), 3U);
  EXPECT_EQ(cluster[0].type, stab::EventType::hopf);
  EXPECT_EQ(cluster[1].type, stab::EventType::coalescence);
  EXPECT_EQ(cluster[2].type, stab::EventType::divergence);
  EXPECT_EQ(cluster[1].after, stab::PhasePortrait::unstable_node);
  EXPECT_EQ(cluster[2].after, stab::PhasePortrait::saddle);
  // Items 8–11: the first eigenvalue vanishes again (23.00, read as 23.03), then the pair
  // coalesces at ≈ 24.19 and flutters.
  const std::vector<stab::CriticalValue> late = in(22.0, 25.0);
  ASSERT_EQ(late.size(), 2U);
  EXPECT_EQ(late[0].type, stab::EventType::divergence);
  EXPECT_TRUE(near(late[1].U, 24.19, 0.0, 0.01));
  EXPECT_EQ(late[1].after, stab::PhasePortrait::unstable_focus);
  // The heavily damped crossings are as reproducible as the undamped ones.
  expect_same_values(r, vt::sweep(f, 25.0, 0.0), kReproducible, 9);
}

// @req R-STAB-11 R-STAB-2
TEST(StabilityHardCases, FiftyPercentTipMassCoupledModeFlutter) {
  const stab::FrozenFamily f = vt::constant_velocity({10, 0.5}, stab::Direction::extrusion);
  const stab::StabilityResult r = vt::sweep(f, 0.0, 12.0);
  ASSERT_EQ(r.status, la::Status::success) << r.message;
  print("50 % tip mass (Sec. 5.2.4)", r);
  const auto find = [&](const char* label, const stab::EventType t) {
    const auto it = std::find_if(r.critical.begin(), r.critical.end(), [&](const auto& e) {
      return e.label == label && e.type == t;
    });
    EXPECT_NE(it, r.critical.end()) << label;
    return it == r.critical.end() ? stab::CriticalValue{} : *it;
  };
  // Item 9: 10.28 is now the vanishing of the third eigenvalue (mode 2), not the second.
  EXPECT_TRUE(near(find("U3", stab::EventType::divergence).U, 10.28, 0.0, 0.01));
  // Items 11–12: eigenvalues 2 and 4 (of modes 1 and 2) coalesce, coupled-mode stable.
  const stab::CriticalValue c24 = find("U2,4", stab::EventType::coalescence);
  EXPECT_EQ(c24.before, stab::PhasePortrait::stable_node);
  EXPECT_EQ(c24.after, stab::PhasePortrait::stable_focus);
  // Items 13–14: eigenvalues 1 and 3 coalesce: coupled-mode flutter.
  const stab::CriticalValue c13 = find("U1,3", stab::EventType::coalescence);
  EXPECT_EQ(c13.first, 1);
  EXPECT_EQ(c13.second, 3);
  EXPECT_EQ(c13.before, stab::PhasePortrait::unstable_node);
  EXPECT_EQ(c13.after, stab::PhasePortrait::unstable_focus);
  EXPECT_TRUE(near(c13.U, 11.43, 0.0, 0.01));
  // No U2 below U1,3: the second eigenvalue never vanishes before flutter (Sec. 5.6.1 remark).
  EXPECT_TRUE(std::none_of(r.critical.begin(), r.critical.end(), [](const auto& e) {
    return e.label == "U2" && e.U < 11.43;
  }));
}

// Defect: with the default two modes the sweep "completed" with coalescences only and missed the
// cantilever pipe's flutter, which is in the third mode (eigenvalues 5, 6) at β = 0.4 and 0.5.
// Hopf crossings are searched over every label now: the default finds the value that following
// every mode finds (the same root-find of Re λ: 1e-10 relative, 100× the tolerance 1e-12).
// @req R-STAB-17 R-PIPE-2
TEST(StabilityHardCases, CantileverPipeFlutterInAnUntrackedModeIsFound) {
  for (const double beta : {0.4, 0.5}) {
    stab::PipeSpec spec;
    spec.supports = stab::PipeSupports::clamped_free;
    spec.beta = beta;
    spec.n_elements = 10;
    stab::SweepOptions o;
    o.U_end = 10.0;
    o.step = 0.25;
    o.labelling = stab::pipe_labelling(spec.supports);
    o.modes = 2;
    const stab::StabilityResult two = stab::analyse(stab::pipe_family(spec), o);
    o.modes = 0;
    const stab::StabilityResult all = stab::analyse(stab::pipe_family(spec), o);
    ASSERT_EQ(two.status, la::Status::success);
    ASSERT_EQ(all.status, la::Status::success);
    const auto hopf_56 = [](const stab::StabilityResult& r) {
      for (const stab::CriticalValue& e : r.critical) {
        if (e.type == stab::EventType::hopf && e.first == 5 && e.second == 6) {
          return e.U;
        }
      }
      return HUGE_VAL;
    };
    ASSERT_LT(hopf_56(all), 10.0) << beta;
    EXPECT_TRUE(near(hopf_56(two), hopf_56(all), 1e-10)) << beta << ": " << hopf_56(two);
  }
}

// Defect: frozen_L = 1e-6 m was reported as "the mass matrix M is singular" (the rotation entries
// of M are l² below the deflection ones: rcond 1e-16 for l = 1e-7 m), while 1e-5 m and 1e4 m gave
// the same U, as they must (U is non-dimensional). D is formed from the Jacobi-scaled M now:
// every length of the valid range gives the critical values of L = 1 m (1e-9 relative: the
// coalescences are root-found on Re (λa − λb)², whose round-off scales with ‖D‖, 1e-10 seen).
// @req R-STAB-18
TEST(StabilityHardCases, CriticalValuesDoNotDependOnTheUnitOfLength) {
  const flexb::dyn::BeamSystem beam = vt::make_beam({});
  const auto at = [&](const double L) {
    return vt::sweep(
        stab::fixed_length_family(beam, L, stab::Direction::extrusion, 0.0, vt::kRhoA, vt::kEI),
        0.0, 11.0);
  };
  const stab::StabilityResult ref = at(1.0);
  ASSERT_EQ(ref.status, la::Status::success) << ref.message;
  ASSERT_EQ(ref.critical.size(), 4U);  // U1,2, U1, U2, U1,2 (Table 5.1)
  for (const double L : {1e-12, 1e-6, 1e4}) {
    const stab::StabilityResult r = at(L);
    ASSERT_EQ(r.status, la::Status::success) << "L = " << L << ": " << r.message;
    ASSERT_EQ(r.critical.size(), ref.critical.size()) << "L = " << L;
    for (std::size_t i = 0; i < r.critical.size(); ++i) {
      EXPECT_EQ(r.critical[i].label, ref.critical[i].label);
      EXPECT_TRUE(near(r.critical[i].U, ref.critical[i].U, 1e-9))
          << "L = " << L << ": " << r.critical[i].label << " " << r.critical[i].U;
    }
  }
}
