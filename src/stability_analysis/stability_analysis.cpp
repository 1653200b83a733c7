#include "stability_analysis/stability_analysis.hpp"

#include "contracts/contracts.hpp"
#include "order_reduction/order_reduction.hpp"

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <utility>

namespace flexb::stab {

const char* to_string(const EventType type) {
  switch (type) {
    case EventType::divergence: return "divergence";
    case EventType::coalescence: return "coalescence";
    case EventType::hopf: return "hopf";
  }
  return "?";
}

const char* to_string(const PhasePortrait portrait) {
  switch (portrait) {
    case PhasePortrait::centre: return "centre";
    case PhasePortrait::stable_focus: return "stable focus";
    case PhasePortrait::unstable_focus: return "unstable focus";
    case PhasePortrait::stable_node: return "stable node";
    case PhasePortrait::unstable_node: return "unstable node";
    case PhasePortrait::stable_inflected_node: return "stable inflected node";
    case PhasePortrait::unstable_inflected_node: return "unstable inflected node";
    case PhasePortrait::saddle: return "saddle";
    case PhasePortrait::degenerate: return "degenerate";
  }
  return "?";
}

namespace {

// The one path from a frozen system to its eigenvalues: D of (5.4), balanced (the eigenvalues of
// the widely scaled D — entries from 1 to ω_max² — then carry an error of order ε‖D_balanced‖,
// and the QR iteration converges on the conservative, purely imaginary spectra of supported
// pipes), then the real eigen-solver. d is the work storage; it holds the balanced D after.
la::Status spectrum_of(const dyn::SystemMatrices& system, la::Matrix& d, la::ComplexVector& out) {
  if (red::state_matrix(system, d) != la::Status::success) {
    return la::Status::numerical_issue;
  }
  la::balance(d);
  la::GeneralEigenResult r = la::general_eigen(d, false);
  if (r.status == la::Status::success) {
    out = std::move(r.eigenvalues);
  }
  return r.status;
}

}  // namespace

FrozenSpectrum frozen_eigenvalues(const dyn::SystemMatrices& system) {
  FrozenSpectrum s;
  la::Matrix d;
  s.status = spectrum_of(system, d, s.eigenvalues);
  return s;
}

PhasePortrait classify(const la::Complex a, const la::Complex b, const double tol) {
  require_non_negative("classify", "tol", tol);
  const bool complex_pair = a.imag() != 0.0 || b.imag() != 0.0;
  if (complex_pair) {
    // The larger real part decides (the two are equal for a conjugate pair; for the upper half
    // of a quadruple σ ± iω, −σ ± iω after an imaginary-axis collision it is σ).
    const double re = std::max(a.real(), b.real());
    if (std::abs(re) <= tol) {
      return PhasePortrait::centre;
    }
    return re < 0.0 ? PhasePortrait::stable_focus : PhasePortrait::unstable_focus;
  }
  const double lo = std::min(a.real(), b.real());
  const double hi = std::max(a.real(), b.real());
  if (std::abs(lo) <= tol || std::abs(hi) <= tol) {
    return PhasePortrait::degenerate;
  }
  if (lo < 0.0 && hi > 0.0) {
    return PhasePortrait::saddle;
  }
  if (hi - lo <= tol) {
    return hi < 0.0 ? PhasePortrait::stable_inflected_node : PhasePortrait::unstable_inflected_node;
  }
  return hi < 0.0 ? PhasePortrait::stable_node : PhasePortrait::unstable_node;
}

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kClassifyTol = 1e-9;  // relative zero / coincidence test of classify_sides
// Two eigenvalues found by shifts at two targets are one found twice when they agree to this
// (relative): far below any pair's separation at U ± δ of an event, far above round-off.
constexpr double kDistinctTol = 1e-6;
// A complex eigenvalue counts as on the imaginary axis when |Re λ| ≤ kAxisTol·|λ| (or the
// absolute noise): the real parts of a conservative gyroscopic system's eigenvalues are zero in
// exact arithmetic and of order ε·cond·‖D‖ computed, well below 1e-6·|λ|; a real part that
// grows from a Hopf crossing or a collision exceeds it within one sweep step.
constexpr double kAxisTol = 1e-6;

bool on_imaginary_axis(const la::Complex z, const double noise) {
  return std::abs(z.real()) <= std::max(4.0 * noise, kAxisTol * std::abs(z));
}

void check_tolerance(const char* where, const double tolerance) {
  require(std::isfinite(tolerance) && tolerance > 0.0 && tolerance <= 1e-6, where, "tolerance",
          tolerance, "a relative tolerance in (0, 1e-6]");
}

// Bits of agreement asked of toms748 for a relative tolerance.
int tolerance_bits(const double tolerance) {
  return std::min(52, 1 + static_cast<int>(std::ceil(-std::log2(tolerance))));
}

/// Evaluates the family at one U: the spectrum, the scaled determinant of K_eq and the
/// eigenvalue noise level. Owns the work storage (no global state).
class Evaluator {
public:
  explicit Evaluator(const FrozenFamily& family) : family_(family) {}

  /// Fixes the Jacobi scaling S = diag(1/√|K_ii|) of det(S K S) at this U.
  void set_scaling(const double U) {
    family_(U, sys_);
    scale_ = la::Vector::Ones(sys_.K.rows());
    for (la::Index i = 0; i < scale_.size(); ++i) {
      const double kii = std::abs(sys_.K(i, i));
      if (kii > 0.0 && std::isfinite(kii)) {
        scale_(i) = 1.0 / std::sqrt(kii);
      }
    }
  }

  /// The spectrum at U (status failure: message filled).
  bool spectrum(const double U, la::ComplexVector& out, double& noise) {
    family_(U, sys_);
    ++eigen_solves_;
    const la::Status status = spectrum_of(sys_, d_, out);
    if (status != la::Status::success) {
      fail(U, status == la::Status::numerical_issue ? "the mass matrix M is singular"
                                                    : "the eigen-solver did not converge");
      return false;
    }
    // Absolute eigenvalue noise of a backward-stable solver: a small multiple of ε‖D‖.
    noise = 64.0 * kEps * d_.norm();
    return true;
  }

  /// The restriction of D at U to the invariant subspace of its count eigenvalues nearest
  /// sigma (la::quadratic_eigen_near). False when the subspace iteration fails (the caller
  /// then takes the full spectrum).
  bool near(const double U, const la::Complex sigma, const la::Index count, la::ComplexMatrix& h) {
    family_(U, sys_);
    ++near_solves_;
    la::NearEigenResult r = la::quadratic_eigen_near(sys_.M, sys_.C, sys_.K, sigma, count);
    if (r.status != la::Status::success) {
      return false;
    }
    h = std::move(r.h);
    return true;
  }

  /// det(S K_eq(U) S), S fixed by set_scaling().
  double determinant(const double U) {
    family_(U, sys_);
    const la::Matrix scaled = scale_.asDiagonal() * sys_.K * scale_.asDiagonal();
    return la::LuSolver(scaled).determinant();
  }

  [[nodiscard]] const std::string& message() const { return message_; }
  /// Eigen-analyses of D made so far.
  [[nodiscard]] long eigen_solves() const { return eigen_solves_; }
  /// Subspace iterations for the eigenvalues nearest a shift made so far.
  [[nodiscard]] long near_solves() const { return near_solves_; }

private:
  void fail(const double U, const char* what) {
    std::ostringstream s;
    s << "stability analysis at U = " << U << ": " << what;
    message_ = s.str();
  }

  const FrozenFamily& family_;
  dyn::SystemMatrices sys_;
  la::Matrix d_;
  la::Vector scale_;
  std::string message_;
  long eigen_solves_ = 0;
  long near_solves_ = 0;
};

/// Root of f on [a, b] with f(a), f(b) of opposite signs (toms748, Boost.Math).
template <class F>
double find_root(F&& f, double a, double b, double fa, double fb, const double tolerance) {
  if (a > b) {
    std::swap(a, b);
    std::swap(fa, fb);
  }
  if (fa == 0.0) {
    return a;
  }
  if (fb == 0.0) {
    return b;
  }
  std::uintmax_t max_iter = 200;
  const boost::math::tools::eps_tolerance<double> tol(
      static_cast<unsigned>(tolerance_bits(tolerance)));
  const std::pair<double, double> r =
      boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, max_iter);
  return 0.5 * (r.first + r.second);
}

/// Index of the value of `values` nearest to target, skipping `skip` (−1: none).
la::Index nearest(const la::ComplexVector& values, const la::Complex target, const la::Index skip) {
  la::Index best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (la::Index i = 0; i < values.size(); ++i) {
    const double dist = std::abs(values(i) - target);
    if (i != skip && dist < best_d) {
      best_d = dist;
      best = i;
    }
  }
  return best;
}

/// The two eigenvalues of a cluster: nearest to ta, then nearest to tb among the rest.
std::pair<la::Complex, la::Complex> pick_two(const la::ComplexVector& values, const la::Complex ta,
                                             const la::Complex tb) {
  const la::Index ia = nearest(values, ta, -1);
  const la::Index ib = nearest(values, tb, ia);
  return {values(ia), values(ib)};
}

/// Coalescence indicator c = Re (λa − λb)² of a cluster of two.
double coalescence_indicator(const la::Complex a, const la::Complex b) {
  const la::Complex d = a - b;
  return (d * d).real();
}

/// Initial numbering: pairs by ascending frequency; odd label Im > 0 (5.7).
la::ComplexVector initial_labels(const la::ComplexVector& raw, std::vector<int>& mode_partner) {
  const la::Index n2 = raw.size();
  std::vector<la::Index> order(static_cast<std::size_t>(n2));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](const la::Index a, const la::Index b) {
    const double ma = std::abs(raw(a));
    const double mb = std::abs(raw(b));
    return ma < mb || (ma == mb && raw(a).imag() > raw(b).imag());
  });
  std::vector<bool> used(static_cast<std::size_t>(n2), false);
  la::ComplexVector out(n2);
  mode_partner.assign(static_cast<std::size_t>(n2), 0);
  la::Index next = 0;
  for (const la::Index i : order) {
    if (used[static_cast<std::size_t>(i)]) {
      continue;
    }
    used[static_cast<std::size_t>(i)] = true;
    // Partner: the conjugate for a complex value, the next real value otherwise.
    la::Index partner = -1;
    double best = std::numeric_limits<double>::infinity();
    for (const la::Index j : order) {
      if (used[static_cast<std::size_t>(j)]) {
        continue;
      }
      const bool real_i = raw(i).imag() == 0.0;
      const bool real_j = raw(j).imag() == 0.0;
      if (real_i != real_j) {
        continue;
      }
      const double dist = real_i ? std::abs(raw(j)) : std::abs(raw(j) - std::conj(raw(i)));
      if (dist < best) {
        best = dist;
        partner = j;
      }
    }
    la::Complex first = raw(i);
    la::Complex second = partner >= 0 ? raw(partner) : raw(i);
    if (partner >= 0) {
      used[static_cast<std::size_t>(partner)] = true;
      if (first.imag() < second.imag() ||
          (first.imag() == 0.0 && std::abs(second) < std::abs(first))) {
        std::swap(first, second);
      }
    }
    out(next) = first;
    if (partner >= 0 && next + 1 < n2) {
      out(next + 1) = second;
      mode_partner[static_cast<std::size_t>(next)] = static_cast<int>(next + 1);
      mode_partner[static_cast<std::size_t>(next + 1)] = static_cast<int>(next);
      next += 2;
    } else {
      mode_partner[static_cast<std::size_t>(next)] = static_cast<int>(next);
      next += 1;
    }
  }
  return out;
}

/// Greedy matching by ascending distance (below): raw index assigned to each predicted value.
/// The pairs are sorted only up to a bound on the distance, raised (×4) until every predicted
/// value is assigned: greedy matching takes the sorted pairs in order, so the pairs below the
/// bound are taken exactly as in the sort of all n² pairs. bound ≥ 0: the start.
std::vector<la::Index> greedy_assignment(const la::ComplexVector& predicted,
                                         const la::ComplexVector& raw, double bound) {
  const la::Index n2 = raw.size();
  struct Pair {
    double d;
    la::Index p;
    la::Index r;
  };
  std::vector<Pair> pairs;
  pairs.reserve(static_cast<std::size_t>(n2 * n2));
  for (;;) {
    pairs.clear();
    double next = std::numeric_limits<double>::infinity();  // the nearest distance left out
    for (la::Index p = 0; p < n2; ++p) {
      for (la::Index r = 0; r < n2; ++r) {
        const double d = std::abs(predicted(p) - raw(r));
        if (d <= bound) {
          pairs.push_back({d, p, r});
        } else {
          next = std::min(next, d);
        }
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    std::vector<la::Index> of_p(static_cast<std::size_t>(n2), -1);
    std::vector<bool> taken(static_cast<std::size_t>(n2), false);
    la::Index assigned = 0;
    for (const Pair& q : pairs) {
      if (of_p[static_cast<std::size_t>(q.p)] < 0 && !taken[static_cast<std::size_t>(q.r)]) {
        of_p[static_cast<std::size_t>(q.p)] = q.r;
        taken[static_cast<std::size_t>(q.r)] = true;
        if (++assigned == n2) {
          break;
        }
      }
    }
    if (assigned == n2 || !std::isfinite(next)) {  // all assigned, or every pair was in
      return of_p;
    }
    bound = std::max(4.0 * bound, next);
  }
}

/// A match of a checked label p that is not clear: the label q that took the raw value nearest
/// to p's prediction after p's own match (its competitor; −1 when no label took it).
struct Ambiguity {
  la::Index p = -1;
  la::Index q = -1;
};

/// Matching of predicted values to new raw eigenvalues: greedy by ascending distance (the
/// closest pair first, then the closest of the rest, …). Writes the new values in label order
/// into out and returns the checked labels whose match was ambiguous. When every predicted
/// value has its own nearest raw value (the usual case along a sweep), that is what the greedy
/// matching assigns — a pair (p, r) with r nearest to p comes before every other pair of p, and
/// no other p′ can take r first, since p′'s own nearest pair comes before (p′, r) — so the
/// O(n² log n) sort runs only where two predicted values share a nearest one.
std::vector<Ambiguity> match(const la::ComplexVector& predicted, const la::ComplexVector& raw,
                             const double ambiguity, const double abs_tol,
                             const la::Index n_checked, la::ComplexVector& out) {
  const la::Index n2 = raw.size();
  const auto none = static_cast<la::Index>(-1);
  std::vector<la::Index> best(static_cast<std::size_t>(n2), none);
  std::vector<la::Index> second(static_cast<std::size_t>(n2), none);
  std::vector<double> d_best(static_cast<std::size_t>(n2), std::numeric_limits<double>::infinity());
  std::vector<double> d_next(static_cast<std::size_t>(n2), std::numeric_limits<double>::infinity());
  std::vector<bool> taken(static_cast<std::size_t>(n2), false);
  bool distinct = true;
  for (la::Index p = 0; p < n2; ++p) {  // squared distances here (no hypot), roots below
    const auto i = static_cast<std::size_t>(p);
    for (la::Index r = 0; r < n2; ++r) {
      const double d = std::norm(predicted(p) - raw(r));
      if (d < d_best[i]) {
        d_next[i] = d_best[i];
        second[i] = best[i];
        d_best[i] = d;
        best[i] = r;
      } else if (d < d_next[i]) {
        d_next[i] = d;
        second[i] = r;
      }
    }
    if (best[i] == none || taken[static_cast<std::size_t>(best[i])]) {
      distinct = false;
    } else {
      taken[static_cast<std::size_t>(best[i])] = true;
    }
    d_best[i] = std::sqrt(d_best[i]);
    d_next[i] = std::sqrt(d_next[i]);
  }
  double bound = 0.0;
  for (const double d : d_next) {
    bound = std::isfinite(d) ? std::max(bound, d) : bound;
  }
  const std::vector<la::Index> of_p = distinct ? best : greedy_assignment(predicted, raw, bound);
  std::vector<la::Index> label_of_raw(static_cast<std::size_t>(n2), none);
  out.resize(n2);
  for (la::Index p = 0; p < n2; ++p) {
    out(p) = raw(of_p[static_cast<std::size_t>(p)]);
    label_of_raw[static_cast<std::size_t>(of_p[static_cast<std::size_t>(p)])] = p;
  }
  std::vector<Ambiguity> unclear;
  for (la::Index p = 0; p < n_checked; ++p) {
    const auto i = static_cast<std::size_t>(p);
    const la::Index r = of_p[i];
    // The distance to the match and to the nearest other raw value.
    const double d1 = r == best[i] ? d_best[i] : std::abs(predicted(p) - raw(r));
    const double d2 = r == best[i] ? d_next[i] : d_best[i];
    if (d1 > abs_tol && d1 > ambiguity * d2) {
      const la::Index rival = r == best[i] ? second[i] : best[i];
      unclear.push_back({p, rival == none ? none : label_of_raw[static_cast<std::size_t>(rival)]});
    }
  }
  return unclear;
}

/// Conjugate partner of each label at one point (−1 for a real eigenvalue): for each label in
/// turn, the nearest unpaired eigenvalue on the other side of the real axis to its conjugate.
/// A real eigen-solver returns complex pairs as exact conjugates, so the nearest one is
/// usually at distance 0 and found by a binary search in the values sorted by (Re, Im); the
/// full scan is left for the rest (interpolated or perturbed values).
std::vector<int> conjugate_partners(const la::ComplexVector& lam) {
  const la::Index n2 = lam.size();
  std::vector<int> partner(static_cast<std::size_t>(n2), -1);
  const auto before = [&](const la::Complex a, const la::Complex b) {
    return a.real() < b.real() || (a.real() == b.real() && a.imag() < b.imag());
  };
  std::vector<la::Index> sorted(static_cast<std::size_t>(n2));
  std::iota(sorted.begin(), sorted.end(), 0);
  std::sort(sorted.begin(), sorted.end(),
            [&](const la::Index a, const la::Index b) { return before(lam(a), lam(b)); });
  const auto pair_up = [&](const la::Index j, const la::Index k) {
    partner[static_cast<std::size_t>(j)] = static_cast<int>(k);
    partner[static_cast<std::size_t>(k)] = static_cast<int>(j);
  };
  for (la::Index j = 0; j < n2; ++j) {
    if (lam(j).imag() == 0.0 || partner[static_cast<std::size_t>(j)] >= 0) {
      continue;
    }
    const la::Complex target = std::conj(lam(j));
    la::Index exact = n2;  // the lowest unpaired index equal to the conjugate
    for (auto it = std::lower_bound(sorted.begin(), sorted.end(), target,
                                    [&](const la::Index a, const la::Complex t) {
                                      return before(lam(a), t);
                                    });
         it != sorted.end() && lam(*it) == target; ++it) {
      if (partner[static_cast<std::size_t>(*it)] < 0) {
        exact = std::min(exact, *it);
      }
    }
    if (exact < n2) {
      pair_up(j, exact);
      continue;
    }
    la::Index best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (la::Index k = 0; k < n2; ++k) {
      if (k == j || partner[static_cast<std::size_t>(k)] >= 0 || lam(k).imag() == 0.0 ||
          (lam(k).imag() > 0.0) == (lam(j).imag() > 0.0)) {
        continue;
      }
      const double dist = std::abs(lam(k) - target);
      if (dist < best_d) {
        best_d = dist;
        best = k;
      }
    }
    if (best >= 0) {
      pair_up(j, best);
    }
  }
  return partner;
}

struct Point {
  double U = 0.0;
  la::ComplexVector lam;  // label order
  double det = 0.0;
  double noise = 0.0;
};

la::Complex lerp(const la::Complex a, const la::Complex b, const double s) {
  return a + (b - a) * s;
}

/// Whether branches j and k collide on the imaginary axis between the spectra a and b (label
/// order): both on it at one end, σ + iω and −σ + iω (the upper half of a Hamiltonian
/// quadruple, or its mirror) at the other.
bool imaginary_axis_collision(const la::ComplexVector& a, const la::ComplexVector& b,
                              const la::Index j, const la::Index k, const double noise) {
  const auto both_on_axis = [&](const la::ComplexVector& p) {
    return on_imaginary_axis(p(j), noise) && on_imaginary_axis(p(k), noise);
  };
  const auto symmetric_off_axis = [&](const la::ComplexVector& p) {
    const double size = std::abs(p(j).real() - p(k).real());
    const double slack = kAxisTol * std::abs(p(j));
    return !on_imaginary_axis(p(j), noise) &&
           std::abs(p(j).real() + p(k).real()) <= std::max(slack, 1e-6 * size) &&
           std::abs(p(j).imag() - p(k).imag()) <= std::max(slack, 1e-6 * size);
  };
  return (both_on_axis(a) && symmetric_off_axis(b)) || (both_on_axis(b) && symmetric_off_axis(a));
}

std::string label_of(const EventType type, const int a, const int b, const Labelling labelling) {
  const auto mode = [](const int label) { return (label + 1) / 2; };
  std::ostringstream s;
  s << 'U';
  if (labelling == Labelling::mode) {
    const int ma = std::min(mode(a), mode(b));
    const int mb = std::max(mode(a), mode(b));
    if (type == EventType::divergence || ma == mb) {
      s << ma;
    } else {
      s << ma << ',' << mb;
    }
    return s.str();
  }
  if (type == EventType::divergence) {
    s << a;
  } else {
    s << std::min(a, b) << ',' << std::max(a, b);
  }
  return s.str();
}

/// The branch tracker: numbers the eigenvalues at the start of the sweep (5.7) and follows each
/// label by continuity — a linear prediction from the last two points, greedy matching, the
/// step halved while a match of a tracked label is ambiguous and doubled again after.
class BranchTracker {
public:
  BranchTracker(const SweepOptions& options, Evaluator& eval) : options_(options), eval_(eval) {}

  /// Labels the spectrum at U_begin. false: the evaluation failed (the evaluator's message).
  bool start() {
    eval_.set_scaling(options_.U_begin);
    Point p0;
    la::ComplexVector raw;
    if (!eval_.spectrum(options_.U_begin, raw, p0.noise)) {
      return false;
    }
    p0.U = options_.U_begin;
    p0.lam = initial_labels(raw, mode_partner_);
    p0.det = eval_.determinant(p0.U);
    n_tracked_ = options_.modes == 0
                     ? p0.lam.size()
                     : std::min<la::Index>(p0.lam.size(), 2 * la::Index{options_.modes});
    points_.push_back(p0);
    return true;
  }

  [[nodiscard]] bool finished() const {
    return direction() * (options_.U_end - points_.back().U) <= 0.0;
  }

  /// One accepted step of at most h (not beyond U_end); h is halved while a match is ambiguous
  /// (down to min_step, where the match is accepted) and doubled for the next step.
  /// false: the evaluation failed (the evaluator's message).
  bool advance(double& h) {
    const Point& cur = points_.back();
    h = std::min(h, direction() * (options_.U_end - cur.U));
    Point next;
    la::ComplexVector raw;
    bool accepted = false;
    while (!accepted) {
      next.U = cur.U + direction() * h;
      if (!eval_.spectrum(next.U, raw, next.noise)) {
        return false;
      }
      const la::ComplexVector predicted = predict(next.U);
      const std::vector<Ambiguity> unclear =
          match(predicted, raw, options_.ambiguity, 4.0 * next.noise, n_tracked_, next.lam);
      if (within_coalescing_pairs(unclear, cur, next) || h <= options_.min_step) {
        accepted = true;
      } else {
        h = std::max(0.5 * h, options_.min_step);
      }
    }
    next.det = eval_.determinant(next.U);
    relabel_splits(cur, next);
    points_.push_back(next);
    h = std::min(2.0 * h, options_.step);
    return true;
  }

  [[nodiscard]] const std::vector<Point>& points() const { return points_; }
  /// Per label (0-based), the label it last formed a complex pair with (Sec. 5.2.4).
  [[nodiscard]] const std::vector<int>& mode_partner() const { return mode_partner_; }
  /// Labels 1 … n_tracked() are checked for ambiguity and searched for events.
  [[nodiscard]] la::Index n_tracked() const { return n_tracked_; }

private:
  [[nodiscard]] double direction() const { return options_.U_end > options_.U_begin ? 1.0 : -1.0; }

  [[nodiscard]] la::ComplexVector predict(const double U) const {
    const Point& a = points_.back();
    if (points_.size() < 2) {
      return a.lam;
    }
    const Point& b = points_[points_.size() - 2];
    const double s = (U - a.U) / (a.U - b.U);
    la::ComplexVector p = a.lam + (a.lam - b.lam) * s;
    for (la::Index j = 0; j < p.size(); ++j) {
      const bool real_a = a.lam(j).imag() == 0.0;
      const bool real_b = b.lam(j).imag() == 0.0;
      if (real_a && real_b) {
        // A real eigenvalue predicted as real stays on the axis (the matching compares with
        // exact reals of the real Schur form).
        p(j) = la::Complex(p(j).real(), 0.0);
      } else if (real_a != real_b) {
        // The last step crossed a coalescence, a square-root branch point (λ ≈ λc ± c√(U − Uc)):
        // a line through the two sides predicts neither, the last value is nearer.
        p(j) = a.lam(j);
      }
    }
    return p;
  }

  /// Whether every ambiguous match is one inside a pair coalescing in this step — labels p, q
  /// a conjugate pair at one end and two real values at the other (Sec. 5.2.1), or colliding
  /// on the imaginary axis (σ ± iω on one side). Which of the two takes which value is then no
  /// question of continuity (the two meet at the coalescence): relabel_splits() numbers a
  /// split pair and the locator finds the event from either assignment (its indicator
  /// Re (λp − λq)² and its label U_{min,max} are symmetric in p, q), so the step is accepted;
  /// any other ambiguity halves it. A real-axis coalescence counts only between tracked labels
  /// (the ones the locator searches for it).
  [[nodiscard]] bool within_coalescing_pairs(const std::vector<Ambiguity>& unclear,
                                             const Point& cur, const Point& next) const {
    if (unclear.empty()) {
      return true;
    }
    const std::vector<int> pc = conjugate_partners(cur.lam);
    const std::vector<int> pn = conjugate_partners(next.lam);
    const double noise = std::max(cur.noise, next.noise);
    return std::all_of(unclear.begin(), unclear.end(), [&](const Ambiguity& u) {
      if (u.q < 0) {
        return false;
      }
      const auto p = static_cast<std::size_t>(u.p);
      const auto q = static_cast<std::size_t>(u.q);
      const bool tracked = u.q < n_tracked_;
      const bool splits = pc[p] == static_cast<int>(u.q) && pn[p] < 0 && pn[q] < 0;
      const bool merges = pn[p] == static_cast<int>(u.q) && pc[p] < 0 && pc[q] < 0;
      return (tracked && (splits || merges)) ||
             imaginary_axis_collision(cur.lam, next.lam, u.p, u.q, noise);
    });
  }

  // Where a complex pair has split into two reals, the one nearer zero takes the smaller label;
  // the mode pairing follows the conjugate partners.
  void relabel_splits(const Point& cur, Point& next) {
    const std::vector<int> pc = conjugate_partners(cur.lam);
    const std::vector<int> pn = conjugate_partners(next.lam);
    for (std::size_t j = 0; j < pc.size(); ++j) {
      const int k = pc[j];
      if (k > static_cast<int>(j) && pn[j] < 0 && pn[static_cast<std::size_t>(k)] < 0) {
        const auto jj = static_cast<la::Index>(j);
        if (std::abs(next.lam(jj)) > std::abs(next.lam(k))) {
          std::swap(next.lam(jj), next.lam(k));
        }
      }
    }
    for (std::size_t j = 0; j < pn.size(); ++j) {
      if (pn[j] >= 0) {
        mode_partner_[j] = pn[j];
      }
    }
  }

  const SweepOptions& options_;
  Evaluator& eval_;
  std::vector<Point> points_;
  la::Index n_tracked_ = 0;
  std::vector<int> mode_partner_;
};

/// The event locator: between the last two points of the tracker, finds every divergence,
/// coalescence (on the real axis or the imaginary one: one locator, the axis a parameter) and
/// Hopf crossing, root-finds it and classifies the mode on either side.
class EventLocator {
public:
  EventLocator(const SweepOptions& options, Evaluator& eval) : options_(options), eval_(eval) {}

  /// Records the sign of Re λ of every label at the first point.
  void start(const BranchTracker& tracker) {
    const Point& p0 = tracker.points().front();
    hopf_memory_.assign(static_cast<std::size_t>(p0.lam.size()), {0, 0});
    const std::vector<int> partners = conjugate_partners(p0.lam);
    for (la::Index j = 0; j < p0.lam.size(); ++j) {
      (void)hopf_check(tracker.points(), j, partners[static_cast<std::size_t>(j)]);
    }
  }

  /// Every event between the last two points. false: an evaluation failed.
  bool detect(const BranchTracker& tracker) {
    const std::vector<Point>& points = tracker.points();
    const Point& a = points[points.size() - 2];
    const Point& b = points.back();
    const std::vector<int> pa = conjugate_partners(a.lam);
    const std::vector<int> pb = conjugate_partners(b.lam);
    const double noise = std::max(a.noise, b.noise);
    divergence(a, b, tracker.mode_partner());
    bool ok = true;
    const la::Index n_tracked = tracker.n_tracked();
    // Coalescences on the real axis (two reals ↔ a conjugate pair) among the tracked labels only:
    // they are no loss of stability, and the high, heavily damped modes crowd near −1/β_c where
    // their real/complex status is at round-off level.
    for (la::Index j = 0; j < n_tracked; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      for (const bool forward : {true, false}) {
        const std::vector<int>& pc = forward ? pb : pa;  // complex side
        const std::vector<int>& pr = forward ? pa : pb;  // real side
        const int k = pc[uj];
        if (k > static_cast<int>(j) && k < n_tracked && pr[uj] < 0 &&
            pr[static_cast<std::size_t>(k)] < 0) {
          const std::size_t found = events_.size();
          ok = ok && coalescence(a, b, j, k, Axis::real);
          ok = ok && (events_.size() == found || hopf_beside(points, j, k, forward));
        }
      }
    }
    // Every way into instability, over the whole spectrum whatever `modes` says: imaginary-axis
    // collisions (conservative gyroscopic systems) and Hopf crossings, on the upper half plane
    // only (the conjugates mirror them); divergences above.
    const la::Index n_all = a.lam.size();
    for (la::Index j = 0; j < n_all; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      if (a.lam(j).imag() > 0.0 && b.lam(j).imag() > 0.0 && pa[uj] >= 0 && pb[uj] >= 0) {
        for (la::Index k = j + 1; k < n_all; ++k) {
          if (a.lam(k).imag() > 0.0 && b.lam(k).imag() > 0.0 &&
              imaginary_axis_collision(a.lam, b.lam, j, k, noise)) {
            ok = ok && coalescence(a, b, j, k, Axis::imaginary);
          }
        }
      }
      ok = ok && hopf_check(points, j, pb[uj]);
    }
    return ok;
  }

  /// The events found, ascending in U, each once.
  [[nodiscard]] std::vector<CriticalValue> events() {
    std::sort(events_.begin(), events_.end(),
              [](const CriticalValue& x, const CriticalValue& y) { return x.U < y.U; });
    deduplicate();
    name_repeats();
    return events_;
  }

private:
  enum class Axis { real, imaginary };

  // Divergence: det K_eq changes sign; the eigenvalue involved is the one nearest zero.
  void divergence(const Point& a, const Point& b, const std::vector<int>& mode_partner) {
    if ((a.det < 0.0) == (b.det < 0.0) || a.det == 0.0) {
      return;
    }
    CriticalValue e;
    e.type = EventType::divergence;
    e.U = find_root([&](const double U) { return eval_.determinant(U); }, a.U, b.U, a.det, b.det,
                    options_.tolerance);
    la::Index j = 0;
    double best = std::numeric_limits<double>::infinity();
    for (la::Index k = 0; k < a.lam.size(); ++k) {
      const double size = std::abs(a.lam(k)) + std::abs(b.lam(k));
      if (size < best) {
        best = size;
        j = k;
      }
    }
    e.first = static_cast<int>(j) + 1;
    e.second = mode_partner[static_cast<std::size_t>(j)] + 1;
    e.eigenvalue = la::Complex(0.0, 0.0);
    finish(e, a, b);
  }

  // A Hopf crossing: the real part of a complex eigenvalue (upper half plane) changes sign
  // between the last point where it was clearly non-zero and this one, the eigenvalue staying
  // complex throughout. A real part at noise level (e.g. on a grid point at the crossing) does
  // not count as a sign.
  bool hopf_check(const std::vector<Point>& points, const la::Index j, const int partner) {
    const Point& b = points.back();
    auto& memory = hopf_memory_[static_cast<std::size_t>(j)];
    if (b.lam(j).imag() <= 0.0 || partner < 0) {
      memory = {0, 0};
      return true;
    }
    const double re = b.lam(j).real();
    if (on_imaginary_axis(b.lam(j), b.noise)) {
      return true;
    }
    const int sign = re < 0.0 ? -1 : 1;
    const std::size_t here = points.size() - 1;
    bool ok = true;
    if (memory.first != 0 && memory.first != sign) {
      ok = hopf(points[memory.second], b, j, partner);
    }
    memory = {sign, here};
    return ok;
  }

  /// The coalescence indicator at U of the cluster of two eigenvalues nearest the point of the
  /// axis below the interpolated centre of branches j and k between a and b (the real axis for
  /// a real coalescence, the imaginary one for a collision on it). A failed eigen-solve sets
  /// ok = false and returns 0.
  double cluster_indicator(const Point& a, const Point& b, const la::Index j, const la::Index k,
                           const double U, const Axis axis, bool& ok) {
    const la::Complex c = on_axis(centre(a, b, j, k, U), axis);
    la::ComplexMatrix h;
    if (eval_.near(U, c, 2, h)) {
      // (λa − λb)² = (λa + λb)² − 4 λa λb from the restriction's trace and determinant.
      const la::Complex trace = h(0, 0) + h(1, 1);
      const la::Complex det = h(0, 0) * h(1, 1) - h(0, 1) * h(1, 0);
      last_cluster_ = {U, 0.5 * trace};
      return (trace * trace - 4.0 * det).real();
    }
    la::ComplexVector raw;
    double noise = 0.0;
    if (!eval_.spectrum(U, raw, noise)) {
      ok = false;
      return 0.0;
    }
    const auto [x, y] = pick_two(raw, c, c);
    last_cluster_ = {U, 0.5 * (x + y)};
    return coalescence_indicator(x, y);
  }

  /// The interpolated centre of branches j and k at U between a and b.
  static la::Complex centre(const Point& a, const Point& b, const la::Index j, const la::Index k,
                            const double U) {
    const double s = (U - a.U) / (b.U - a.U);
    return 0.5 * (lerp(a.lam(j), b.lam(j), s) + lerp(a.lam(k), b.lam(k), s));
  }

  /// The point of the axis nearest z.
  static la::Complex on_axis(const la::Complex z, const Axis axis) {
    return axis == Axis::real ? la::Complex(z.real(), 0.0) : la::Complex(0.0, z.imag());
  }

  /// A coalescence of branches j < k between a and b on the given axis: a simple root of the
  /// cluster indicator Re (λa − λb)².
  bool coalescence(const Point& a, const Point& b, const la::Index j, const la::Index k,
                   const Axis axis) {
    const double fa = coalescence_indicator(a.lam(j), a.lam(k));
    const double fb = coalescence_indicator(b.lam(j), b.lam(k));
    if ((fa < 0.0) == (fb < 0.0)) {
      return true;  // not a sign change of the cluster indicator (cannot happen generically)
    }
    bool ok = true;
    const auto indicator = [&](const double U) {
      return cluster_indicator(a, b, j, k, U, axis, ok);
    };
    CriticalValue e;
    e.type = EventType::coalescence;
    last_cluster_ = {std::numeric_limits<double>::infinity(), la::Complex()};
    e.U = find_root(indicator, a.U, b.U, fa, fb, options_.tolerance);
    e.first = static_cast<int>(std::min(j, k)) + 1;
    e.second = static_cast<int>(std::max(j, k)) + 1;
    // The double eigenvalue: the cluster's mean at the root-finder's last evaluation (within
    // the tolerance of the root; the mean is analytic through the defective point), else
    // interpolated between the step's ends.
    const bool evaluated =
        std::abs(last_cluster_.first - e.U) <= 1e-6 * std::max(1.0, std::abs(e.U));
    e.eigenvalue = on_axis(evaluated ? last_cluster_.second : centre(a, b, j, k, e.U), axis);
    finish(e, a, b);
    return ok;
  }

  /// A Hopf crossing of the pair j, k in the step of its real-axis coalescence (the tracker does
  /// not refine a step at a coalescence, BranchTracker::within_coalescing_pairs): the real part
  /// of the complex side changes sign before the pair meets the real axis (a split, complex at
  /// a) or after it leaves it (a merge, complex at b), e.g. Sec. 5.3.2 item 7, the crossing at
  /// 16.49 just below the split at 16.58. Along the complex side Re λ runs from its value at
  /// the complex end (or the last point where it was clearly non-zero) to the double value λc
  /// of the coalescence: a sign change between them is a root of Re λ, located as hopf().
  bool hopf_beside(const std::vector<Point>& points, const la::Index j, const la::Index k,
                   const bool merge) {
    const Point& a = points[points.size() - 2];
    const Point& b = points.back();
    const CriticalValue& c = events_.back();  // the coalescence just located
    const double lc = c.eigenvalue.real();
    if (on_imaginary_axis(c.eigenvalue, std::max(a.noise, b.noise))) {
      return true;  // at the origin: the divergence of the pair, not a Hopf crossing
    }
    const Point& complex_end = merge ? b : a;
    const la::Index up = complex_end.lam(j).imag() > 0.0 ? j : k;
    const la::Index down = up == j ? k : j;
    Point at_c = complex_end;  // the pair at the coalescence, the rest as at the complex end
    at_c.U = c.U;
    at_c.lam(up) = la::Complex(lc, 0.0);
    at_c.lam(down) = la::Complex(lc, 0.0);
    const auto differs = [&](const double re) { return (re < 0.0) != (lc < 0.0); };
    if (merge) {
      const bool crosses = !on_imaginary_axis(b.lam(up), b.noise) && differs(b.lam(up).real());
      return !crosses || hopf(at_c, b, up, static_cast<int>(down));
    }
    const auto& memory = hopf_memory_[static_cast<std::size_t>(up)];
    const bool crosses = memory.first != 0 && differs(static_cast<double>(memory.first));
    return !crosses || hopf(points[memory.second], at_c, up, static_cast<int>(down));
  }

  bool hopf(const Point& a, const Point& b, const la::Index j, const int partner) {
    bool ok = true;
    const auto indicator = [&](const double U) {
      const double s = (U - a.U) / (b.U - a.U);
      const la::Complex target = lerp(a.lam(j), b.lam(j), s);
      la::ComplexMatrix h;
      if (eval_.near(U, target, 1, h)) {
        return h(0, 0).real();
      }
      la::ComplexVector raw;
      double n = 0.0;
      if (!eval_.spectrum(U, raw, n)) {
        ok = false;
        return 0.0;
      }
      return raw(nearest(raw, target, -1)).real();
    };
    CriticalValue e;
    e.type = EventType::hopf;
    e.U = find_root(indicator, a.U, b.U, a.lam(j).real(), b.lam(j).real(), options_.tolerance);
    e.first = std::min(static_cast<int>(j), partner) + 1;
    e.second = std::max(static_cast<int>(j), partner) + 1;
    const double s = (e.U - a.U) / (b.U - a.U);
    e.eigenvalue = la::Complex(0.0, lerp(a.lam(j), b.lam(j), s).imag());
    finish(e, a, b);
    return ok;
  }

  void finish(CriticalValue& e, const Point& a, const Point& b) {
    e.label = label_of(e.type, e.first, e.second, options_.labelling);
    classify_sides(e, a, b);
    events_.push_back(e);
  }

  /// The two eigenvalues nearest the targets ta and tb at U from shifts alone: of a cluster
  /// (a coalescence: the two nearest their mean), else one per target. False when a subspace
  /// iteration fails or both targets find one eigenvalue.
  bool near_pair(const double U, const la::Complex ta, const la::Complex tb, const bool cluster,
                 la::Complex& x, la::Complex& y) {
    la::ComplexMatrix h;
    if (cluster) {
      if (!eval_.near(U, 0.5 * (ta + tb), 2, h)) {
        return false;
      }
      const la::Complex half = 0.5 * (h(0, 0) + h(1, 1));
      const la::Complex root = std::sqrt(half * half - (h(0, 0) * h(1, 1) - h(0, 1) * h(1, 0)));
      x = half + root;
      y = half - root;
      return true;
    }
    la::ComplexMatrix hy;
    if (!eval_.near(U, ta, 1, h) || !eval_.near(U, tb, 1, hy)) {
      return false;
    }
    x = h(0, 0);
    y = hy(0, 0);
    // Two eigenvalues, not one found twice (the full spectrum's pick excludes the first).
    return std::abs(x - y) > kDistinctTol * std::max(std::abs(x), std::abs(y));
  }

  [[nodiscard]] PhasePortrait portrait_at(const double U, const Point& a, const Point& b,
                                          const int ia, const int ib, const bool cluster) {
    const double s = (U - a.U) / (b.U - a.U);
    const la::Complex ta = lerp(a.lam(ia), b.lam(ia), s);
    const la::Complex tb = lerp(a.lam(ib), b.lam(ib), s);
    // The pair is well separated from the event at U ± δ: its values are accurate to a small
    // multiple of ε relative to their size, or to the eigenvalue noise of D (that of the
    // step's ends when D is not formed).
    const auto portrait = [](const la::Complex x, const la::Complex y, const double noise) {
      return classify(x, y, std::max(kClassifyTol * std::max(std::abs(x), std::abs(y)), noise));
    };
    la::Complex x;
    la::Complex y;
    if (near_pair(U, ta, tb, cluster, x, y)) {
      // D is real: an eigenvalue whose imaginary part is within the noise is real (the
      // complex shift's round-off; the real QR gives it exactly real).
      const double noise = std::max(a.noise, b.noise);
      const auto real_within = [&](const la::Complex z) {
        const bool real = std::abs(z.imag()) <= std::max(kClassifyTol * std::abs(z), 4.0 * noise);
        return real ? la::Complex(z.real(), 0.0) : z;
      };
      return portrait(real_within(x), real_within(y), noise);
    }
    la::ComplexVector raw;
    double noise = 0.0;
    if (!eval_.spectrum(U, raw, noise)) {
      return PhasePortrait::degenerate;
    }
    const auto [px, py] = pick_two(raw, ta, tb);
    return portrait(px, py, noise);
  }

  void classify_sides(CriticalValue& e, const Point& a, const Point& b) {
    const double span = std::abs(b.U - a.U);
    const double delta = std::min(1e-4 * std::max(1.0, std::abs(e.U)), 0.25 * span);
    const Point& lo = a.U < b.U ? a : b;
    const Point& hi = a.U < b.U ? b : a;
    const bool cluster = e.type == EventType::coalescence;
    e.before = portrait_at(e.U - delta, lo, hi, e.first - 1, e.second - 1, cluster);
    e.after = portrait_at(e.U + delta, lo, hi, e.first - 1, e.second - 1, cluster);
  }

  // Conservative systems produce mirror events (the ± real pairs coalesce together): one entry
  // per (type, label, U), the one of the larger real part (the unstable side of a Hamiltonian
  // quadruple ±σ ± iω, which decides the stability; which mirror sorts first is round-off).
  // A conservative system's divergence is also a coalescence at λ = 0 (±iω → 0 → ±σ): it is
  // reported once, as the divergence.
  void deduplicate() {
    const auto same_U = [](const CriticalValue& x, const CriticalValue& y) {
      return std::abs(x.U - y.U) <= 1e-7 * std::max(1.0, std::abs(x.U));
    };
    std::vector<CriticalValue> out;
    for (const CriticalValue& e : events_) {
      const auto twin = std::find_if(out.begin(), out.end(), [&](const CriticalValue& o) {
        return o.type == e.type && o.label == e.label && same_U(o, e);
      });
      const bool dup = twin != out.end();
      if (dup && e.eigenvalue.real() > twin->eigenvalue.real()) {
        *twin = e;
      }
      const bool divergence_too =
          e.type == EventType::coalescence &&
          std::any_of(events_.begin(), events_.end(), [&](const CriticalValue& o) {
            return o.type == EventType::divergence && same_U(o, e);
          });
      if (!dup && !divergence_too) {
        out.push_back(e);
      }
    }
    events_ = std::move(out);
  }

  // The k-th event (k ≥ 2) of a label gets k − 1 primes.
  void name_repeats() {
    for (std::size_t i = 0; i < events_.size(); ++i) {
      events_[i].name = events_[i].label;
      for (std::size_t k = 0; k < i; ++k) {
        if (events_[k].label == events_[i].label) {
          events_[i].name += "\u2032";  // ′
        }
      }
    }
  }

  const SweepOptions& options_;
  Evaluator& eval_;
  std::vector<std::pair<int, std::size_t>> hopf_memory_;  // per label: last clear sign, point
  std::pair<double, la::Complex> last_cluster_;  // U and cluster mean of the last evaluation
  std::vector<CriticalValue> events_;
};

/// The sweep: the tracker advances, the locator examines each step.
StabilityResult sweep(const FrozenFamily& family, const SweepOptions& options) {
  StabilityResult result;
  Evaluator eval(family);
  BranchTracker tracker(options, eval);
  EventLocator locator(options, eval);
  if (!tracker.start()) {
    result.message = eval.message();
    result.eigen_solves = eval.eigen_solves();
    result.near_solves = eval.near_solves();
    return result;
  }
  locator.start(tracker);
  double h = options.step;
  while (!tracker.finished()) {
    if (!tracker.advance(h) || !locator.detect(tracker)) {
      result.message = eval.message();
      result.eigen_solves = eval.eigen_solves();
      result.near_solves = eval.near_solves();
      return result;
    }
  }
  result.status = la::Status::success;
  result.eigen_solves = eval.eigen_solves();
  result.near_solves = eval.near_solves();
  result.critical = locator.events();
  for (const Point& p : tracker.points()) {
    result.loci.U.push_back(p.U);
    result.loci.lambda.push_back(p.lam);
  }
  return result;
}

void check_options(const SweepOptions& o) {
  const char* where = "analyse";
  require_finite(where, "options.U_begin", o.U_begin);
  require_finite(where, "options.U_end", o.U_end);
  require(o.U_end != o.U_begin, where, "options.U_end", o.U_end, "a value different from U_begin");
  require_positive(where, "options.step", o.step);
  require(std::isfinite(o.min_step) && o.min_step > 0.0 && o.min_step <= o.step, where,
          "options.min_step", o.min_step, "a value in (0, step]");
  require(o.ambiguity > 0.0 && o.ambiguity < 1.0, where, "options.ambiguity", o.ambiguity,
          "a ratio in (0, 1)");
  require(o.modes >= 0, where, "options.modes", o.modes, "a count >= 0 (0: every mode)");
  check_tolerance(where, o.tolerance);
}

}  // namespace

StabilityResult analyse(const FrozenFamily& family, const SweepOptions& options) {
  check_options(options);
  return sweep(family, options);
}

std::vector<double> static_critical_values(const FrozenFamily& family, const double U_lo,
                                           const double U_hi, const int n_samples,
                                           const double tolerance) {
  const char* where = "static_critical_values";
  require_finite(where, "U_lo", U_lo);
  require(std::isfinite(U_hi) && U_hi > U_lo, where, "U_hi", U_hi, "a finite value > U_lo");
  require(n_samples >= 1, where, "n_samples", n_samples, "at least 1");
  check_tolerance(where, tolerance);
  Evaluator eval(family);
  eval.set_scaling(U_lo);
  std::vector<double> roots;
  double ua = U_lo;
  double fa = eval.determinant(ua);
  for (int i = 1; i <= n_samples; ++i) {
    const double ub = U_lo + (U_hi - U_lo) * i / n_samples;
    const double fb = eval.determinant(ub);
    if (fa != 0.0 && (fa < 0.0) != (fb < 0.0)) {
      roots.push_back(find_root([&](const double U) { return eval.determinant(U); }, ua, ub, fa,
                                fb, tolerance));
    }
    ua = ub;
    fa = fb;
  }
  return roots;
}

Refined refine(const FrozenFamily& family, const CriticalValue& near, const double half_width,
               const double tolerance) {
  const char* where = "refine";
  require_positive(where, "half_width", half_width);
  check_tolerance(where, tolerance);
  Refined out;
  out.value = near;
  Evaluator eval(family);
  eval.set_scaling(near.U - half_width);
  // The cluster is followed from the window's centre outwards by nearest values.
  la::Complex target = near.eigenvalue;
  bool ok = true;
  const auto indicator = [&](const double U) -> double {
    if (near.type == EventType::divergence) {
      return eval.determinant(U);
    }
    la::ComplexVector raw;
    double noise = 0.0;
    if (!eval.spectrum(U, raw, noise)) {
      ok = false;
      return 0.0;
    }
    if (near.type == EventType::hopf) {
      const la::Index i = nearest(raw, target, -1);
      target = raw(i);
      return raw(i).real();
    }
    const auto [x, y] = pick_two(raw, target, target);
    target = 0.5 * (x + y);
    if (near.eigenvalue.imag() == 0.0) {
      target = la::Complex(target.real(), 0.0);
    }
    return coalescence_indicator(x, y);
  };
  constexpr int kSamples = 16;
  const la::Complex centre_target = target;
  for (const double side : {1.0, -1.0}) {
    target = centre_target;
    double prev_U = near.U;
    double prev_f = indicator(prev_U);
    for (int i = 1; i <= kSamples / 2 && ok; ++i) {
      const double U = near.U + side * half_width * i / (0.5 * kSamples);
      const la::Complex before = target;
      const double f = indicator(U);
      if (prev_f != 0.0 && (f < 0.0) != (prev_f < 0.0)) {
        target = before;
        const double root = find_root(indicator, prev_U, U, prev_f, f, tolerance);
        if (ok) {
          out.value.U = root;
          out.value.eigenvalue = target;
          out.status = la::Status::success;
        }
        return out;
      }
      prev_U = U;
      prev_f = f;
    }
  }
  return out;
}

}  // namespace flexb::stab
