// Driver test of the frozen modes and the frozen family of the spatial beam
// (stability_analysis/frozen_modes.hpp, R-SPAT-4, R-SPAT-5).
// Inputs: a beam of 4 elements at L = 0.6 m with a tip mass, EI_z ≠ EI_y (Yuh & Young's ρA and
// EI as EI_z, a third of it as EI_y), without rotation, spinning about Z and about its axis X.
// Expected values: the planar model of each plane (natural_frequencies, fixed_length_family:
// the decoupled limit of the spatial element, R-SPATEL-1, R-SPATSYS-1) and, for a spin Ω about
// the beam's own axis with EI_y = EI_z, the rotor in a rotating frame: every planar mode ω_i
// splits into |ω_i ± Ω| (Coriolis 2Ω M, centrifugal softening Ω² M, both with the beam's own
// consistent mass).
#include "stability_analysis/frozen_modes.hpp"

#include "contracts/contracts.hpp"
#include "coordinate_transformation/coordinate_transformation.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/spatial_system.hpp"
#include "flexb_test_support.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "stability_analysis/families.hpp"
#include "stability_analysis/stability_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using flexb::db::ModelSpec;
using flexb::dyn::SpatialBeamSystem;
using flexb::stab::ModePlane;
using flexb::testing::near;

constexpr double kRhoA = 0.018389;
constexpr double kEIz = 0.098288;
constexpr double kEIy = kEIz / 3.0;
constexpr double kL = 0.6;

ModelSpec frozen_beam_spec(const double EI) {
  ModelSpec s = flexb::db::protruding_beam_spec(4, kRhoA, EI);
  s.tip_mass = 0.002;
  s.profile = flexb::kin::polynomial(kL, 0.0, 0.0);
  s.effects = flexb::db::implied_effects(s);
  return s;
}

/// The frozen modes of the spatial beam (EI_z, EI_y) in the frame motion mo at L.
flexb::stab::FrozenModes spatial_modes(const double EI_y, const flexb::elem::RigidBodyMotion& mo) {
  const SpatialBeamSystem system(flexb::db::Model(frozen_beam_spec(kEIz)), {EI_y});
  flexb::dyn::SystemMatrices m;
  EXPECT_TRUE(system.assemble(flexb::db::AxialState{kL, 0.0, 0.0}, mo, m).formed());
  return flexb::stab::frozen_modes(m, flexb::stab::plane_dofs(system));
}

/// The frequencies of one plane's modes, ascending.
std::vector<double> of_plane(const flexb::stab::FrozenModes& f, const ModePlane p) {
  std::vector<double> w;
  for (const flexb::stab::FrozenMode& m : f.modes) {
    if (m.plane == p) {
      w.push_back(m.omega);
    }
  }
  return w;
}

flexb::la::Vector planar_omega(const double EI) {
  const flexb::dyn::ModalResult r =
      flexb::dyn::natural_frequencies(flexb::db::Model(frozen_beam_spec(EI)), kL);
  EXPECT_EQ(r.status, flexb::la::Status::success);
  return r.omega;
}

}  // namespace

// @req R-SPAT-4
// Without rotation the spatial beam's frozen modes are the union of the two planar models'
// (EI_z in y, EI_y in z): 8 modes per plane labelled by their plane, no real eigenvalue, the
// list ascending. Tolerance 1e-9 relative: the first-order eigen-solve of D (5.4) (balanced)
// against the symmetric K φ = ω² M φ of the same matrices; |λ| carries the error ε‖D‖/ω, about
// ε ω_max²/ω_1² relative for ω_1 (ω_8/ω_1 ≈ 300 here: 2e-11), with room.
TEST(SpatialFrozenModes, WithoutRotationAreBothPlanarModels) {
  const flexb::stab::FrozenModes f = spatial_modes(kEIy, {});
  ASSERT_EQ(f.status, flexb::la::Status::success);
  EXPECT_TRUE(f.decoupled);
  EXPECT_TRUE(f.real_eigenvalues.empty());
  ASSERT_EQ(f.modes.size(), 16U);
  EXPECT_TRUE(std::ranges::is_sorted(f.modes, {}, &flexb::stab::FrozenMode::omega));
  for (const auto& [plane, EI] : {std::pair{ModePlane::y, kEIz}, std::pair{ModePlane::z, kEIy}}) {
    const std::vector<double> w = of_plane(f, plane);
    const flexb::la::Vector planar = planar_omega(EI);
    ASSERT_EQ(static_cast<flexb::la::Index>(w.size()), planar.size());
    for (std::size_t i = 0; i < w.size(); ++i) {
      EXPECT_TRUE(near(w[i], planar(static_cast<flexb::la::Index>(i)), 1e-9))
          << flexb::stab::to_string(plane) << " mode " << i + 1;
    }
  }
  for (const flexb::stab::FrozenMode& m : f.modes) {
    EXPECT_LT(std::abs(m.xi), 1e-9) << "undamped: Re λ at round-off";
  }
}

// @req R-SPAT-4
// A spin about Z keeps the planes apart (the modes carry y and z), one about the beam's axis X
// couples them: with EI_y = EI_z each planar mode ω_i becomes the pair |ω_i ± Ω| of the
// rotating frame, labelled coupled. Ω = 5 rad/s is below ω_1 (about 13 rad/s). Tolerance 1e-8
// relative: the eigen-solve's 1e-9 (above) on a gyroscopic D.
TEST(SpatialFrozenModes, SpinAboutTheAxisSplitsEachModeByTheRate) {
  flexb::elem::RigidBodyMotion about_z;
  about_z.omega = {0.0, 0.0, 5.0};
  const flexb::stab::FrozenModes z = spatial_modes(kEIy, about_z);
  EXPECT_TRUE(z.decoupled);
  EXPECT_EQ(of_plane(z, ModePlane::y).size(), 8U);
  constexpr double kSpin = 5.0;
  flexb::elem::RigidBodyMotion about_x;
  about_x.omega = {kSpin, 0.0, 0.0};
  const flexb::stab::FrozenModes f = spatial_modes(kEIz, about_x);
  ASSERT_EQ(f.status, flexb::la::Status::success);
  EXPECT_FALSE(f.decoupled);
  ASSERT_EQ(f.modes.size(), 16U);
  const flexb::la::Vector planar = planar_omega(kEIz);
  ASSERT_GT(planar(0), kSpin);
  std::vector<double> expected;
  for (const double w : planar) {
    expected.push_back(w - kSpin);
    expected.push_back(w + kSpin);
  }
  std::ranges::sort(expected);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(f.modes[i].plane, ModePlane::coupled);
    EXPECT_TRUE(near(f.modes[i].omega, expected[i], 1e-8)) << "mode " << i + 1;
  }
}

// @req R-SPAT-5
// The spatial option (a) family without rotation, each plane swept apart, has the planar
// critical values: the y plane those of the planar model with EI_z, the z plane those of the
// planar model with EI_y, its U (of EI_z) scaled by √(EI_y/EI_z) (the same L̇). U up to 4 with
// steps of 0.1; both families root-find to 1e-10 relative, compared to 1e-8 (the two root
// finders stop at different points within their tolerance; the matrices agree to round-off).
TEST(SpatialFrozenFamily, WithoutRotationHasThePlanarCriticalValues) {
  const SpatialBeamSystem system(flexb::db::Model(frozen_beam_spec(kEIz)), {kEIy});
  const flexb::stab::FrozenFamily family = flexb::stab::spatial_fixed_length_family(
      system, kL, flexb::stab::Direction::extrusion, 0.0, {}, kRhoA, kEIz);
  const flexb::stab::PlaneDofs planes = flexb::stab::plane_dofs(system);
  flexb::stab::SweepOptions o;
  o.U_end = 4.0;
  o.step = 0.1;
  o.tolerance = 1e-10;
  const double scale = std::sqrt(kEIy / kEIz);
  for (const auto& [dofs, EI] : {std::pair{planes.y, kEIz}, std::pair{planes.z, kEIy}}) {
    const double U_scale = EI == kEIz ? 1.0 : scale;
    const flexb::stab::StabilityResult s =
        flexb::stab::analyse(flexb::stab::restricted_family(family, dofs), o);
    flexb::stab::SweepOptions op = o;
    op.U_end = o.U_end / U_scale;
    const flexb::dyn::BeamSystem planar{flexb::db::Model(frozen_beam_spec(EI))};
    const flexb::stab::StabilityResult p = flexb::stab::analyse(
        flexb::stab::fixed_length_family(planar, kL, flexb::stab::Direction::extrusion, 0.0,
                                         kRhoA, EI),
        op);
    ASSERT_EQ(s.status, flexb::la::Status::success) << s.message;
    ASSERT_EQ(p.status, flexb::la::Status::success) << p.message;
    ASSERT_FALSE(p.critical.empty()) << "the check needs a critical value below U = 4";
    ASSERT_EQ(s.critical.size(), p.critical.size());
    for (std::size_t i = 0; i < p.critical.size(); ++i) {
      EXPECT_EQ(s.critical[i].name, p.critical[i].name);
      EXPECT_EQ(s.critical[i].type, p.critical[i].type);
      EXPECT_TRUE(near(s.critical[i].U, p.critical[i].U * U_scale, 1e-8)) << s.critical[i].name;
    }
  }
}

// @req R-SPAT-5
// Pre-conditions: a DOF outside the system, an empty restriction and a family's L or scales
// out of range are refused with InvalidArgument.
TEST(SpatialFrozenFamily, BadArgumentsAreRefused) {
  const SpatialBeamSystem system(flexb::db::Model(frozen_beam_spec(kEIz)), {kEIy});
  flexb::dyn::SystemMatrices m;
  EXPECT_TRUE(
      system.assemble(flexb::db::AxialState{kL, 0.0, 0.0}, flexb::elem::RigidBodyMotion{}, m).formed());
  EXPECT_THROW((void)flexb::stab::restrict_to(m, {0, 99}), flexb::InvalidArgument);
  EXPECT_THROW((void)flexb::stab::planes_decouple(m, {{-1}, {0}}), flexb::InvalidArgument);
  EXPECT_THROW((void)flexb::stab::restricted_family({}, {}), flexb::InvalidArgument);
  EXPECT_THROW((void)flexb::stab::spatial_fixed_length_family(
                   system, 0.0, flexb::stab::Direction::extrusion, 0.0, {}, kRhoA, kEIz),
               flexb::InvalidArgument);
  EXPECT_THROW((void)flexb::stab::spatial_fixed_length_family(
                   system, kL, flexb::stab::Direction::retraction, 0.0, {}, kRhoA, 0.0),
               flexb::InvalidArgument);
}
