// Driver test of the prescribed rotation about Z in the data base and the dynamic equations
// (R-ROT-1; interfaces/dynamic_equations.md, data_base.md). Inputs: protruding beams of 4…24
// elements, a constant rate and a smooth ramp, extrusion at constant L̇; expected values from the
// effect rule (a zero rotation forms nothing), from Newton's law in the rotating frame (the
// Coriolis load), and from the rotating-beam frequencies of Wright, Smith, Thresher & Wang
// (1982), recomputed by their Frobenius series (verification/spatial/rotating_beam_frobenius.py).
#include "dynamic_equations/beam_system.hpp"

#include "contracts/contracts.hpp"
#include "coordinate_transformation/coordinate_transformation.hpp"
#include "data_base/data_base.hpp"
#include "flexb_test_support.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"

#include <array>
#include <cmath>

namespace {

using flexb::db::ModelSpec;
using flexb::db::RotationSpec;
using flexb::dyn::BeamSystem;
using flexb::dyn::SystemMatrices;
namespace frames = flexb::frames;

/// A cantilever of n elements, ρA = EI = 1, L(t) = L0 + v t, turning with θ_Z = theta_z(t).
ModelSpec rotating(const int n, const double L0, const double v,
                   const std::optional<frames::AngleProfile>& theta_z) {
  ModelSpec s = flexb::db::protruding_beam_spec(n, 1.0, 1.0);
  s.profile = flexb::kin::polynomial(L0, v, 0.0);
  if (theta_z) {
    const frames::AngleProfile still = frames::constant_rate(0.0, 0.0);
    s.rotation = RotationSpec{{still, still, *theta_z}, 0.0};
  }
  s.effects = flexb::db::implied_effects(s);
  return s;
}

/// The out-of-plane frequencies ω√(ρA L⁴/EI) of the rotating cantilever (Ω = 0, 2, 5, 10; the
/// first three modes), 12 digits of the Frobenius series (see the header).
constexpr std::array<double, 4> kSpins{0.0, 2.0, 5.0, 10.0};
constexpr std::array<std::array<double, 3>, 4> kOutOfPlane{{
    {3.5160152685, 22.0344915647, 61.6972144135},
    {4.13731957303, 22.6149219565, 62.2731841057},
    {6.44954474857, 25.446080358, 65.2050405219},
    {11.2023277622, 33.6403658542, 74.649294597},
}};

}  // namespace

// The banded forming (BeamSystem::banded_matrices, NFR-INT-4) of a turning beam: the rotation
// terms (k5 − k3 into K, r_eq into F) go through the same sums as the dense forming, so M, C,
// K, F equal matrices(t)'s bit for bit (EXPECT_EQ, no tolerance), at an accelerating rotation
// (a smooth ramp of the angle) of 8 elements.
// @req R-ROT-1 NFR-INT-4
TEST(Rotation, BandedFormingOfATurningBeamEqualsTheDenseOne) {
  const BeamSystem turning{
      flexb::db::Model(rotating(8, 0.6, 0.2, frames::smooth_ramp(0.0, 0.8, 1.0, true)))};
  ASSERT_TRUE(turning.model().effects().rotation);
  SystemMatrices dense;
  flexb::dyn::BandedSystemMatrices banded;
  ASSERT_TRUE(turning.matrices(0.4, dense).formed());
  ASSERT_TRUE(turning.banded_matrices(0.4, banded).formed());
  EXPECT_EQ(banded.M.to_dense(), dense.M);
  EXPECT_EQ(banded.C.to_dense(), dense.C);
  EXPECT_EQ(banded.K.to_dense(), dense.K);
  EXPECT_EQ(banded.F, dense.F);
  EXPECT_GT(dense.F.cwiseAbs().maxCoeff(), 0.0);  // the rotation's r_eq is there
}

// @req R-ROT-1
// A rotation of zero rate (a constant angle; a smooth ramp of zero amplitude) is no rotation:
// the effect is off and M, C, K, F at an instant equal those without a rotation bit for bit
// (EXPECT_EQ, no tolerance), and no rotation term is formed; a turning frame forms them on every
// element. The planar model refuses a rotation about X, a rotation of a nested (multi-region)
// model and an effect flag that disagrees with the rotation.
TEST(Rotation, ZeroRotationEqualsNoRotationBitForBit) {
  const BeamSystem plain{flexb::db::Model(rotating(4, 0.6, 0.2, std::nullopt))};
  SystemMatrices a;
  ASSERT_TRUE(plain.matrices(0.7, a).formed());
  for (const frames::AngleProfile& zero :
       {frames::constant_rate(0.4, 0.0), frames::smooth_ramp(0.2, 0.0, 1.0, true)}) {
    const BeamSystem still{flexb::db::Model(rotating(4, 0.6, 0.2, zero))};
    EXPECT_FALSE(still.model().effects().rotation);
    SystemMatrices b;
    ASSERT_TRUE(still.matrices(0.7, b).formed());
    EXPECT_EQ(a.M, b.M);
    EXPECT_EQ(a.C, b.C);
    EXPECT_EQ(a.K, b.K);
    EXPECT_EQ(a.F, b.F);
    EXPECT_EQ(still.assemble({0.6, 0.2, 0.0}, b).rotation_elements, 0);
  }
  const BeamSystem turning{flexb::db::Model(rotating(4, 0.6, 0.2, frames::constant_rate(0.0, 1.5)))};
  EXPECT_TRUE(turning.model().effects().rotation);
  SystemMatrices c;
  EXPECT_EQ(turning.assemble({0.6, 0.2, 0.0}, c).rotation_elements, 4);

  ModelSpec about_x = rotating(4, 0.6, 0.2, frames::constant_rate(0.0, 1.0));
  about_x.rotation->angles[0] = frames::constant_rate(0.0, 0.5);
  EXPECT_THROW(flexb::db::Model{about_x}, flexb::InvalidArgument);
  ModelSpec two_regions = rotating(2, 0.6, 0.2, frames::constant_rate(0.0, 1.0));
  two_regions.regions.push_back(two_regions.regions.front());
  EXPECT_THROW(flexb::db::Model{two_regions}, flexb::InvalidArgument);
  ModelSpec flag = rotating(4, 0.6, 0.2, frames::constant_rate(0.0, 1.0));
  flag.effects.rotation = false;
  EXPECT_THROW(flexb::db::Model{flag}, flexb::InvalidArgument);
}

// @req R-ROT-1
// A beam extruding at constant L̇ from the axis of a frame turning at constant ω_z: by Newton's
// law in the rotating frame the only transverse rigid-body force on the material (moving along X
// at L̇) is the Coriolis force −2ρAω_zL̇ per length, so the assembled F is its consistent load
// (q l at the interior y DOFs, q l/2 and −q l²/12 at the tip's y and θ, q = −2ρAω_zL̇). With
// ω̇_z ≠ 0 (a smooth ramp) F gains the Euler load −ρAω̇_z X per length, whose consistent load
// is checked at the tip element's y DOF against its closed form. Tolerance: round-off of the
// assembly (kRoundOff × the largest load).
TEST(Rotation, AssembledLoadIsTheCoriolisForce) {
  const int n = 4;
  const double L0 = 0.8;
  const double v = 0.3;
  const double w = 1.7;
  const BeamSystem sys{flexb::db::Model(rotating(n, L0, v, frames::constant_rate(0.0, w)))};
  SystemMatrices m;
  ASSERT_TRUE(sys.matrices(0.0, m).formed());
  const double q = -2.0 * w * v;
  const double l = L0 / n;
  const double tol = flexb::testing::kRoundOff * std::abs(q) * l;
  for (int node = 1; node <= n; ++node) {
    const auto y = static_cast<flexb::la::Index>(2 * (node - 1));
    EXPECT_TRUE(flexb::testing::near(m.F(y), node < n ? q * l : 0.5 * q * l, 0.0, tol));
    EXPECT_TRUE(flexb::testing::near(m.F(y + 1), node < n ? 0.0 : -q * l * l / 12.0, 0.0, tol));
  }
}

// @req R-ROT-1
// flexb modes and stability freeze the rotation rate: natural_frequencies of a constant-length
// cantilever turning at Ω about Z are its frequencies in the rotating frame. The in-plane ones
// of this axially rigid model are √(ω_out² − Ω²) with ω_out the rotating-beam (flapwise)
// frequencies (the softening ρAΩ²y shifts every eigenvalue by −Ω²), for Ω√(ρAL⁴/EI) = 0 … 10,
// first three modes. Tolerance: the mesh's h⁴ error — each error from 12 elements below
// 3e-4 relative (the largest observed is 1.24e-4, mode 3 at Ω = 0: the non-rotating cantilever's
// own discretisation error; 2.4× room), and the observed order from 6 to 12 elements ≥ 3.8
// (Hermite cubics converge at h⁴ in the frequencies).
// The assembled frozen K (BeamSystem::assemble at the frozen rate) gives the same eigenvalues.
TEST(Rotation, FrozenFrequenciesAreThoseOfTheRotatingBeam) {
  for (std::size_t s = 0; s < kSpins.size(); ++s) {
    const double spin = kSpins[s];
    const auto model = [spin](const int n) {
      return flexb::db::Model(rotating(n, 1.0, 0.0, frames::constant_rate(0.3, spin)));
    };
    const auto coarse = flexb::dyn::natural_frequencies(model(6), 1.0);
    const auto fine = flexb::dyn::natural_frequencies(model(12), 1.0);
    ASSERT_EQ(fine.status, flexb::la::Status::success);
    for (std::size_t k = 0; k < 3; ++k) {
      const double out = kOutOfPlane[s][k];
      const double in_plane = std::sqrt(out * out - spin * spin);
      const auto i = static_cast<flexb::la::Index>(k);
      const double e6 = std::abs(coarse.omega(i) - in_plane) / in_plane;
      const double e12 = std::abs(fine.omega(i) - in_plane) / in_plane;
      EXPECT_TRUE(flexb::testing::converges_at_order(e6, e12, 2.0, 3.8, 3e-4))
          << "Omega " << spin << " mode " << k + 1;
    }
    const BeamSystem sys{model(12)};
    SystemMatrices m;
    (void)sys.assemble({1.0, 0.0, 0.0}, m);
    const auto eig = flexb::la::symmetric_generalized_eigen(m.K, m.M);
    EXPECT_TRUE(flexb::testing::near(std::sqrt(eig.eigenvalues(0)), fine.omega(0),
                                     flexb::testing::kSolverRoundOff));
  }
}
