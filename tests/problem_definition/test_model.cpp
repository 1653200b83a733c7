// The scene as a model (R-SCENE-9) and the effects observed through the model (R-EFF-2,
// R-EFF-3): which terms the assembled system formed (dyn::FormedTerms), not how the code reads.
//
// Test plan: one scene per effect, assembled at an instant where its term would be non-zero if
// formed (L̈ ≠ 0 is not possible for a constant-velocity scene, so k2 is checked at t = 0.5 s
// with the profile's own state, and for the accelerated scene at the same instant).
#include "contracts/contracts.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "flexb_test_support.hpp"
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"

#include <string>

namespace sc = flexb::scene;

namespace {

const std::string kBeam = "[beam]\nrho_A = 0.018389\nEI = 0.098288\nelements = 4\n";
const std::string kConstantVelocity =
    "[axial]\nprofile = \"polynomial\"\nL0 = 0.525\nv = -0.1145\n";
const std::string kAccelerated = "[axial]\nprofile = \"polynomial\"\nL0 = 0.5\nv = 0.1\na = 2.0\n";

struct Assembled {
  flexb::dyn::FormedTerms formed;
  flexb::dyn::SystemMatrices matrices;
  flexb::la::Index n_dofs = 0;
};

Assembled assemble(const std::string& text, const double t = 0.5) {
  const sc::Scene s = sc::read_scene(text, "model.toml");
  const flexb::dyn::BeamSystem system(flexb::db::Model(sc::model_spec(s)));
  Assembled a;
  a.formed = system.assemble(system.model().axial_state(t), a.matrices);
  a.n_dofs = system.n_dofs();
  return a;
}

}  // namespace

// @req R-SCENE-9
// The model has 2n DOFs minus the tip support's constraints, the scene's tip mass and effects.
TEST(SceneModel, ModelFollowsTheScene) {
  EXPECT_EQ(assemble(kBeam + kConstantVelocity).n_dofs, 8);
  EXPECT_EQ(assemble(kBeam + kConstantVelocity + "[tip]\nsupport = \"pinned\"\n").n_dofs, 7);
  EXPECT_EQ(assemble(kBeam + kConstantVelocity + "[tip]\nsupport = \"clamped\"\n").n_dofs, 6);
  const sc::Scene s = sc::read_scene(kBeam + kAccelerated + "[tip]\nmass_ratio = 0.1\n"
                                                            "[damping]\nmodel = \"yuh-young\"\n",
                                     "m.toml");
  const flexb::db::ModelSpec spec = sc::model_spec(s);
  EXPECT_EQ(spec.tip_mass, s.tip.mass);
  EXPECT_TRUE(spec.effects.axial_load && spec.effects.tip_mass && spec.effects.physical_damping);
  EXPECT_FALSE(spec.effects.tip_support);
  EXPECT_EQ(spec.damping.kind, flexb::db::DampingKind::yuh_young);
  EXPECT_EQ(spec.cause, flexb::db::Cause::root_force);
  const sc::Scene pipe =
      sc::read_scene("[pipe]\nsupports = \"pinned-pinned\"\nbeta = 0.1\nelements = 4\n", "p.toml");
  EXPECT_THROW((void)sc::model_spec(pipe), flexb::InvalidArgument);
}

// @req R-EFF-3
// A constant-velocity scene forms no k2 (an accelerated one does, in every element); an
// undamped one no C_p (a damped one does); zero modal ratios are no damping.
TEST(SceneModel, AbsentEffectsFormNoTerms) {
  EXPECT_EQ(assemble(kBeam + kConstantVelocity).formed.k2_elements, 0);
  EXPECT_EQ(assemble(kBeam + kAccelerated).formed.k2_elements, 4);
  EXPECT_EQ(assemble(kBeam + kAccelerated + "cause = \"acceleration-field\"\n").formed.k2_elements, 0);
  EXPECT_FALSE(assemble(kBeam + kConstantVelocity).formed.damping);
  EXPECT_FALSE(assemble(kBeam + kConstantVelocity + "[damping]\nmodal_ratios = [0, 0]\n").formed.damping);
  EXPECT_TRUE(assemble(kBeam + kConstantVelocity + "[damping]\nmodal_ratios = [0.01, 0.02]\n").formed.damping);
  EXPECT_EQ(assemble(kBeam + kConstantVelocity).formed.tip_mass_elements, 0);
}

// @req R-EFF-2
// tip.mass = 0 and no [tip] assemble to identical matrices (bitwise: the same terms are formed).
TEST(SceneModel, ZeroTipMassGivesIdenticalMatrices) {
  const Assembled without = assemble(kBeam + kAccelerated);
  const Assembled zero = assemble(kBeam + kAccelerated + "[tip]\nmass = 0.0\n");
  EXPECT_EQ(without.matrices.M, zero.matrices.M);
  EXPECT_EQ(without.matrices.C, zero.matrices.C);
  EXPECT_EQ(without.matrices.K, zero.matrices.K);
  EXPECT_EQ(zero.formed.tip_mass_elements, 0);
}
