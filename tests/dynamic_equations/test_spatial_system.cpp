// Driver test of the spatial beam's assembly (R-SPAT-3, system level; spatial_system.hpp).
// Inputs: a beam of 3 elements extruding with L̈ ≠ 0 (root force) and a tip mass, with and without
// a rotation about Z; expected values from the planar model (the decoupled limit: identities of
// the assembly, to round-off) and the structure of the equations (y and z decouple when the frame
// turns about Z alone).
#include "dynamic_equations/spatial_system.hpp"

#include "contracts/contracts.hpp"
#include "coordinate_transformation/coordinate_transformation.hpp"
#include "data_base/data_base.hpp"
#include "data_base/nested.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "flexb_test_support.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "time_integration/time_integration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

namespace {

using flexb::db::ModelSpec;
using flexb::dyn::SpatialBeamSystem;
using flexb::dyn::SystemMatrices;
using flexb::la::Index;
using flexb::la::Matrix;
using flexb::la::Vector;
namespace frames = flexb::frames;

constexpr double kRhoA = 0.0183;
constexpr double kEI = 0.098;

/// 3 elements, L = 0.6 + 0.2 t + 0.15 t², root force, tip mass, turning with theta_z if given.
ModelSpec beam(const double EI, const std::optional<frames::AngleProfile>& theta_z) {
  ModelSpec s = flexb::db::protruding_beam_spec(3, kRhoA, EI);
  s.cause = flexb::db::Cause::root_force;
  s.tip_mass = 0.002;
  s.profile = flexb::kin::polynomial(0.6, 0.2, 0.3);
  if (theta_z) {
    const frames::AngleProfile still = frames::constant_rate(0.0, 0.0);
    s.rotation = flexb::db::RotationSpec{{still, still, *theta_z}, 0.0};
  }
  s.effects = flexb::db::implied_effects(s);
  return s;
}

/// The free spatial DOFs of plane p (0: y, Θ; 1: z, Φ) in the order of the planar free DOFs.
std::vector<Index> plane(const SpatialBeamSystem& s, const int p) {
  std::vector<Index> out;
  for (int node = 0; node < s.model().n_nodes(); ++node) {
    for (const int c : {p, p + 2}) {
      const Index k = s.free_dof(SpatialBeamSystem::node_dof(node, c));
      if (k >= 0) {
        out.push_back(k);
      }
    }
  }
  return out;
}

Matrix sub(const Matrix& a, const std::vector<Index>& r, const std::vector<Index>& c,
           const double slope_sign = 1.0) {
  Matrix b = flexb::la::zeros(static_cast<Index>(r.size()), static_cast<Index>(c.size()));
  for (std::size_t i = 0; i < r.size(); ++i) {
    for (std::size_t j = 0; j < c.size(); ++j) {
      const double si = i % 2 == 1 ? slope_sign : 1.0;  // (6.3): Φ = −z_x
      const double sj = j % 2 == 1 ? slope_sign : 1.0;
      b(static_cast<Index>(i), static_cast<Index>(j)) = si * sj * a(r[i], c[j]);
    }
  }
  return b;
}

::testing::AssertionResult same(const Matrix& a, const Matrix& b) {
  const double scale = std::max(1.0, flexb::la::max_abs(b));
  return flexb::testing::near(flexb::la::max_abs(a - b), 0.0, 0.0,
                              flexb::testing::kRoundOff * scale);
}

/// The states Y of a constant-step Newmark run of sys from (y0, 0) over [0, t_end].
std::vector<Vector> run_history(const flexb::dyn::SecondOrderSystem& sys, const Vector& y0,
                                const double t_end, const double dt) {
  flexb::integ::Options o;
  o.t_end = t_end;
  o.dt = dt;
  std::vector<Vector> h;
  EXPECT_EQ(flexb::integ::integrate(sys, y0, flexb::la::zeros(sys.n_dofs()), o,
                                    [&](const flexb::integ::Sample& x) { h.push_back(x.state.y); })
                .status,
            flexb::integ::Status::completed);
  return h;
}

/// The spatial history hs equals the planar hp in the y plane (absolute tolerance tol, m) and
/// is exactly 0 in the z plane, sample by sample.
void expect_in_plane(const SpatialBeamSystem& s, const std::vector<Vector>& hs,
                     const std::vector<Vector>& hp, const double tol) {
  ASSERT_EQ(hp.size(), hs.size());
  const std::vector<Index> y = plane(s, 0);
  const std::vector<Index> z = plane(s, 1);
  for (std::size_t k = 0; k < hp.size(); ++k) {
    ASSERT_EQ(static_cast<Index>(y.size()), hp[k].size());
    for (std::size_t i = 0; i < y.size(); ++i) {
      EXPECT_TRUE(flexb::testing::near(hs[k](y[i]), hp[k](static_cast<Index>(i)), 0.0, tol));
      EXPECT_EQ(hs[k](z[i]), 0.0);
    }
  }
}

}  // namespace

// @req R-SPATSYS-1
// Without rotation the spatial model's y plane equals the planar model (EI_z = EI) and its z plane
// the planar model with EI_y in the sign convention of (6.3), for M, C_eq, K_eq at an instant of
// extrusion with L̈ ≠ 0 and a tip mass; the y–z blocks and R_eq are exactly zero. With a rotation
// about Z the y plane equals the rotating planar model (K_eq with k5 − k3, F = R_eq), and y and z
// still decouple exactly (no ω_x, ω_y: c3, k6, k7, k8 vanish); the z plane has the stiffening k5
// but not the softening k3 (flapwise). Tolerance: round-off (two exact quadratures of the same
// polynomials).
TEST(SpatialSystem, DecouplesAndEqualsThePlanarModel) {
  for (const bool turning : {false, true}) {
    const std::optional<frames::AngleProfile> rot =
        turning ? std::optional(frames::smooth_ramp(0.0, 1.57, 1.2, false)) : std::nullopt;
    const SpatialBeamSystem s{flexb::db::Model(beam(kEI, rot)), {0.3 * kEI}};
    const flexb::dyn::BeamSystem py{flexb::db::Model(beam(kEI, rot))};
    const flexb::dyn::BeamSystem pz{flexb::db::Model(beam(0.3 * kEI, std::nullopt))};
    EXPECT_EQ(s.n_dofs(), 2 * py.n_dofs());
    SystemMatrices ms;
    SystemMatrices my;
    SystemMatrices mz;
    const double t = 0.4;
    ASSERT_TRUE(s.matrices(t, ms).formed());
    ASSERT_TRUE(py.matrices(t, my).formed());
    ASSERT_TRUE(pz.matrices(t, mz).formed());
    const std::vector<Index> y = plane(s, 0);
    const std::vector<Index> z = plane(s, 1);
    EXPECT_TRUE(same(sub(ms.M, y, y), my.M));
    EXPECT_TRUE(same(sub(ms.C, y, y), my.C));
    EXPECT_TRUE(same(sub(ms.K, y, y), my.K));
    EXPECT_TRUE(same(sub(ms.M, z, z, -1.0), mz.M));
    EXPECT_TRUE(same(sub(ms.C, z, z, -1.0), mz.C));
    for (const Matrix* a : {&ms.M, &ms.C, &ms.K}) {
      EXPECT_EQ(flexb::la::max_abs(sub(*a, y, z)), 0.0);
      EXPECT_EQ(flexb::la::max_abs(sub(*a, z, y)), 0.0);
    }
    Vector Fy = flexb::la::zeros(static_cast<Index>(y.size()));
    double Fz = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      Fy(static_cast<Index>(i)) = ms.F(y[i]);
      Fz = std::max(Fz, std::abs(ms.F(z[i])));
    }
    EXPECT_TRUE(flexb::testing::near(flexb::la::max_abs(Fy - my.F), 0.0, 0.0,
                                     flexb::testing::kRoundOff *
                                         std::max(1.0, flexb::la::max_abs(my.F))));
    EXPECT_EQ(Fz, 0.0);
    if (!turning) {
      EXPECT_TRUE(same(sub(ms.K, z, z, -1.0), mz.K));
      EXPECT_EQ(flexb::la::max_abs(ms.F), 0.0);
    }
  }
  EXPECT_THROW((SpatialBeamSystem{flexb::db::Model(beam(kEI, std::nullopt)), {}}),
               flexb::InvalidArgument);
  EXPECT_THROW((SpatialBeamSystem{flexb::db::Model(beam(kEI, std::nullopt)), {-1.0}}),
               flexb::InvalidArgument);
}

// @req R-SPATSYS-1
// Integrated with a constant step from a deflection in y only, the spatial model turning about Z
// gives the planar model's history in y to round-off (relative 1e-10 of the largest |y|: the same
// arithmetic on a system twice the size, with LU pivoting in another order) and z stays exactly 0.
TEST(SpatialSystem, InPlaneMotionEqualsThePlanarRun) {
  const std::optional<frames::AngleProfile> rot = frames::smooth_ramp(0.0, 1.57, 1.2, false);
  const SpatialBeamSystem s{flexb::db::Model(beam(kEI, rot)), {0.3 * kEI}};
  const flexb::dyn::BeamSystem p{flexb::db::Model(beam(kEI, rot))};
  Vector yp = flexb::la::zeros(p.n_dofs());
  yp(p.n_dofs() - 2) = 0.01;  // the tip's y
  Vector ys = flexb::la::zeros(s.n_dofs());
  const std::vector<Index> y = plane(s, 0);
  for (std::size_t i = 0; i < y.size(); ++i) {
    ys(y[i]) = yp(static_cast<Index>(i));
  }
  expect_in_plane(s, run_history(s, ys, 0.05, 1e-4), run_history(p, yp, 0.05, 1e-4), 1e-12);
}

namespace {

// The nested spatial beam of Sec. 6.7.3 (Fig. 6.12, Table 6.4; regions (6.70)–(6.72), 4 elements
// each). Fig. 6.13 (the sections) is missing; the values are chosen (INFERRED), aluminium
// E = 70 GPa, ρ = 2700 kg/m³:
// - the beam: ρA = 643.6149e-6 kg/(0.1 · 0.35 m) = 0.018389 kg/m (Table 6.4's tip mass is 10 %
//   of 0.35 m of beam), a solid strip of A = 6.8107e-6 m² whose thickness along z (1.5729 mm)
//   gives the Yuh & Young strip's EI = 0.098288 N m² for bending in x–z (EI_y) and whose width
//   along y (4.3301 mm) gives EI_z = 0.74492 N m²;
// - the envelope: a rectangular tube 6 mm (y) × 3 mm (z) with 0.5 mm walls (its 5 × 2 mm bore
//   takes the strip): ρA = 0.0216 kg/m, EI_z = 2.32167 N m², EI_y = 0.711667 N m².
// Both are less stiff in bending about y (I_y < I_z), as Sec. 6.7.3 states.
constexpr double kBeamRhoA = 0.018389;
constexpr double kBeamEIz = 0.74492;
constexpr double kBeamEIy = 0.098288;
constexpr double kEnvRhoA = 0.0216;
constexpr double kEnvEIz = 2.32167;
constexpr double kEnvEIy = 0.711667;
constexpr double kTipMass = 643.6149e-6;  // kg, Table 6.4
constexpr double kTau = 2.4;              // s, Table 6.4

/// The model of Sec. 6.7.3: L(t) of (6.66) (L0 = 0.35 m, c = 0.7 m, τ = 2.4 s, held after τ),
/// driven by a root force (k2), with or without the tip mass; physical damping as in
/// Sec. 4.1.1 (Yuh & Young's length-dependent ratios (5.13)), as Sec. 6.7.3 models it.
flexb::db::Model nested_model(const bool tip_mass) {
  flexb::db::NestedSpec n;
  n.support = flexb::db::EnvelopeSupport::cantilever;
  n.beam = {kBeamRhoA, kBeamEIz};
  n.envelope = {kEnvRhoA, kEnvEIz};
  n.envelope_length = 0.3;  // L_E, Table 6.4
  ModelSpec s = flexb::db::nested_beam_spec(n);
  s.cause = flexb::db::Cause::root_force;
  s.tip_mass = tip_mass ? kTipMass : 0.0;
  s.profile = flexb::kin::smooth_ramp(0.35, 0.7, kTau, true);
  s.damping.kind = flexb::db::DampingKind::yuh_young;
  s.effects = flexb::db::implied_effects(s);
  return flexb::db::Model(s);
}

/// EI_y per region of nested_beam_spec (nested, extruding: the beam; envelope).
std::vector<double> nested_EI_y(const flexb::db::Model& m) {
  std::vector<double> out;
  for (const flexb::db::RegionSpec& r : m.regions()) {
    out.push_back(r.name == "envelope" ? kEnvEIy : kBeamEIy);
  }
  return out;
}

/// θ_X, θ_Y, θ_Z of (6.67)–(6.69): θ_X = t up to τ; θ_Y = θ_Z = the smooth ramp with Θ0 = 0,
/// d = 1.57 rad, held after τ (Table 6.4).
frames::AngleProfiles thesis_rotation() {
  return {frames::linear_then_hold(1.0, kTau), frames::smooth_ramp(0.0, 1.57, kTau, true),
          frames::smooth_ramp(0.0, 1.57, kTau, true)};
}

}  // namespace

// @req R-SPATSYS-2
// Sec. 6.7.3: "a total of thirty-two degrees of freedom, with four elements for each of the three
// regions" — 9 nodes (the envelope shares the nested part's 5), the root clamped: 4 · 8 = 32
// (the planar model has 16). Exact counts. The pre-conditions: a simply-supported envelope's
// retracting left part (neither moving with the tip nor stationary) and two rotations at once
// are refused.
TEST(SpatialSystem, NestedBeamOfSec673HasThirtyTwoDofs) {
  for (const bool tip : {false, true}) {
    const flexb::db::Model m = nested_model(tip);
    const SpatialBeamSystem s{m, nested_EI_y(m), thesis_rotation()};
    EXPECT_EQ(s.n_dofs(), 32);
    EXPECT_EQ(flexb::dyn::BeamSystem{m}.n_dofs(), 16);
  }
  flexb::db::NestedSpec ss;
  ss.support = flexb::db::EnvelopeSupport::simply_supported;
  ss.beam = {kBeamRhoA, kBeamEIz};
  ss.envelope = {kEnvRhoA, kEnvEIz};
  ss.envelope_length = 0.3;
  ss.beam_length = 1.7;
  const flexb::db::Model left(flexb::db::nested_beam_spec(ss));
  EXPECT_THROW((SpatialBeamSystem{left, std::vector<double>(left.regions().size(), kBeamEIy)}),
               flexb::InvalidArgument);
  const std::optional<frames::AngleProfile> rz = frames::smooth_ramp(0.0, 1.57, 1.2, false);
  EXPECT_THROW((SpatialBeamSystem{flexb::db::Model(beam(kEI, rz)), {kEI}, thesis_rotation()}),
               flexb::InvalidArgument);
}

// @req R-SPATSYS-2
// The envelope's material is at rest: for the nested beam (no tip mass) extruding at constant
// L̇ = 0.3 m/s at L = 0.6 m in a frame spinning at constant ω_z = 1.7 rad/s, Newton's law in the
// rotating frame leaves the Coriolis force −2ρAω_zL̇ per length on the moving beam's material
// only (the nested and the extruding parts, which move along X at L̇), so R_eq is its consistent
// load over those 8 elements (q l/2, ±q l²/12 at each element's y, Θ) and nothing from the
// envelope; z entries zero. An envelope given the moving beam's axial speed and Ẋ0 (the tip's
// rule of the moving beam) would add −2ρA_E ω_z L̇ over its 4 elements, which this rejects.
// Tolerance: round-off of the assembly (kRoundOff × the largest load).
TEST(SpatialSystem, NestedCoriolisLoadActsOnTheMovingBeamOnly) {
  const flexb::db::Model m = nested_model(false);
  const double L_dot = 0.3;
  const double wz = 1.7;
  flexb::elem::RigidBodyMotion mo;
  mo.omega = {0.0, 0.0, wz};
  const SpatialBeamSystem s{m, nested_EI_y(m)};
  const flexb::db::AxialState state{0.6, L_dot, 0.0};
  SystemMatrices out;
  ASSERT_TRUE(s.assemble(state, mo, out).formed());
  const double q = -2.0 * kBeamRhoA * wz * L_dot;
  Vector expected = flexb::la::zeros(s.n_dofs());
  const auto add = [&](const int node, const int c, const double v) {
    const Index k = s.free_dof(SpatialBeamSystem::node_dof(node, c));
    if (k >= 0) {
      expected(k) += v;
    }
  };
  for (int e = 0; e < m.n_elements(); ++e) {
    const flexb::db::Element& el = m.elements()[static_cast<std::size_t>(e)];
    if (m.regions()[static_cast<std::size_t>(el.region)].name == "envelope") {
      continue;
    }
    const double l = m.kinematics(e, state).l;
    add(el.nodes[0], 0, 0.5 * q * l);
    add(el.nodes[0], 2, q * l * l / 12.0);
    add(el.nodes[1], 0, 0.5 * q * l);
    add(el.nodes[1], 2, -q * l * l / 12.0);
  }
  const double tol = flexb::testing::kRoundOff * flexb::la::max_abs(expected);
  for (Index i = 0; i < expected.size(); ++i) {
    EXPECT_TRUE(flexb::testing::near(out.F(i), expected(i), 0.0, tol)) << "DOF " << i;
  }
}

// @req R-SPATSYS-2
// The nested beam of Sec. 6.7.3 with the tip mass and physical damping, extruding by (6.66)
// without rotation. At t = 1.2 s the y plane's M, C (with C_p) and K equal the planar nested
// model's (EI = EI_z) and the z plane's the planar model with EI_y (Φ = −z_x), to round-off of
// the largest entry (the same quadratures and eigen-solve). From the static tip-load shape with
// y_tip = 0.01 m and z_tip = 0 (in-plane motion only) the y plane equals the planar nested model
// started from its own tip-load shape, and z stays exactly 0 (the y–z blocks and R_eq's z
// entries are exactly zero without rotation). 100 constant
// steps of 1e-4 s (a short span: the test checks identity of the equations, not the physics).
// Tolerance: 1e-10 of the largest |y| — the same arithmetic on a system twice the size (LU
// pivoting in another order), round-off amplified over 100 steps.
TEST(SpatialSystem, InPlaneNestedRunEqualsThePlanarNestedModel) {
  const flexb::db::Model m = nested_model(true);
  const SpatialBeamSystem s{m, nested_EI_y(m)};
  const flexb::dyn::BeamSystem p{m};
  ModelSpec zs = m.spec();
  const std::vector<double> EI_y = nested_EI_y(m);
  for (std::size_t r = 0; r < zs.regions.size(); ++r) {
    zs.regions[r].EI = EI_y[r];
  }
  const flexb::dyn::BeamSystem pz{flexb::db::Model(zs)};
  SystemMatrices ms;
  SystemMatrices my;
  SystemMatrices mz;
  ASSERT_TRUE(s.matrices(1.2, ms).formed());
  ASSERT_TRUE(p.matrices(1.2, my).formed());
  ASSERT_TRUE(pz.matrices(1.2, mz).formed());
  const std::vector<Index> y = plane(s, 0);
  const std::vector<Index> z = plane(s, 1);
  SystemMatrices undamped;
  EXPECT_TRUE(p.assemble(m.axial_state(1.2), undamped).damping);  // C_p is formed
  EXPECT_TRUE(same(sub(ms.M, y, y), my.M));
  EXPECT_TRUE(same(sub(ms.C, y, y), my.C));
  EXPECT_TRUE(same(sub(ms.K, y, y), my.K));
  EXPECT_TRUE(same(sub(ms.M, z, z, -1.0), mz.M));
  EXPECT_TRUE(same(sub(ms.C, z, z, -1.0), mz.C));
  EXPECT_TRUE(same(sub(ms.K, z, z, -1.0), mz.K));
  const Vector yp = flexb::dyn::tip_load_shape(m, 0.35, 0.01);
  const Vector ys = s.tip_load_shape(0.35, 0.01, 0.0);
  ASSERT_EQ(yp.size(), p.n_dofs());
  ASSERT_EQ(ys.size(), s.n_dofs());
  const std::vector<Vector> hs = run_history(s, ys, 0.01, 1e-4);
  const std::vector<Vector> hp = run_history(p, yp, 0.01, 1e-4);
  const double scale = 0.01;  // the largest |y| is the initial tip deflection's order
  expect_in_plane(s, hs, hp, 1e-10 * scale);
  ASSERT_FALSE(hs.empty());
  EXPECT_NEAR(hs.back()(s.free_dof(SpatialBeamSystem::node_dof(m.tip_node(), 0))),
              hp.back()(m.free_dof(m.node_dof(m.tip_node(), 0))), 1e-10 * scale);
}

/// The largest |y_tip| and |z_tip| of the nested beam of Sec. 6.7.3 turning by (6.67)–(6.69),
/// released from the static shape with y_tip = z_tip = 0.01 m, constant steps dt over [0, t_end].
std::array<double, 2> largest_tip_deflections(const bool tip_mass, const bool swap_sections,
                                              const double t_end, const double dt) {
  ModelSpec spec = nested_model(tip_mass).spec();
  std::vector<double> EI_y = nested_EI_y(flexb::db::Model(spec));
  if (swap_sections) {  // the sections turned by 90 degrees: I_y > I_z
    for (std::size_t r = 0; r < spec.regions.size(); ++r) {
      std::swap(spec.regions[r].EI, EI_y[r]);
    }
  }
  const flexb::db::Model m(spec);
  const SpatialBeamSystem s{m, EI_y, thesis_rotation()};
  const Vector x0 = s.tip_load_shape(0.35, 0.01, 0.01);
  flexb::integ::Options o;
  o.t_end = t_end;
  o.dt = dt;
  const Index iy = s.free_dof(SpatialBeamSystem::node_dof(m.tip_node(), 0));
  const Index iz = s.free_dof(SpatialBeamSystem::node_dof(m.tip_node(), 1));
  std::array<double, 2> largest{0.0, 0.0};
  const flexb::integ::Summary r =
      flexb::integ::integrate(s, x0, flexb::la::zeros(s.n_dofs()), o,
                              [&](const flexb::integ::Sample& x) {
                                largest[0] = std::max(largest[0], std::abs(x.state.y(iy)));
                                largest[1] = std::max(largest[1], std::abs(x.state.y(iz)));
                              });
  EXPECT_EQ(r.status, flexb::integ::Status::completed);
  return largest;
}

// @req R-SPATSYS-2
// Sec. 6.7.3: "since both the envelope and flexible extendible beams are less stiff in bending
// about the y-axis, the corresponding tip-deflections in the z-direction are larger than the
// tip-deflections in the y-direction" — with and without the tip mass, over the span of the
// prescribed motion, [0, τ = 2.4 s] (after τ the motion is held and the damped beam only
// decays: measured, the largest values up to 3.6 s are those up to 2.4 s). 120 constant Newmark
// steps of 20 ms (the first z mode's period is about 0.85 s: 42 steps a period; cheap under the
// sanitizers). Measured (release build), largest |y_tip|, |z_tip| in m: 0.0202, 0.0544 without
// and 0.0188, 0.0704 with the tip mass; with 1 ms steps 0.0132, 0.0579 and 0.0125, 0.0781. With
// the sections turned (I_y > I_z, tip mass) the order reverses (0.1003, 0.0193; 1 ms: 0.0942,
// 0.0114), so the check can fail. No tolerance: an inequality with a margin of a factor above
// 2.7 at 20 ms and 4 at 1 ms steps, larger than the coarse step's error (about 50 % on the small
// in-plane value, 10 % on the large one).
TEST(SpatialSystem, NestedBeamDeflectsMoreInItsSofterPlane) {
  for (const bool tip : {false, true}) {
    const std::array<double, 2> soft_z = largest_tip_deflections(tip, false, kTau, 2e-2);
    EXPECT_GT(soft_z[1], soft_z[0]) << "tip mass " << tip;
  }
  const std::array<double, 2> soft_y = largest_tip_deflections(true, true, kTau, 2e-2);
  EXPECT_GT(soft_y[0], soft_y[1]);
}
