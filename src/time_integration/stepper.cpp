// Time integration, internal: one step of the generalised-α family (see stepper.hpp).
//
// Implementation note. Both methods are one family: generalised-α with α_m = α_f = 0 is Newmark
// (β = α, γ = δ). The step is solved for Ÿ_{n+1} (acceleration form) rather than for Y_{n+1} as
// App. C, Eq. (45) writes it. The two are algebraically identical ([K̂] = S/(α Δt²)), but
// recovering Ÿ from Eq. (37) divides a difference of displacements by α Δt²; with the thesis's
// initial Δt = 1e-6 s that cancellation loses about 12 digits of the acceleration, which the
// jerk rule then reads. The acceleration form has no such cancellation.
#include "time_integration/stepper.hpp"

#include "contracts/contracts.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <string>
#include <utility>

namespace flexb::integ::detail {

namespace {

/// "name(i, j) = value" for the first non-finite entry of a (column-major order), or "".
std::string first_non_finite(const char* name, const la::Matrix& a) {
  for (la::Index j = 0; j < a.cols(); ++j) {
    for (la::Index i = 0; i < a.rows(); ++i) {
      if (!std::isfinite(a(i, j))) {
        return std::string(name) + "(" + std::to_string(i) + ", " + std::to_string(j) +
               ") = " + format_value(a(i, j));
      }
    }
  }
  return {};
}

/// "name[i] = value (DOF i of n)" for the first non-finite entry of x, or "".
std::string first_non_finite(const char* name, const la::Vector& x) {
  for (la::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) {
      return std::string(name) + "[" + std::to_string(i) + "] = " + format_value(x(i)) +
             " (DOF " + std::to_string(i) + " of " + std::to_string(x.size()) + ")";
    }
  }
  return {};
}

/// The same over the band of a (the entries outside it are zero), in the same order.
std::string first_non_finite(const char* name, const la::BandMatrix& a) {
  const la::Index n = a.size();
  for (la::Index j = 0; j < n; ++j) {
    const BandRows r = band_rows(j, n, a.bandwidth());
    for (la::Index i = r.first; i <= r.last; ++i) {
      if (!std::isfinite(a.column(j)[i])) {
        return std::string(name) + "(" + std::to_string(i) + ", " + std::to_string(j) +
               ") = " + format_value(a.column(j)[i]);
      }
    }
  }
  return {};
}

/// Where a non-finite value of a step first shows: in the matrices formed for it (at t_eval),
/// in its right-hand side or in the state it produced — the entry and its value, as deal.II's
/// ExcIndexRange names both. Mats: dyn::SystemMatrices or dyn::BandedSystemMatrices.
template <class Mats>
std::string describe_non_finite(const Mats& m, const double t_eval, const la::Vector& rhs,
                                const State& out) {
  using Stored = decltype(m.M);
  const std::string at = " in the matrices at t = " + format_value(t_eval) + " s";
  for (const auto& [name, a] : {std::pair<const char*, const Stored*>{"M", &m.M},
                                {"C", &m.C}, {"K", &m.K}}) {
    if (std::string d = first_non_finite(name, *a); !d.empty()) {
      return d + at;
    }
  }
  if (std::string d = first_non_finite("F", m.F); !d.empty()) {
    return d + at;
  }
  if (std::string d = first_non_finite("r", rhs); !d.empty()) {
    return d + " in the step's right-hand side (F - C, K times the predicted state)";
  }
  for (const auto& [name, x] : {std::pair<const char*, const la::Vector*>{"Y", &out.y},
                                {"dY/dt", &out.v}, {"d2Y/dt2", &out.a}}) {
    if (std::string d = first_non_finite(name, *x); !d.empty()) {
      return d + " in the state at t = " + format_value(out.t) + " s";
    }
  }
  return "the effective matrix of the step is not finite";
}

}  // namespace

Family family(const Options& o) {
  if (o.method == Method::newmark) {
    return {0.0, 0.0, o.newmark_alpha, o.newmark_delta};
  }
  const double r = o.rho_infinity;
  const double am = (2.0 * r - 1.0) / (r + 1.0);
  const double af = r / (r + 1.0);
  const double g = 0.5 - am + af;
  const double b = 0.25 * (1.0 - am + af) * (1.0 - am + af);
  return {am, af, b, g};
}

namespace {

/// The coefficients of the step's equilibrium: S = c_m M + c_c C + c_k K and
/// rhs = F − M a_w − C v_w − K y_w (a_w = α_m Ÿ_n, v_w, y_w the weighted predictors).
struct Effective {
  double c_m;
  double c_c;
  double c_k;
};

/// Column j of a dense matrix.
const double* col(const la::Matrix& a, const la::Index j) { return a.col(j).data(); }
double* col(la::Matrix& a, const la::Index j) { return a.col(j).data(); }

/// Bit 63 set when the exponent of x is all ones (x infinite or NaN): the exponent field plus
/// one in its lowest place carries into the sign's place only then. OR-ed over many values,
/// integer operations without a chain of floating-point additions (NFR-INT-4).
std::uint64_t non_finite_bit(const double x) {
  constexpr std::uint64_t kExponent = 0x7FF0000000000000U;
  constexpr std::uint64_t kExponentUnit = 0x0010000000000000U;
  return (std::bit_cast<std::uint64_t>(x) & kExponent) + kExponentUnit;
}
bool no_non_finite_bit(const std::uint64_t flags) { return (flags >> 63U) == 0U; }

/// S = c_m M + c_c C + c_k K over the whole band storage (flat: each column's band is
/// contiguous, and the slots outside the matrix are zero in M, C, K, so zero in S); true when
/// every entry of S is finite.
bool band_storage_combination(const Effective& e, const dyn::BandedSystemMatrices& m,
                              la::BandMatrix& s) {
  const double* pm = m.M.data();
  const double* pc = m.C.data();
  const double* pk = m.K.data();
  double* ps = s.data();
  std::uint64_t flags = 0;
  const la::Index size = s.storage_size();
  for (la::Index k = 0; k < size; ++k) {
    ps[k] = e.c_m * pm[k] + e.c_c * pc[k] + e.c_k * pk[k];
    flags |= non_finite_bit(ps[k]);
  }
  return no_non_finite_bit(flags);
}

/// rhs = F − M a_w − C v_w − K y_w on the band of M, C, K in band storage (a_w only when
/// with_mass), row by row: each entry's terms in the order of the columns, a column's M, C, K
/// term in that order, as the dense form takes them column by column (bit for bit the same),
/// but summed in a register instead of read back from the stored entry after each column (a
/// load of what the column before stored one entry over, which stalls store forwarding);
/// true when every entry is finite.
bool band_storage_rhs(const dyn::BandedSystemMatrices& m, const la::Vector& a_w,
                      const bool with_mass, const la::Vector& v_w, const la::Vector& y_w,
                      la::Vector& rhs) {
  const la::Index n = m.F.size();
  const la::Index b = m.M.bandwidth();
  const la::Index step = 2 * b;  // from A(i, j) to A(i, j + 1) in the band storage
  const la::Index down = 2 * b + 1;  // from A(i, j) to A(i + 1, j + 1)
  const double* pm = m.M.data();
  const double* pc = m.C.data();
  const double* pk = m.K.data();
  std::uint64_t flags = 0;
  la::Index i = 0;
  const auto one_row = [&] {
    const BandRows r = band_rows(i, n, b);  // the columns of row i's band
    const la::Index at = r.first * step + b + i;
    double sum = m.F(i);
    for (la::Index j = r.first, k = at; j <= r.last; ++j, k += step) {
      if (with_mass) {
        sum -= pm[k] * a_w(j);
      }
      sum -= pc[k] * v_w(j);
      sum -= pk[k] * y_w(j);
    }
    rhs(i) = sum;
    flags |= non_finite_bit(sum);
    ++i;
  };
  while (i < b && i < n) {  // the first rows, their band cut by the matrix's start
    one_row();
  }
  constexpr la::Index kRows = 4;  // rows at once whose bands are whole: independent chains
  for (; i + kRows - 1 + b < n; i += kRows) {
    std::array<double, kRows> sum{m.F(i), m.F(i + 1), m.F(i + 2), m.F(i + 3)};
    const la::Index at = (i - b) * step + b + i;  // A(i, i − b)
    for (la::Index c = 0; c <= 2 * b; ++c) {      // column i − b + c of row i, the same
      const la::Index j = i - b + c;              // offset of the rows below
      for (la::Index q = 0; q < kRows; ++q) {
        const la::Index k = at + q * down + c * step;
        auto& s_q = sum[static_cast<std::size_t>(q)];
        if (with_mass) {
          s_q -= pm[k] * a_w(j + q);
        }
        s_q -= pc[k] * v_w(j + q);
        s_q -= pk[k] * y_w(j + q);
      }
    }
    for (la::Index q = 0; q < kRows; ++q) {
      rhs(i + q) = sum[static_cast<std::size_t>(q)];
      flags |= non_finite_bit(sum[static_cast<std::size_t>(q)]);
    }
  }
  while (i < n) {  // the last rows
    one_row();
  }
  return no_non_finite_bit(flags);
}

/// S and rhs of the step over the band of M, C, K (entries of S outside it are left as they
/// are: zero); false when an entry of S or rhs is not finite. a_w is used only when with_mass
/// (α_m ≠ 0). Dense: S and rhs in one pass. Each entry of S and of rhs takes the same
/// operations in the same order as in band storage (band_storage_combination, band_storage_rhs).
bool effective_system(const Effective& e, const dyn::SystemMatrices& m, const la::Vector& a_w,
                      const bool with_mass, const la::Vector& v_w, const la::Vector& y_w,
                      const la::Index b, la::Matrix& s, la::Vector& rhs) {
  const la::Index n = m.F.size();
  rhs = m.F;
  double sum = 0.0;  // NaN or inf when an entry is
  for (la::Index j = 0; j < n; ++j) {
    const BandRows r = band_rows(j, n, b);
    const double* mj = col(m.M, j);
    const double* cj = col(m.C, j);
    const double* kj = col(m.K, j);
    double* out = rhs.data();
    const double vj = v_w(j);
    const double yj = y_w(j);
    if (with_mass) {
      const double aj = a_w(j);
      for (la::Index i = r.first; i <= r.last; ++i) {
        out[i] -= mj[i] * aj;
      }
    }
    double* sj = col(s, j);
    for (la::Index i = r.first; i <= r.last; ++i) {
      sj[i] = e.c_m * mj[i] + e.c_c * cj[i] + e.c_k * kj[i];
      out[i] -= cj[i] * vj;
      out[i] -= kj[i] * yj;
      sum += sj[i] * 0.0;  // 0 for a finite entry, NaN otherwise
    }
  }
  for (la::Index i = 0; i < n; ++i) {
    sum += rhs(i) * 0.0;
  }
  return sum == 0.0;
}

/// The same in band storage.
bool effective_system(const Effective& e, const dyn::BandedSystemMatrices& m,
                      const la::Vector& a_w, const bool with_mass, const la::Vector& v_w,
                      const la::Vector& y_w, const la::Index /*b: m's*/, la::BandMatrix& s,
                      la::Vector& rhs) {
  const bool s_finite = band_storage_combination(e, m, s);
  return band_storage_rhs(m, a_w, with_mass, v_w, y_w, rhs) && s_finite;
}

/// A = B on the band of half-bandwidth b (bitwise), both dense.
bool band_equal(const la::Matrix& a, const la::Matrix& other, const la::Index n,
                const la::Index b) {
  for (la::Index j = 0; j < n; ++j) {
    const BandRows r = band_rows(j, n, b);
    const double* aj = col(a, j);
    const double* oj = col(other, j);
    for (la::Index i = r.first; i <= r.last; ++i) {
      if (aj[i] != oj[i]) {
        return false;
      }
    }
  }
  return true;
}
/// The same in band storage of one size: the whole storage (its slots outside the matrix are
/// zero in both).
bool band_equal(const la::BandMatrix& a, const la::BandMatrix& other) {
  return std::equal(a.data(), a.data() + a.storage_size(), other.data());
}
}  // namespace

Stepper::Stepper(dyn::SystemMatrices initial, const dyn::SecondOrderSystem& system,
                 const Family& f)
    : system_(system), f_(f), mats_(std::move(initial)),
      lu_(system.n_dofs(), la::BandRule::half),
      band_(std::clamp<la::Index>(system.bandwidth(), 0, system.n_dofs() - 1)),
      banded_(system.forms_banded() && system.bandwidth() == band_ &&
              lu_.storage_for(band_, band_) == la::StepStorage::banded) {
  const la::Index n = system.n_dofs();
  rhs_ = la::zeros(n);
  yp_ = la::zeros(n);
  vp_ = la::zeros(n);
  work_ = la::zeros(n);
  y_work_ = la::zeros(n);
  mass_work_ = la::zeros(n);
  measure_work_ = la::zeros(n);
  if (banded_) {  // the matrices of every step in band storage (stepper.hpp)
    mats_ = dyn::SystemMatrices{};
    for (la::BandMatrix* a : {&bmats_.M, &bmats_.C, &bmats_.K, &s_band_, &factored_band_}) {
      a->resize(n, band_);
    }
    bmats_.F = la::zeros(n);
  } else {
    s_matrix_ = la::zeros(n, n);
    factored_ = la::zeros(n, n);
  }
}

double Stepper::energy_measure(const la::Vector& y, const la::Vector& v) {
  if (banded_) {
    bmats_.M.multiply(v, measure_work_);
  } else {
    measure_work_.noalias() = mats_.M * v;
  }
  const double kinetic = v.dot(measure_work_);
  return kinetic + stiffness_measure(y);
}

double Stepper::stiffness_measure(const la::Vector& y) {
  if (banded_) {
    bmats_.K.multiply(y, measure_work_);
  } else {
    measure_work_.noalias() = mats_.K * y;
  }
  return std::abs(y.dot(measure_work_));
}

StepResult Stepper::step(const State& s, const double h, State& out) {
  t_eval_ = s.t + (1.0 - f_.alpha_f) * h;
  out.t = s.t + h;
  const dyn::FormResult formed = banded_ ? system_.banded_matrices(t_eval_, bmats_)
                                         : system_.matrices(t_eval_, mats_);
  if (!formed.formed()) {
    failure_reason_ = formed.reason;
    return StepResult::system_failure;
  }
  // Predictors: the parts of Y_{n+1}, Ẏ_{n+1} that do not depend on Ÿ_{n+1} (Eqs. 34, 35).
  yp_ = s.y + h * s.v + (h * h * (0.5 - f_.beta)) * s.a;
  vp_ = s.v + (h * (1.0 - f_.gamma)) * s.a;
  const double wf = 1.0 - f_.alpha_f;
  // Equilibrium at t_{n+1−α_f} (Eq. 36 for Newmark), solved for Ÿ_{n+1}; M, C, K are zero
  // outside the system's band, so every product is taken on the band only (NFR-INT-4):
  // rhs = F − α_m M Ÿ_n − C (w_f Ṽ + α_f Ẏ_n) − K (w_f Ỹ + α_f Y_n).
  const bool with_mass = f_.alpha_m != 0.0;
  if (with_mass) {
    mass_work_ = f_.alpha_m * s.a;
  }
  work_ = wf * vp_ + f_.alpha_f * s.v;
  y_work_ = wf * yp_ + f_.alpha_f * s.y;
  const Effective e{1.0 - f_.alpha_m, wf * f_.gamma * h, wf * f_.beta * h * h};
  const bool finite =
      banded_ ? effective_system(e, bmats_, mass_work_, with_mass, work_, y_work_, band_,
                                 s_band_, rhs_)
              : effective_system(e, mats_, mass_work_, with_mass, work_, y_work_, band_,
                                 s_matrix_, rhs_);
  if (!finite) {
    return StepResult::non_finite;
  }
  refactor_if_changed();
  if (lu_.pivot_status() != la::Status::success) {
    return StepResult::singular;
  }
  lu_.solve(rhs_, out.a);
  out.y = yp_ + (h * h * f_.beta) * out.a;
  out.v = vp_ + (h * f_.gamma) * out.a;
  return out.y.allFinite() && out.v.allFinite() && out.a.allFinite() ? StepResult::ok
                                                                     : StepResult::non_finite;
}

void Stepper::refactor_if_changed() {
  // The factorisation is reused when S is bitwise the factorised one; otherwise S is
  // factorised and becomes that one (a swap, not a copy: the next step overwrites the band of
  // the other, whose entries outside the band are zero as S's).
  const la::Index n = rhs_.size();
  if (banded_) {
    if (!has_factor_ || !band_equal(s_band_, factored_band_)) {
      lu_.factor(s_band_);
      std::swap(s_band_, factored_band_);
      has_factor_ = true;
      ++factorisations_;
    }
    return;
  }
  if (!has_factor_ || !band_equal(s_matrix_, factored_, n, band_)) {
    lu_.factor(s_matrix_, band_, band_);
    std::swap(s_matrix_, factored_);
    has_factor_ = true;
    ++factorisations_;
  }
}

std::string Stepper::non_finite_detail(const State& trial) const {
  return banded_ ? describe_non_finite(bmats_, t_eval_, rhs_, trial)
                 : describe_non_finite(mats_, t_eval_, rhs_, trial);
}

bool equilibrium_acceleration(const dyn::SystemMatrices& m, const la::Vector& y,
                              const la::Vector& v, la::Vector& a) {
  const la::Vector rhs = m.F - m.K * y - m.C * v;  // Eq. (42)
  if (!m.M.allFinite() || !rhs.allFinite()) {
    return false;
  }
  const la::LuSolver lu(m.M);
  if (lu.status() != la::Status::success) {
    return false;
  }
  a = lu.solve(rhs);
  return true;
}

}  // namespace flexb::integ::detail
