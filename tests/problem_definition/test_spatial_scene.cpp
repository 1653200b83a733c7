// The scene keys of the spatial beam (Ch. 6, Sec. 6.7.3): [beam] model, EI_y, EI_z; [envelope]
// EI_y, EI_z; [initial] tip_deflection_z; [rotation] x and y. Inputs: the shipped scenes
// scenes/ch6-spatial-nested*.toml and small variants of one; expected values: the thesis's DOF
// count (Sec. 6.7.3), the profiles (6.67)–(6.69) of Table 6.4 and the messages naming file, line
// and key.
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"
#include "scene_text.hpp"

#include "coordinate_transformation/coordinate_transformation.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/spatial_system.hpp"
#include "flexb_test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using flexb::testing::replace_first;
using flexb::testing::resolved_body;

namespace {

namespace sc = flexb::scene;

const std::filesystem::path kScenes = std::filesystem::path(FLEXB_SOURCE_DIR) / "scenes";

std::string text_of(const std::string& name) {
  std::ifstream in(kScenes / name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

// @req R-SPAT-3
// Sec. 6.7.3: "a total of thirty-two degrees of freedom, with four elements for each of the three
// regions". Both shipped scenes read to the spatial system of 32 DOFs (exact count), their x-y
// plane the planar nested model of 16; EI_y per region from the scene (the envelope's region
// envelope.EI_y, the beam's beam.EI_y); the rotation is (6.67)–(6.69) with Table 6.4's values
// (θ_X = t up to τ = 2.4 s, θ_Y = θ_Z the smooth ramp to d = 1.57 rad, held), compared to the
// profiles built from the thesis's values at t = 1 s and 3 s (exact: the same functions of the
// same numbers); the tip mass of Table 6.4 in one of them. The resolved TOML reads back to the
// same scene. A planar scene's resolved TOML names none of the spatial keys.
TEST(SpatialScene, ShippedScenesReadToThirtyTwoDofs) {
  namespace frames = flexb::frames;
  const frames::AngleProfile x = frames::linear_then_hold(1.0, 2.4);
  const frames::AngleProfile yz = frames::smooth_ramp(0.0, 1.57, 2.4, true);
  for (const char* name : {"ch6-spatial-nested.toml", "ch6-spatial-nested-tip-mass.toml"}) {
    SCOPED_TRACE(name);
    const sc::Scene s = sc::read_scene_file(kScenes / name);
    ASSERT_TRUE(s.is_spatial());
    const flexb::db::Model m(sc::model_spec(s));
    const sc::SpatialSpec spec = sc::spatial_spec(s, m);
    ASSERT_TRUE(spec.rotation.has_value());
    ASSERT_EQ(spec.EI_y.size(), m.regions().size());
    for (std::size_t r = 0; r < spec.EI_y.size(); ++r) {
      EXPECT_EQ(spec.EI_y[r], m.regions()[r].name == "envelope" ? 0.711667 : 0.098288);
      EXPECT_EQ(m.regions()[r].EI, m.regions()[r].name == "envelope" ? 2.32167 : 0.74492);
    }
    for (const double t : {1.0, 3.0}) {
      EXPECT_EQ((*spec.rotation)[0].at(t).theta, x.at(t).theta);
      EXPECT_EQ((*spec.rotation)[1].at(t).theta, yz.at(t).theta);
      EXPECT_EQ((*spec.rotation)[2].at(t).theta, yz.at(t).theta);
    }
    const flexb::dyn::SpatialBeamSystem system(m, spec.EI_y, spec.rotation);
    EXPECT_EQ(system.n_dofs(), 32);
    EXPECT_EQ(flexb::dyn::BeamSystem(m).n_dofs(), 16);
    EXPECT_FALSE(m.effects().rotation);  // the spatial system turns; the planar spec does not
    EXPECT_TRUE(s.effects.has(sc::Effect::rigid_body_rotation));
    EXPECT_EQ(s.initial.tip_deflection, 0.01);
    EXPECT_EQ(s.initial.tip_deflection_z, 0.01);
    const sc::Scene again = sc::read_scene(sc::resolved_toml(s), "again.toml");
    EXPECT_EQ(resolved_body(again), resolved_body(s));
    EXPECT_EQ(again.effects, s.effects);
  }
  EXPECT_EQ(sc::read_scene_file(kScenes / "ch6-spatial-nested-tip-mass.toml").tip.mass,
            643.6149e-6);
  const std::string planar = sc::resolved_toml(sc::read_scene_file(kScenes / "ch5-nested-stiff.toml"));
  for (const char* key : {"model", "EI_y", "EI_z", "tip_deflection_z"}) {
    EXPECT_EQ(planar.find(key), std::string::npos) << key;
  }
}

// @req R-SPAT-3
// A section gives a spatial beam both rigidities (docs/scenes.md [beam]): the strip of the
// shipped scenes, 4.3301 mm along y (width) and 1.5729 mm along z (thickness), aluminium: EI_z =
// E t b³/12, EI_y = E b t³/12 (Sec. 6.1: deflection y bends about z); the same section in a
// planar scene gives EI = E b t³/12, the spatial EI_y. Tolerance: round-off of the products.
TEST(SpatialScene, SectionGivesBothRigidities) {
  const std::string beam = "[beam]\nmaterial = \"aluminium\"\nsection = { shape = \"rectangle\", "
                           "width = 4.3301e-3, thickness = 1.5729e-3 }\nelements = 4\n";
  const std::string axial = "[axial]\nprofile = \"polynomial\"\nL0 = 0.35\n";
  const sc::Scene s = sc::read_scene(replace_first(beam, "[beam]\n", "[beam]\nmodel = \"spatial\"\n") +
                                         axial, "s.toml");
  const sc::Scene p = sc::read_scene(beam + axial, "p.toml");
  const double b = 4.3301e-3;
  const double t = 1.5729e-3;
  const double E = 70.0e9;
  EXPECT_TRUE(flexb::testing::near(s.beam->EI, E * t * b * b * b / 12.0, 1e-14));
  EXPECT_TRUE(flexb::testing::near(s.beam->EI_y, E * b * t * t * t / 12.0, 1e-14));
  EXPECT_TRUE(flexb::testing::near(p.beam->EI, s.beam->EI_y, 1e-14));
  EXPECT_EQ(p.beam->EI_y, 0.0);
  EXPECT_TRUE(flexb::testing::near(s.beam->rho_A, 0.018389, 1e-4));  // Table 6.4's beam
  const sc::Scene again = sc::read_scene(sc::resolved_toml(s), "again.toml");
  EXPECT_EQ(resolved_body(again), resolved_body(s));
}

// @req R-SPAT-3
// Malformed spatial scenes — and the spatial keys in a planar scene — are refused by the reader
// (so by `flexb scene-check`, as by `flexb run`) naming file, line and key: EI beside a spatial
// beam's EI_z and EI_y (the message names both), a missing EI_y, EI_z or EI_y in a planar scene,
// the envelope's EI in a spatial scene, tip_deflection_z and rotation.x in a planar scene, an
// unknown model, and what the spatial model does not form: [[load]], a field, a simply-supported
// envelope, the similarity shape. The commands that treat the planar beam only (flexb accuracy,
// sweep) refuse a spatial scene through require_planar_scene, naming beam.model; a planar scene
// passes it.
TEST(SpatialScene, MalformedSpatialScenesNameTheKey) {
  const std::string spatial = text_of("ch6-spatial-nested.toml");
  const std::string planar = text_of("ch5-nested-stiff.toml");
  const auto refused = [](const std::string& text, const std::string& fragment) {
    return flexb::testing::throws_with<sc::SceneError>(
        [&] { (void)sc::read_scene(text, "sp.toml"); }, fragment);
  };
  EXPECT_TRUE(refused(replace_first(spatial, "EI_z = 0.74492 ", "EI = 0.74492 "),
                      "sp.toml:23: beam.EI = 0.74492; expected no beam.EI with beam.model = "
                      "\"spatial\": beam.EI_z is"));
  EXPECT_TRUE(refused(replace_first(spatial, "EI_z = 0.74492 ", "EI = 0.74492 "), "beam.EI_y"));
  EXPECT_TRUE(refused(replace_first(spatial, "EI_y = 0.098288 ", "# "), "sp.toml:20: beam.EI_y = (missing)"));
  EXPECT_TRUE(refused(replace_first(planar, "EI = 0.098288 ", "EI_z = 0.098288 "),
                      "sp.toml:10: beam.EI_z = 0.098288; expected no beam.EI_z with beam.model = "
                      "\"planar\""));
  EXPECT_TRUE(refused(replace_first(spatial, "\nEI_z = 2.32167 ", "\nEI = 2.32167 "), "envelope.EI ="));
  EXPECT_TRUE(refused(planar + "[initial]\ntip_deflection_z = 0.01\n",
                      "initial.tip_deflection_z = 0.01; expected no initial.tip_deflection_z"));
  EXPECT_TRUE(refused(replace_first(text_of("ch6-yuh-young-sim2.toml"), "[rotation]\n",
                              "[rotation]\nx = { profile = \"linear\", rate = 1.0, until = 2.4 }\n"),
                      "rotation.x = a table; expected no rotation about x in a planar scene"));
  EXPECT_TRUE(refused(replace_first(spatial, "model = \"spatial\"", "model = \"3d\""),
                      "sp.toml:21: beam.model = \"3d\"; expected one of \"planar\", \"spatial\""));
  EXPECT_TRUE(refused(spatial + "[[load]]\nnode = \"tip\"\nforce = 0.1\n", "sp.toml:64: load ="));
  EXPECT_TRUE(refused(spatial + "[field]\ny = -1.0\n", "sp.toml:65: field.y = -1"));
  EXPECT_TRUE(refused(replace_first(replace_first(spatial, "\"cantilever\"", "\"simply-supported\""),
                              "elements = 4            # the extruding part",
                              "length = 1.7\nelements = 4            # the extruding part"),
                      "envelope.support = \"simply-supported\"; expected \"cantilever\" with "
                      "beam.model = \"spatial\""));
  const sc::Scene read = sc::read_scene(spatial, "sp.toml");
  EXPECT_TRUE(flexb::testing::throws_with<sc::SceneError>(
      [&] { sc::require_planar_scene(read, "flexb accuracy"); },
      "sp.toml:21: beam.model = \"spatial\"; expected \"planar\": flexb accuracy treats the "
      "planar beam only"));
  EXPECT_NO_THROW(sc::require_planar_scene(sc::read_scene(planar, "p.toml"), "flexb modes"));
}
