// Driver test of the data base module (interfaces/data_base.md, test plan).
// Inputs: the protruding beam of Ch. 3 with n = 1, 4, 7 elements, the nested beam of Sec. 4.3
// (four regions, (4.12)–(4.15)) and a fluid region (Sec. 5.6); axial states with L̇, L̈ ≠ 0.
// Expected values: the closed forms (3.5), (4.12)–(4.15) and the DOF counts the thesis states.
#include "data_base/data_base.hpp"

#include "contracts/contracts.hpp"
#include "flexb_test_support.hpp"

#include <cmath>

namespace {

using flexb::InvalidArgument;
using flexb::db::AxialState;
using flexb::db::Cause;
using flexb::db::Model;
using flexb::db::ModelSpec;
using flexb::db::RegionSpec;
using flexb::db::TipSupport;
using flexb::testing::kRoundOff;
using flexb::testing::near;
using flexb::testing::throws_with;

/// The nested axially-moving beam of Sec. 4.3 (Fig. 4.20): L_B = 1.7 m, L_E = 0.3 m.
ModelSpec nested_spec(const double LB, const double LE) {
  const auto region = [](const char* name, const double l0, const double lL, const double d0,
                         const double dL) {
    RegionSpec r;
    r.name = name;
    r.n_elements = 4;
    r.length_offset = l0;
    r.length_per_L = lL;
    r.distance_offset = d0;
    r.distance_per_L = dL;
    r.rho_A = 0.0183;
    r.EI = 0.098;
    return r;
  };
  ModelSpec s;
  s.regions.push_back(region("retracting", (LB - LE) / 4.0, -0.25, 0.0, 0.0));  // (4.12)
  s.regions.push_back(region("nested", LE / 4.0, 0.0, LE, 1.0));               // (4.13)
  s.regions.push_back(region("extruding", 0.0, 0.25, 0.0, 1.0));               // (4.14)
  RegionSpec envelope = region("envelope", LE / 4.0, 0.0, 0.0, 0.0);           // (4.15)
  envelope.nodes = {4, 5, 6, 7, 8};  // shares the nodes of the nested part
  envelope.carries_axial_load = false;
  envelope.rho_A = 0.1;
  envelope.EI = 30.0;
  s.regions.push_back(envelope);
  s.root_clamped = false;
  s.extra_constraints = {{4, 0}, {8, 0}};  // simply supported envelope
  return s;
}

}  // namespace

// The protruding region of Ch. 3: l = L/n, d_i = L(1 − (i−1)/n) (3.5) and its rates
// ḋ_i = L̇(1 − (i−1)/n), d̈_i = L̈(1 − (i−1)/n); nodes 0…n; the root clamped removes DOFs 0, 1.
// Exact affine arithmetic: round-off tolerance.
// @req R-MODEL-1 R-MODEL-6
TEST(DataBase, ProtrudingRegionFollowsEquation35) {
  for (const int n : {1, 4, 7}) {
    const Model m(flexb::db::protruding_beam_spec(n, 0.02, 0.1));
    ASSERT_EQ(m.n_elements(), n);
    EXPECT_EQ(m.n_nodes(), n + 1);
    EXPECT_EQ(m.n_unconstrained_dofs(), 2 * (n + 1));
    EXPECT_EQ(m.n_dofs(), 2 * n);
    EXPECT_EQ(m.tip_node(), n);
    EXPECT_EQ(m.free_dof(0), -1);
    EXPECT_EQ(m.free_dof(1), -1);
    EXPECT_EQ(m.free_dof(2), 0);
    const AxialState s{1.3, 0.4, -0.7};
    for (int i = 1; i <= n; ++i) {
      const auto k = m.kinematics(i - 1, s);
      const double f = 1.0 - (i - 1.0) / n;
      EXPECT_TRUE(near(k.l, s.L / n, kRoundOff));
      EXPECT_TRUE(near(k.l_dot, s.L_dot / n, kRoundOff));
      EXPECT_TRUE(near(k.l_ddot, s.L_ddot / n, kRoundOff));
      EXPECT_TRUE(near(k.d, s.L * f, kRoundOff));
      EXPECT_TRUE(near(k.d_dot, s.L_dot * f, kRoundOff));
      EXPECT_TRUE(near(k.d_ddot, s.L_ddot * f, kRoundOff));
      EXPECT_EQ(k.L_ddot, s.L_ddot);
      const auto& el = m.elements()[static_cast<std::size_t>(i - 1)];
      EXPECT_EQ(el.nodes[0], i - 1);
      EXPECT_EQ(el.dofs[2], 2 * i);
      EXPECT_EQ(el.is_tip_element, i == n);
    }
  }
}

// The nested beam of Sec. 4.3 fits the same interface: four regions with (4.12)–(4.15),
// the envelope sharing the nested part's nodes, no clamped root, the envelope simply
// supported: 13 nodes and the thesis's "twenty-four degrees of freedom". The nested and
// envelope elements have constant length (l̇ = 0, so Ṅ = 0); material moves through the
// nested part at ḋ = L̇, not through the envelope.
// (4.15) prints "i = 12, …, 16" for the envelope's four elements: read as 13…16.
// @req R-MODEL-6
TEST(DataBase, NestedBeamRegionsFitTheInterface) {
  const double LB = 1.7, LE = 0.3;
  const Model m(nested_spec(LB, LE));
  EXPECT_EQ(m.n_elements(), 16);
  EXPECT_EQ(m.n_nodes(), 13);
  EXPECT_EQ(m.n_dofs(), 24);
  const AxialState s{0.6, 0.25, 0.1};
  for (int i = 1; i <= 16; ++i) {
    const auto k = m.kinematics(i - 1, s);
    double l = 0.0;
    double d = 0.0;
    double d_dot = 0.0;
    if (i <= 4) {
      l = (LB - s.L - LE) / 4.0;
      d = -(i - 1) * l;
      d_dot = (i - 1) * s.L_dot / 4.0;
    } else if (i <= 8) {
      l = LE / 4.0;
      d = s.L + LE - (i - 5) * l;
      d_dot = s.L_dot;
    } else if (i <= 12) {
      l = s.L / 4.0;
      d = s.L - (i - 9) * l;
      d_dot = s.L_dot * (1.0 - (i - 9) / 4.0);
    } else {
      l = LE / 4.0;
      d = k.d;  // not applicable (4.15)
    }
    EXPECT_TRUE(near(k.l, l, kRoundOff)) << "element " << i;
    EXPECT_TRUE(near(k.d, d, kRoundOff)) << "element " << i;
    EXPECT_TRUE(near(k.d_dot, d_dot, kRoundOff, kRoundOff)) << "element " << i;
    if (i > 4 && i <= 8) {
      EXPECT_EQ(k.l_dot, 0.0);
    }
  }
  EXPECT_EQ(m.elements()[12].nodes[0], 4);
  EXPECT_EQ(m.elements()[15].nodes[1], 8);
  EXPECT_FALSE(m.terms(13, 1.0).axial_load);  // the envelope carries no axial load
}

// A fluid region (Sec. 5.6): constant length, EI = 0, material speed v: l̇ = 0, ḋ = v.
// @req R-MODEL-6
TEST(DataBase, FluidRegionHasConstantLengthAndFlowSpeed) {
  ModelSpec s = flexb::db::protruding_beam_spec(2, 0.02, 0.1);
  RegionSpec& r = s.regions[0];
  r.length_offset = 0.5;
  r.length_per_L = 0.0;
  r.distance_offset = 1.0;
  r.distance_per_L = 0.0;
  r.material_speed = 3.0;
  r.EI = 0.0;
  const Model m(s);
  const auto k = m.kinematics(1, AxialState{1.0, 0.0, 0.0});
  EXPECT_EQ(k.l, 0.5);
  EXPECT_EQ(k.l_dot, 0.0);
  EXPECT_EQ(k.d_dot, 3.0);
  EXPECT_EQ(m.properties(1).EI, 0.0);
}

// Tip supports and effects: pinned removes the tip's y, clamped also its θ; the tip mass
// effect sets m̂ for every element's k2 and m(2,2) of the tip element only; k2 only with the
// axial_load effect and L̈ ≠ 0; implied_effects derives the flags from the values.
// @req R-MODEL-2 R-MODEL-3 R-MODEL-4
TEST(DataBase, ConstraintsTipMassAndEffects) {
  ModelSpec s = flexb::db::protruding_beam_spec(3, 0.02, 0.1);
  s.cause = Cause::root_force;
  s.tip = TipSupport::pinned;
  s.tip_mass = 0.05;
  s.effects = flexb::db::implied_effects(s);
  EXPECT_TRUE(s.effects.axial_load);
  EXPECT_TRUE(s.effects.tip_mass);
  EXPECT_TRUE(s.effects.tip_support);
  EXPECT_FALSE(s.effects.physical_damping);
  const Model m(s);
  EXPECT_EQ(m.n_dofs(), 5);
  EXPECT_EQ(m.free_dof(m.node_dof(3, 0)), -1);
  EXPECT_EQ(m.free_dof(m.node_dof(3, 1)), 4);
  EXPECT_EQ(m.constrained_dofs(), (std::vector<flexb::la::Index>{0, 1, 6}));
  for (int e = 0; e < 3; ++e) {
    const auto t = m.terms(e, 0.5);
    EXPECT_TRUE(t.axial_load);
    EXPECT_EQ(t.tip_mass, 0.05);
    EXPECT_EQ(t.tip_mass_at_right_node, e == 2);
    EXPECT_FALSE(m.terms(e, 0.0).axial_load);
  }
  s.tip = TipSupport::clamped;
  EXPECT_EQ(Model(s).n_dofs(), 4);
  s.effects.tip_mass = false;
  s.tip_mass = 0.0;
  EXPECT_EQ(Model(s).terms(2, 1.0).tip_mass, 0.0);
  EXPECT_FALSE(Model(s).has_motion());
}

// Validation: every inconsistent or out-of-range field is refused with its name and value.
// @req R-MODEL-5
TEST(DataBase, RejectsInvalidSpecs) {
  const ModelSpec good = flexb::db::protruding_beam_spec(3, 0.02, 0.1);
  const auto refuses = [](ModelSpec s, const char* fragment) {
    return throws_with<InvalidArgument>([&] { const Model m(s); }, fragment);
  };
  ModelSpec s = good;
  s.regions.clear();
  EXPECT_TRUE(refuses(s, "regions.size()"));
  s = good;
  s.regions[0].n_elements = 0;
  EXPECT_TRUE(refuses(s, "regions[0].n_elements = 0"));
  s = good;
  s.regions[0].rho_A = 0.0;
  EXPECT_TRUE(refuses(s, "regions[0].rho_A = 0"));
  s = good;
  s.regions[0].EI = -1.0;
  EXPECT_TRUE(refuses(s, "regions[0].EI = -1"));
  s = good;
  s.regions[0].length_per_L = NAN;
  EXPECT_TRUE(refuses(s, "length_per_L"));
  s = good;
  s.regions[0].nodes = {0, 1};
  EXPECT_TRUE(refuses(s, "nodes.size()"));
  s = good;
  s.regions[0].nodes = {0, 1, 1, 2};
  EXPECT_TRUE(refuses(s, "distinct nodes"));
  s = good;
  s.regions[0].nodes = {0, -1, 2, 3};
  EXPECT_TRUE(refuses(s, "nodes[] = -1"));
  s = good;
  s.tip_mass = -0.1;
  s.effects.tip_mass = true;
  EXPECT_TRUE(refuses(s, "tip_mass = -0.1"));
  s = good;
  s.tip_mass = 0.1;
  EXPECT_TRUE(refuses(s, "unless effects.tip_mass"));
  s = good;
  s.effects.axial_load = true;
  EXPECT_TRUE(refuses(s, "effects.axial_load"));
  s = good;
  s.tip = TipSupport::pinned;
  EXPECT_TRUE(refuses(s, "effects.tip_support"));
  s = good;
  s.damping.kind = flexb::db::DampingKind::constant_ratios;
  EXPECT_TRUE(refuses(s, "effects.physical_damping"));
  s = good;
  s.damping.xi1 = -0.01;
  EXPECT_TRUE(refuses(s, "damping.xi1 = -0.01"));
  s = good;
  s.damping.xi2 = -0.02;
  EXPECT_TRUE(refuses(s, "damping.xi2 = -0.02"));
  s = good;
  s.root_node = 7;
  EXPECT_TRUE(refuses(s, "root_node = 7"));
  s = good;
  s.tip_node = 0;
  EXPECT_TRUE(refuses(s, "tip_node = 0"));
  s = good;
  s.extra_constraints = {{9, 0}};
  EXPECT_TRUE(refuses(s, "constraint node = 9"));
  s = good;
  s.extra_constraints = {{1, 2}};
  EXPECT_TRUE(refuses(s, "constraint dof = 2"));
  s = flexb::db::protruding_beam_spec(1, 0.02, 0.1);
  s.tip = TipSupport::clamped;
  s.effects.tip_support = true;
  EXPECT_TRUE(refuses(s, "number of free DOFs"));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { (void)flexb::db::protruding_beam_spec(0, 1.0, 1.0); }, "n_elements = 0"));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { (void)flexb::db::protruding_beam_spec(2, -1.0, 1.0); }, "rho_A = -1"));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { (void)flexb::db::protruding_beam_spec(2, 1.0, 0.0); }, "EI = 0"));
  const Model m(good);
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)m.free_dof(8); }, "unconstrained_dof = 8"));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)m.node_dof(4, 0); }, "node = 4"));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)m.node_dof(1, 3); }, "dof = 3"));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { (void)m.axial_state(0.0); }, "axial profile"));
}
