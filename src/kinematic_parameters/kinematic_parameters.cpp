#include "kinematic_parameters/kinematic_parameters.hpp"

#include "contracts/contracts.hpp"

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>

namespace flexb::kin {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kUnitRoundOff = std::numeric_limits<double>::epsilon();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Root bracket width relative to max(|t|, t_end − t_begin): a few ulps, well below the 1e-12
/// the scene validator needs.
constexpr double kRootRelativeWidth = 1e-14;
/// Round-off allowance of one evaluation of L: a handful of operations, each within u·|term|.
constexpr double kEvaluationRoundOff = 8.0 * kUnitRoundOff;

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;  // clang 14 lacks aggregate CTAD (P1816)

AxialState state_of(const Polynomial& p, const double t) {
  return {p.L0 + p.v * t + 0.5 * p.a * t * t, p.v + p.a * t, p.a, 0.0};
}

AxialState state_of(const SmoothRamp& p, const double t) {
  if (p.hold && t > p.tau) {
    return {p.L0 + p.c, 0.0, 0.0, 0.0};
  }
  const double w = kTwoPi / p.tau;  // rad/s
  const double theta = w * t;
  const double rate = p.c / p.tau;  // mean axial velocity c/τ
  return {p.L0 + rate * (t - std::sin(theta) / w), rate * (1.0 - std::cos(theta)),
          rate * w * std::sin(theta), rate * w * w * std::cos(theta)};
}

AxialState state_of(const Parabolic& p, const double t) {
  const double s = std::sqrt(t);
  return {p.eta * s, 0.5 * p.eta / s, -0.25 * p.eta / (t * s), 0.375 * p.eta / (t * t * s)};
}

AxialState state_of(const Perturbed& p, const double t) {
  const double amplitude = p.L0 * p.epsilon;  // εL0, m
  const double sn = std::sin(p.omega * t);
  const double cs = std::cos(p.omega * t);
  const double w = p.omega;
  return {p.L0 + amplitude * sn + p.v * t, amplitude * w * cs + p.v, -amplitude * w * w * sn,
          -amplitude * w * w * w * cs};
}

/// Round-off allowance of one evaluation of L(t): 8u times the sum of the magnitudes of the
/// terms of L.
double round_off(const Polynomial& p, const double t) {
  return kEvaluationRoundOff *
         (std::abs(p.L0) + std::abs(p.v * t) + std::abs(0.5 * p.a * t * t));
}

double round_off(const Perturbed& p, const double t) {
  return kEvaluationRoundOff * (std::abs(p.L0) * (1.0 + std::abs(p.epsilon)) + std::abs(p.v * t));
}

/// Smallest s in (0, s_max] with L_b + V s + a s²/2 ≤ 0, given L_b > 0 (exact roots).
std::optional<double> first_polynomial_zero(const double L_b, const double V, const double a,
                                            const double s_max, const double delta) {
  FLEXB_ASSERT(L_b > 0.0);
  if (a == 0.0) {
    if (V < 0.0) {
      const double s = -L_b / V;
      if (s <= s_max) {
        return s;
      }
    }
    return std::nullopt;
  }
  const double disc = V * V - 2.0 * a * L_b;
  if (disc < 0.0) {
    // No real root: a > 0 (a < 0 with L_b > 0 always has real roots). The minimum
    // L_b − V²/(2a) may still touch zero to within the round-off of evaluating L.
    FLEXB_ASSERT(a > 0.0);
    const double s_vertex = -V / a;
    const double L_min = -disc / (2.0 * a);
    if (s_vertex > 0.0 && s_vertex <= s_max && L_min <= delta) {
      return s_vertex;
    }
    return std::nullopt;
  }
  // Cancellation-free roots (Numerical Recipes §5.6): q = −(V + sgn(V)√disc)/2.
  const double q = -0.5 * (V + std::copysign(std::sqrt(disc), V));
  FLEXB_ASSERT(q != 0.0);  // q = 0 needs V = 0 and disc = 0, i.e. L_b = 0
  const double r1 = q / (0.5 * a);
  const double r2 = L_b / q;
  double first = kInfinity;
  for (const double r : {r1, r2}) {
    if (r > 0.0) {
      first = std::min(first, r);
    }
  }
  if (first <= s_max) {
    return first;
  }
  return std::nullopt;
}

/// The next interior extremum of the perturbed L after t (a zero of L̇), or +∞ when L̇ does not
/// change sign.
double next_extremum(const Perturbed& p, const double t) {
  // L̇ = εL0 ω̂ cos ω̂t + v = 0 ⇔ cos ω̂t = −v/(εL0 ω̂).
  const double amplitude = p.L0 * p.epsilon * p.omega;
  if (amplitude == 0.0 || std::abs(p.v) >= std::abs(amplitude)) {
    return kInfinity;  // L̇ does not change sign: L is monotone
  }
  const double phi = std::acos(-p.v / amplitude);  // in (0, π)
  const double w = std::abs(p.omega);
  // Zeros at ω̂t = 2πk ± φ (the set is symmetric, so |ω̂| serves both signs of ω̂).
  const double k0 = std::floor(w * t / kTwoPi);
  double best = kInfinity;
  for (double k = k0 - 1.0; k <= k0 + 1.0; k += 1.0) {
    for (const double offset : {-phi, phi}) {
      const double candidate = (kTwoPi * k + offset) / w;
      if (candidate > t) {
        best = std::min(best, candidate);
      }
    }
  }
  return best;
}

/// Refines a crossing in (p, q] with L(p) > 0 ≥ L(q); returns the bracket end with L ≤ 0.
double refine_crossing(const AxialProfile& profile, const double p, const double q,
                       const double L_p, const double L_q, const double scale) {
  const auto f = [&profile](const double t) { return profile.at(t).L; };
  const auto tolerance = [scale](const double lo, const double hi) {
    return std::abs(hi - lo) <= kRootRelativeWidth * std::max({std::abs(lo), std::abs(hi), scale});
  };
  std::uintmax_t max_iter = 200;
  const std::pair<double, double> bracket =
      boost::math::tools::toms748_solve(f, p, q, L_p, L_q, tolerance, max_iter);
  FLEXB_ASSERT(max_iter < 200);  // TOMS 748 on a sign change converges in far fewer steps
  return f(bracket.first) <= 0.0 ? bracket.first : bracket.second;
}

}  // namespace

AxialState AxialProfile::at(const double t) const {
  if (std::holds_alternative<Parabolic>(parameters_)) {
    require_positive("AxialProfile::at (parabolic, L = eta sqrt(t))", "t", t, "s");
  } else {
    require_finite("AxialProfile::at", "t", t);
  }
  return std::visit([t](const auto& p) { return state_of(p, t); }, parameters_);
}

std::string_view AxialProfile::name() const {
  return std::visit(Overloaded{[](const Polynomial&) { return std::string_view("polynomial"); },
                               [](const SmoothRamp&) { return std::string_view("smooth-ramp"); },
                               [](const Parabolic&) { return std::string_view("parabolic"); },
                               [](const Perturbed&) { return std::string_view("perturbed"); }},
                    parameters_);
}

bool AxialProfile::has_acceleration() const {
  return std::visit(Overloaded{[](const Polynomial& p) { return p.a != 0.0; },
                               [](const SmoothRamp& p) { return p.c != 0.0; },
                               [](const Parabolic&) { return true; },
                               [](const Perturbed& p) { return p.epsilon * p.omega != 0.0; }},
                    parameters_);
}

double AxialProfile::domain_begin() const {
  return std::holds_alternative<Parabolic>(parameters_) ? 0.0 : -kInfinity;
}

AxialProfile polynomial(const double L0, const double v, const double a) {
  constexpr std::string_view where = "polynomial profile";
  require_positive(where, "L0", L0, "m");
  require_finite(where, "v", v);
  require_finite(where, "a", a);
  return AxialProfile(Polynomial{L0, v, a});
}

AxialProfile smooth_ramp(const double L0, const double c, const double tau, const bool hold) {
  constexpr std::string_view where = "smooth-ramp profile";
  require_positive(where, "L0", L0, "m");
  require_finite(where, "c", c);
  require_positive(where, "tau", tau, "s");
  return AxialProfile(SmoothRamp{L0, c, tau, hold});
}

AxialProfile parabolic(const double eta) {
  require_positive("parabolic profile", "eta", eta, "m/sqrt(s)");
  return AxialProfile(Parabolic{eta});
}

AxialProfile perturbed(const double L0, const double v, const double epsilon, const double omega) {
  constexpr std::string_view where = "perturbed profile";
  require_positive(where, "L0", L0, "m");
  require_finite(where, "v", v);
  require_finite(where, "epsilon", epsilon);
  require_finite(where, "omega", omega);
  return AxialProfile(Perturbed{L0, v, epsilon, omega});
}

std::optional<double> first_nonpositive_length(const AxialProfile& profile, const double t_begin,
                                               const double t_end) {
  constexpr std::string_view where = "first_nonpositive_length";
  require_finite(where, "t_begin", t_begin);
  require_finite(where, "t_end", t_end);
  require(t_end >= t_begin, where, "t_end", t_end,
          "a value >= t_begin = " + format_value(t_begin) + " s");
  const ProfileParameters& parameters = profile.parameters();
  if (std::holds_alternative<Parabolic>(parameters)) {
    require_positive("first_nonpositive_length (parabolic, L = eta sqrt(t))", "t_begin", t_begin,
                     "s");
    return std::nullopt;  // L = η√t > 0 for every t > 0
  }
  const AxialState begin = profile.at(t_begin);
  if (begin.L <= 0.0) {
    return t_begin;
  }
  if (const auto* p = std::get_if<Polynomial>(&parameters)) {
    const double s_max = t_end - t_begin;
    const double delta = round_off(*p, t_begin) + round_off(*p, t_end);
    const std::optional<double> s =
        first_polynomial_zero(begin.L, begin.L_dot, p->a, s_max, delta);
    if (!s) {
      return std::nullopt;
    }
    return std::min(t_begin + *s, t_end);
  }
  // Smooth ramp: L̇ = (c/τ)(1 − cos 2πt/τ) never changes sign, so L is monotone (and constant
  // after τ with hold): one piece. Perturbed: pieces between consecutive extrema.
  const auto* perturbation = std::get_if<Perturbed>(&parameters);
  if (perturbation != nullptr) {
    // Lower bound L ≥ L0(1 − |ε|) + min(v t_begin, v t_end): no zero (nor a touch within
    // round-off) possible when it exceeds the round-off of evaluating L.
    const Perturbed& p = *perturbation;
    const double bound = p.L0 * (1.0 - std::abs(p.epsilon)) + std::min(p.v * t_begin, p.v * t_end);
    if (bound > round_off(p, std::max(std::abs(t_begin), std::abs(t_end)))) {
      return std::nullopt;
    }
  }
  // On a monotone piece L can reach zero only if it is ≤ 0 at the piece's end (or touches zero
  // at an extremum).
  const double scale = t_end - t_begin;
  double piece_begin = t_begin;
  double L_begin = begin.L;
  while (piece_begin < t_end) {
    const double extremum =
        perturbation != nullptr ? next_extremum(*perturbation, piece_begin) : kInfinity;
    const double piece_end = std::min(extremum, t_end);
    const double L_end = profile.at(piece_end).L;
    if (L_end <= 0.0) {
      return refine_crossing(profile, piece_begin, piece_end, L_begin, L_end, scale);
    }
    if (perturbation != nullptr && piece_end == extremum &&
        L_end <= round_off(*perturbation, piece_end)) {
      return piece_end;  // a minimum touching zero to within round-off
    }
    piece_begin = piece_end;
    L_begin = L_end;
  }
  return std::nullopt;
}

}  // namespace flexb::kin
