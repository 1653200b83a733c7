// Driver test of the dynamic equations module (interfaces/dynamic_equations.md, test plan).
// Inputs: protruding beams of 1…10 elements with every effect on or off, axial states of
// extrusion (L̇ > 0) and retraction (L̇ < 0) with L̈ of both signs and zero; expected values
// from identities of the assembly (constrained = unconstrained with rows/columns removed,
// symmetric part of C_eq = Ṁ), from the modal definition of the damping ratio, and from
// the effect rules of SRS Sec. 4.4 (counts of formed terms).
#include "dynamic_equations/beam_system.hpp"

#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "flexb_test_support.hpp"
#include "linear_solvers/linear_solvers.hpp"
#include "rayleigh_damping/rayleigh_damping.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace {

using flexb::db::AxialState;
using flexb::db::Cause;
using flexb::db::DampingKind;
using flexb::db::ModelSpec;
using flexb::db::TipSupport;
using flexb::dyn::BeamSystem;
using flexb::dyn::FormedTerms;
using flexb::dyn::SystemMatrices;
using flexb::la::Matrix;
using flexb::testing::kRoundOff;
using flexb::testing::near;

constexpr double kRhoA = 0.0183;
constexpr double kEI = 5.345 * kRhoA;

ModelSpec spec_with(const int n, const Cause cause, const double tip_mass, const TipSupport tip) {
  ModelSpec s = flexb::db::protruding_beam_spec(n, kRhoA, kEI);
  s.cause = cause;
  s.tip_mass = tip_mass;
  s.tip = tip;
  s.effects = flexb::db::implied_effects(s);
  return s;
}

double max_abs(const Matrix& a) { return a.size() == 0 ? 0.0 : a.cwiseAbs().maxCoeff(); }

}  // namespace

// Only the terms of the scene's effects are formed (SRS Sec. 4.4), checked through
// the FormedTerms the assembly returns: a constant-velocity scene never forms k2, an
// acceleration-field scene never does, a root-force scene with L̈ ≠ 0 forms it in every
// element; without a tip mass no element receives m̂; with one, the tip element's m and
// every k2 do. Counts are exact.
// @req R-ASSY-3 R-MODEL-4
TEST(DynamicEquations, FormsOnlyTheTermsOfTheEffects) {
  SystemMatrices out;
  const AxialState accelerating{1.0, 0.2, 0.5};
  const AxialState constant_speed{1.0, 0.2, 0.0};
  const BeamSystem root{flexb::db::Model(spec_with(6, Cause::root_force, 0.0, TipSupport::free))};
  FormedTerms f = root.assemble(constant_speed, out);
  EXPECT_EQ(f.elements, 6);
  EXPECT_EQ(f.k2_elements, 0);
  EXPECT_EQ(f.tip_mass_elements, 0);
  EXPECT_FALSE(f.damping);
  f = root.assemble(accelerating, out);
  EXPECT_EQ(f.k2_elements, 6);
  EXPECT_EQ(f.tip_mass_elements, 0);
  const BeamSystem field{
      flexb::db::Model(spec_with(6, Cause::acceleration_field, 0.0, TipSupport::free))};
  EXPECT_EQ(field.assemble(accelerating, out).k2_elements, 0);
  const BeamSystem tip{flexb::db::Model(spec_with(6, Cause::root_force, 0.01, TipSupport::free))};
  f = tip.assemble(accelerating, out);
  EXPECT_EQ(f.k2_elements, 6);
  EXPECT_EQ(f.tip_mass_elements, 6);
  EXPECT_EQ(tip.assemble(constant_speed, out).tip_mass_elements, 1);  // only m(2,2) of the tip element
}

// A zero-magnitude effect gives the same answer as an absent one, bit for bit: a tip mass of
// 0 kg with the effect on, damping ratios ξ1 = ξ2 = 0 with the effect on, and the
// axial_load effect at L̈ = 0.
// @req R-ASSY-4 R-MODEL-4
TEST(DynamicEquations, ZeroMagnitudeEffectEqualsAbsentEffect) {
  const AxialState s{0.8, -0.3, 0.7};
  ModelSpec base = spec_with(5, Cause::acceleration_field, 0.0, TipSupport::free);
  SystemMatrices a;
  (void)BeamSystem(flexb::db::Model(base)).assemble(s, a);
  ModelSpec zero_tip = base;
  zero_tip.effects.tip_mass = true;
  ModelSpec zero_damping = base;
  zero_damping.damping = {DampingKind::constant_ratios, 0.0, 0.0};
  zero_damping.effects.physical_damping = true;
  for (const ModelSpec& spec : {zero_tip, zero_damping}) {
    SystemMatrices b;
    (void)BeamSystem(flexb::db::Model(spec)).assemble(s, b);
    EXPECT_EQ(max_abs(a.M - b.M), 0.0);
    EXPECT_EQ(max_abs(a.C - b.C), 0.0);
    EXPECT_EQ(max_abs(a.K - b.K), 0.0);
  }
  ModelSpec root = base;
  root.cause = Cause::root_force;
  root.effects.axial_load = true;
  SystemMatrices c;
  SystemMatrices d;
  const AxialState no_acc{0.8, -0.3, 0.0};
  (void)BeamSystem(flexb::db::Model(base)).assemble(no_acc, c);
  (void)BeamSystem(flexb::db::Model(root)).assemble(no_acc, d);
  EXPECT_EQ(max_abs(c.K - d.K), 0.0);
}

// The constrained matrices are the unconstrained ones with the constrained rows and columns
// removed (exact: the same sums in the same order); the structure of (3.30), (3.31) holds for
// the assembly: sym(C_eq) = Ṁ, C_eq − Ṁ = C2 − C2ᵀ skew, K_eq = K + Ċ2 − K1 − K2; F = 0.
// @req R-ASSY-5
TEST(DynamicEquations, ConstrainedIsUnconstrainedWithRowsRemoved) {
  for (const TipSupport tip : {TipSupport::free, TipSupport::pinned, TipSupport::clamped}) {
    const BeamSystem sys{flexb::db::Model(spec_with(4, Cause::root_force, 0.02, tip))};
    const AxialState s{1.2, 0.4, -0.9};
    SystemMatrices c;
    SystemMatrices u;
    (void)sys.assemble(s, c);
    (void)sys.assemble_unconstrained(s, u);
    ASSERT_EQ(u.M.rows(), 10);
    std::vector<flexb::la::Index> keep;
    for (flexb::la::Index k = 0; k < u.M.rows(); ++k) {
      if (sys.model().free_dof(k) >= 0) {
        keep.push_back(k);
      }
    }
    ASSERT_EQ(static_cast<flexb::la::Index>(keep.size()), sys.n_dofs());
    for (std::size_t i = 0; i < keep.size(); ++i) {
      for (std::size_t j = 0; j < keep.size(); ++j) {
        const auto fi = static_cast<flexb::la::Index>(i);
        const auto fj = static_cast<flexb::la::Index>(j);
        EXPECT_EQ(c.M(fi, fj), u.M(keep[i], keep[j]));
        EXPECT_EQ(c.C(fi, fj), u.C(keep[i], keep[j]));
        EXPECT_EQ(c.K(fi, fj), u.K(keep[i], keep[j]));
      }
    }
    EXPECT_EQ(c.F.size(), sys.n_dofs());
    EXPECT_EQ(max_abs(c.F), 0.0);
    flexb::dyn::SystemParts p;
    (void)sys.assemble_parts(s, true, p);
    EXPECT_LE(max_abs(flexb::la::symmetric_part(c.C) - p.M_dot), kRoundOff * max_abs(p.M_dot));
    EXPECT_TRUE(flexb::la::is_skew_symmetric(c.C - p.M_dot, kRoundOff));
    EXPECT_LE(max_abs(c.K - (p.K + p.C2_dot - p.K1 - p.K2)), kRoundOff * max_abs(c.K));
    EXPECT_LE(max_abs(c.M - p.M), 0.0);
  }
}

// Sec. 3.3 claims the symmetric part of C_eq (= Ṁ) is positive definite during extrusion and
// negative definite during retraction. The assembled, constrained Ṁ = L̇ dM/dL (n = 1…10
// elements, root clamped) was examined and the test asserts what holds:
// - free tip: Ṁ is indefinite, with exactly one negative eigenvalue for extrusion; it is small
//   (λ_min/λ_max = −2.3e-3 for n = 1, −1.6e-4 for n = 4, −2.4e-5 for n = 10) and shrinks
//   under refinement (≈ n⁻²), so the claim holds only in the limit n → ∞;
// - pinned or clamped tip: Ṁ is positive definite for every n checked;
// - retraction (L̇ < 0): Ṁ changes sign exactly (it is linear in L̇).
// The element matrix itself is indefinite (MdotIsIndefiniteForTheElement). Eigenvalue signs
// are decided with a margin of 1e-12·λ_max (round-off of the eigen-solve).
// @req R-ASSY-6
TEST(DynamicEquations, AssembledMdotDefiniteness) {
  double previous_ratio = 1.0;
  for (const int n : {1, 2, 4, 10}) {
    for (const TipSupport tip : {TipSupport::free, TipSupport::pinned, TipSupport::clamped}) {
      if (n == 1 && tip == TipSupport::clamped) {
        continue;  // no free DOF
      }
      const BeamSystem sys{flexb::db::Model(spec_with(n, Cause::acceleration_field, 0.0, tip))};
      flexb::dyn::SystemParts ext;
      flexb::dyn::SystemParts ret;
      (void)sys.assemble_parts(AxialState{1.0, 0.5, 0.0}, true, ext);
      (void)sys.assemble_parts(AxialState{1.0, -0.5, 0.0}, true, ret);
      EXPECT_EQ(max_abs(ext.M_dot + ret.M_dot), 0.0);
      const auto r =
          flexb::la::symmetric_generalized_eigen(ext.M_dot, flexb::la::identity(ext.M_dot.rows()));
      ASSERT_EQ(r.status, flexb::la::Status::success);
      const double lmax = r.eigenvalues(r.eigenvalues.size() - 1);
      int negative = 0;
      for (flexb::la::Index i = 0; i < r.eigenvalues.size(); ++i) {
        negative += r.eigenvalues(i) < -1e-12 * lmax ? 1 : 0;
      }
      if (tip == TipSupport::free) {
        EXPECT_EQ(negative, 1) << "n = " << n;
        const double ratio = -r.eigenvalues(0) / lmax;
        EXPECT_LT(ratio, previous_ratio) << "n = " << n;
        previous_ratio = ratio;
      } else {
        EXPECT_EQ(negative, 0) << "n = " << n;
        EXPECT_GT(r.eigenvalues(0), 1e-12 * lmax);
      }
    }
  }
  EXPECT_LT(previous_ratio, 3e-5);  // n = 10: 2.4e-5
}

// Physical damping (4.1), (4.2): with constant ratios, the first two stationary modes φ1, φ2
// (M-orthonormal) of the current model satisfy φ_iᵀ C_p φ_i = 2 ξ_i ω_i, at every L (α_c, β_c
// follow L). With Yuh–Young's law (5.13) the ratios are re-evaluated at each L: ξ_i = c_i/(4L²ω_i).
// C_p enters C_eq additively. Tolerance: round-off of the eigen-solve (kSolverRoundOff).
// @req R-DAMP-2 R-DAMP-3 R-ASSY-7
TEST(DynamicEquations, RayleighDampingReproducesTheModalRatios) {
  for (const DampingKind kind : {DampingKind::constant_ratios, DampingKind::yuh_young}) {
    ModelSpec spec = spec_with(6, Cause::acceleration_field, 0.0, TipSupport::free);
    spec.damping = {kind, 0.01499, 0.01533};
    spec.effects.physical_damping = true;
    const BeamSystem damped{flexb::db::Model(spec)};
    ModelSpec bare_spec = spec;
    bare_spec.damping = {};
    bare_spec.effects.physical_damping = false;
    const BeamSystem bare{flexb::db::Model(bare_spec)};
    for (const double L : {0.5, 1.0, 2.0}) {
      const AxialState s{L, 0.1, 0.0};
      flexb::dyn::SystemParts p;
      const FormedTerms f = damped.assemble_parts(s, true, p);
      ASSERT_TRUE(f.damping);
      ASSERT_EQ(f.status, flexb::la::Status::success);
      const flexb::dyn::ModalResult modes = flexb::dyn::natural_frequencies(damped.model(), L);
      double xi[2] = {0.01499, 0.01533};
      if (kind == DampingKind::yuh_young) {
        xi[0] = flexb::damp::kYuhYoungC1 / (4.0 * L * L * modes.omega(0));
        xi[1] = flexb::damp::kYuhYoungC2 / (4.0 * L * L * modes.omega(1));
      }
      for (int i = 0; i < 2; ++i) {
        const flexb::la::Vector phi = modes.modes.col(i);
        const double c = phi.dot(p.C_p * phi);
        EXPECT_TRUE(near(c, 2.0 * xi[i] * modes.omega(i), flexb::testing::kSolverRoundOff))
            << "L = " << L << ", mode " << i + 1;
      }
      SystemMatrices a;
      SystemMatrices b;
      (void)damped.assemble(s, a);
      (void)bare.assemble(s, b);
      EXPECT_LE(max_abs(a.C - b.C - p.C_p), kRoundOff * max_abs(p.C_p));
      SystemMatrices au;
      flexb::dyn::SystemParts pu;
      (void)damped.assemble_unconstrained(s, au);
      (void)damped.assemble_parts(s, false, pu);
      EXPECT_LE(max_abs(pu.C_p - (f.alpha_c * pu.M + f.beta_c * pu.K)), kRoundOff * max_abs(pu.C_p));
    }
  }
}

// A failed eigen-solve behind C_p is a returned status, not an exception (dyn::FormResult): a
// damped one-element beam with a pinned tip has one free DOF, so the two modal ratios of the
// Rayleigh fit (4.2) have no second mode — numerical_failure with its reason. The same beam
// undamped is formed.
// @req R-INT-6
TEST(DynamicEquations, FailedDampingEigenSolveIsAStatus) {
  ModelSpec spec = spec_with(1, Cause::root_force, 0.0, TipSupport::pinned);
  spec.profile = flexb::kin::polynomial(1.0, 0.1, 0.0);  // L = 1 + 0.1 t
  const BeamSystem undamped{flexb::db::Model(spec)};
  spec.damping = {DampingKind::constant_ratios, 0.01, 0.02};
  spec.effects = flexb::db::implied_effects(spec);
  const BeamSystem damped{flexb::db::Model(spec)};
  ASSERT_EQ(damped.n_dofs(), 1);
  SystemMatrices out;
  EXPECT_TRUE(undamped.matrices(0.5, out).formed());
  const flexb::dyn::FormResult r = damped.matrices(0.5, out);
  EXPECT_EQ(r.status, flexb::dyn::FormStatus::numerical_failure);
  EXPECT_NE(std::string(r.reason).find("eigen-solve"), std::string::npos) << r.reason;
}

// matrices(t) is assemble() at the model's axial state at t (the SecondOrderSystem view), and
// reuses the output's storage: a second call at another t does not reallocate (same data
// pointers). Without a motion, matrices(t) is refused.
// @req R-ASSY-8 R-MODEL-5
TEST(DynamicEquations, MatricesAtTimeUseTheModelsMotion) {
  ModelSpec spec = spec_with(3, Cause::root_force, 0.005, TipSupport::free);
  spec.profile = flexb::kin::polynomial(1.0, 0.0, 0.2);  // L = 1 + 0.1 t²
  const BeamSystem sys{flexb::db::Model(spec)};
  const flexb::dyn::SecondOrderSystem& view = sys;
  EXPECT_EQ(view.n_dofs(), 6);
  SystemMatrices a;
  SystemMatrices b;
  EXPECT_TRUE(view.matrices(0.5, a).formed());
  (void)sys.assemble(AxialState{1.025, 0.1, 0.2}, b);
  EXPECT_EQ(max_abs(a.M - b.M), 0.0);
  EXPECT_EQ(max_abs(a.C - b.C), 0.0);
  EXPECT_EQ(max_abs(a.K - b.K), 0.0);
  const double* m_data = a.M.data();
  const double* k_data = a.K.data();
  EXPECT_TRUE(view.matrices(0.9, a).formed());
  EXPECT_EQ(a.M.data(), m_data);
  EXPECT_EQ(a.K.data(), k_data);
  const BeamSystem frozen{flexb::db::Model(spec_with(3, Cause::root_force, 0.0, TipSupport::free))};
  EXPECT_THROW((void)frozen.matrices(0.0, a), flexb::InvalidArgument);
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)frozen.assemble(AxialState{std::nan(""), 0.0, 0.0}, a); }, "L = nan"));
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)flexb::dyn::natural_frequencies(frozen.model(), -1.0); }, "L = -1"));
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)frozen.assemble(AxialState{0.0, 0.0, 0.0}, a); }, "l = 0"));
}

// Natural frequencies are those of the stationary beam: independent of L̇ and L̈ (the frozen
// state is {L, 0, 0}); modes M-orthonormal; ω ∝ 1/L² (exact scaling of the FE model, since
// l = L/n: K ∝ L⁻³, M ∝ L in the y-DOFs with the θ-DOFs scaled by L). Tolerance: eigen-solve
// round-off.
// @req R-MODES-1
TEST(DynamicEquations, NaturalFrequenciesScaleAsInverseSquareLength) {
  const flexb::db::Model model(spec_with(5, Cause::acceleration_field, 0.0, TipSupport::free));
  const flexb::dyn::ModalResult a = flexb::dyn::natural_frequencies(model, 1.0);
  const flexb::dyn::ModalResult b = flexb::dyn::natural_frequencies(model, 3.0);
  ASSERT_EQ(a.status, flexb::la::Status::success);
  ASSERT_EQ(a.omega.size(), 10);
  for (flexb::la::Index i = 0; i < a.omega.size(); ++i) {
    EXPECT_TRUE(near(b.omega(i), a.omega(i) / 9.0, flexb::testing::kSolverRoundOff));
  }
  SystemMatrices s;
  (void)BeamSystem(model).assemble(AxialState{1.0, 0.0, 0.0}, s);
  const Matrix gram = a.modes.transpose() * s.M * a.modes;
  EXPECT_LE(max_abs(gram - flexb::la::identity(10)), flexb::testing::kSolverRoundOff);
}

// natural_frequency_values (the banded eigen-solver, no mode shapes) gives natural_frequencies'
// ω on the free and the pinned-tip beam with a tip mass. Tolerance: eigen-solve round-off.
// @req R-MODES-1
TEST(DynamicEquations, FrequencyValuesEqualTheDenseSolve) {
  for (const TipSupport tip : {TipSupport::free, TipSupport::pinned}) {
    const flexb::db::Model model(spec_with(7, Cause::root_force, 0.002, tip));
    const flexb::dyn::ModalResult dense = flexb::dyn::natural_frequencies(model, 0.8);
    const flexb::dyn::ModalResult values = flexb::dyn::natural_frequency_values(model, 0.8);
    ASSERT_EQ(values.status, flexb::la::Status::success);
    ASSERT_EQ(values.omega.size(), dense.omega.size());
    EXPECT_EQ(values.modes.size(), 0);
    for (flexb::la::Index i = 0; i < dense.omega.size(); ++i) {
      EXPECT_TRUE(near(values.omega(i), dense.omega(i), flexb::testing::kSolverRoundOff)) << i;
    }
  }
}

// The band the stepper relies on (dyn::SecondOrderSystem::bandwidth): each planar element
// couples the 4 consecutive DOFs of its two nodes, so the half-bandwidth is 3 with the root
// clamped (DOFs renumbered over the free ones) and with a pinned tip; every entry of M, C, K
// farther from the diagonal is exactly zero at a moving, accelerating, damped instant.
// @req R-ASSY-8 NFR-INT-4
TEST(DynamicEquations, SystemMatricesAreZeroOutsideTheBand) {
  for (const TipSupport tip : {TipSupport::free, TipSupport::pinned}) {
    ModelSpec spec = spec_with(6, Cause::root_force, 0.002, tip);
    spec.damping.kind = DampingKind::constant_ratios;
    spec.damping.xi1 = 0.02;
    spec.damping.xi2 = 0.03;
    spec.effects = flexb::db::implied_effects(spec);
    const BeamSystem sys{flexb::db::Model(spec)};
    EXPECT_EQ(sys.bandwidth(), 3);
    SystemMatrices s;
    (void)sys.assemble(AxialState{0.8, 0.3, -0.7}, s);
    for (flexb::la::Index j = 0; j < s.M.cols(); ++j) {
      for (flexb::la::Index i = 0; i < s.M.rows(); ++i) {
        if (std::abs(i - j) > 3) {
          EXPECT_EQ(s.M(i, j), 0.0);
          EXPECT_EQ(s.C(i, j), 0.0);
          EXPECT_EQ(s.K(i, j), 0.0);
        }
      }
    }
    EXPECT_GT(std::abs(s.K(0, 3)) + std::abs(s.K(3, 0)), 0.0);  // the band is not narrower
  }
}

// A forming into matrices an earlier forming of the same system left clears their band only
// (SystemMatrices::band, NFR-INT-4): the result must be bit for bit a forming into fresh
// matrices, at another instant (moving, accelerating, damped), and a caller's −1 (it wrote
// outside the band) must clear everything again. 12 elements: 24 free DOFs, so the band
// (7 entries of each column) is under half of a column and the band-only clear is taken.
// Exact equality: the same operations on the same numbers.
// @req NFR-INT-4 R-ASSY-8
TEST(DynamicEquations, ReformingClearsTheBandAndEqualsAFreshForming) {
  ModelSpec spec = spec_with(12, Cause::root_force, 0.002, TipSupport::free);
  spec.damping.kind = DampingKind::constant_ratios;
  spec.damping.xi1 = 0.02;
  spec.damping.xi2 = 0.03;
  spec.effects = flexb::db::implied_effects(spec);
  const BeamSystem sys{flexb::db::Model(spec)};
  const AxialState later{0.9, -0.4, 1.3};
  SystemMatrices fresh;
  (void)sys.assemble(later, fresh);
  EXPECT_EQ(fresh.band, 3);
  const auto equal_to_fresh = [&fresh](const SystemMatrices& s) {
    return s.M == fresh.M && s.C == fresh.C && s.K == fresh.K && s.F == fresh.F;
  };
  SystemMatrices reused;
  (void)sys.assemble(AxialState{0.8, 0.3, -0.7}, reused);
  (void)sys.assemble(later, reused);
  EXPECT_TRUE(equal_to_fresh(reused));
  reused.K(0, 20) = 7.0;  // written outside the band by a caller, who says so
  reused.M(23, 1) = -3.0;
  reused.band = -1;
  (void)sys.assemble(later, reused);
  EXPECT_TRUE(equal_to_fresh(reused));
  EXPECT_EQ(reused.band, 3);
}

namespace {
/// A system without a banded form (the default of SecondOrderSystem): one DOF, M = K = 1.
class DenseOnlySystem final : public flexb::dyn::SecondOrderSystem {
public:
  [[nodiscard]] flexb::la::Index n_dofs() const override { return 1; }
  [[nodiscard]] flexb::dyn::FormResult matrices(double /*t*/, SystemMatrices& out) const override {
    out.M = flexb::la::identity(1);
    out.C = flexb::la::zeros(1, 1);
    out.K = flexb::la::identity(1);
    out.F = flexb::la::zeros(1);
    return {};
  }
};
}  // namespace

// banded_matrices(t) (band storage, NFR-INT-4) against matrices(t): the same element sums in
// the same order, so every entry is equal bit for bit (EXPECT_EQ, no tolerance) and the band
// holds every non-zero — on a 10-element beam that moves, accelerates (k2), carries a tip mass
// and Rayleigh damping, with a free and a pinned tip (a constrained DOF inside the numbering).
// A second forming at another t reuses the storage (same data pointer) and equals a fresh one.
// A system without the banded form refuses the call (InvalidArgument).
// @req R-ASSY-1 NFR-INT-4
TEST(DynamicEquations, BandedMatricesEqualTheDenseOnesBitForBit) {
  for (const TipSupport tip : {TipSupport::free, TipSupport::pinned}) {
    ModelSpec spec = spec_with(10, Cause::root_force, 0.003, tip);
    spec.profile = flexb::kin::polynomial(1.0, 0.3, -0.4);
    spec.damping = {DampingKind::constant_ratios, 0.02, 0.03};
    spec.effects = flexb::db::implied_effects(spec);
    const BeamSystem sys{flexb::db::Model(spec)};
    ASSERT_TRUE(sys.forms_banded());
    flexb::dyn::BandedSystemMatrices banded;
    SystemMatrices dense;
    for (const double t : {0.2, 0.7}) {
      ASSERT_TRUE(sys.banded_matrices(t, banded).formed());
      ASSERT_TRUE(sys.matrices(t, dense).formed());
      EXPECT_EQ(banded.M.bandwidth(), sys.bandwidth());
      EXPECT_TRUE(banded.M.to_dense() == dense.M) << "t = " << t;
      EXPECT_TRUE(banded.C.to_dense() == dense.C) << "t = " << t;
      EXPECT_TRUE(banded.K.to_dense() == dense.K) << "t = " << t;
      EXPECT_TRUE(banded.F == dense.F) << "t = " << t;
    }
    const double* m_data = banded.M.data();
    ASSERT_TRUE(sys.banded_matrices(0.2, banded).formed());
    EXPECT_EQ(banded.M.data(), m_data);
    ASSERT_TRUE(sys.matrices(0.2, dense).formed());
    EXPECT_TRUE(banded.K.to_dense() == dense.K);
  }
  const DenseOnlySystem dense_only;
  EXPECT_FALSE(dense_only.forms_banded());
  flexb::dyn::BandedSystemMatrices out;
  EXPECT_TRUE(flexb::testing::throws_with<flexb::InvalidArgument>(
      [&] { (void)dense_only.banded_matrices(0.0, out); }, "forms_banded"));
}
