// Scene files: defaults, errors that name file, line and key, overrides, derived values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "scene/scene.hpp"
#include "scene/validity.hpp"

using namespace rbcx;
using ::testing::HasSubstr;

namespace {
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    scene::parse(text, "test.toml", sets);
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Scene, EveryKeyHasADefault) {
  const scene::Scene s = scene::parse("", "empty.toml");
  EXPECT_EQ(s.shape, "biconcave");
  EXPECT_EQ(s.mesh_level, 4);
  EXPECT_DOUBLE_EQ(s.theta0_deg, 45.0);
  EXPECT_DOUBLE_EQ(s.G, 0.2);
  EXPECT_TRUE(s.Re_auto);
  EXPECT_DOUBLE_EQ(s.box, 10.0);
  EXPECT_EQ(s.kernel, "4-point");
  EXPECT_EQ(s.collision, "trt");
  EXPECT_TRUE(s.resolution_match);
  EXPECT_GT(s.resolution, 10.0);  // level 4 biconcave: mean edge 0.09 R
  EXPECT_TRUE(sim::has(s.effects, sim::Effect::elasticity));
  EXPECT_FALSE(sim::has(s.effects, sim::Effect::bending));
  EXPECT_EQ(s.bending_model, "helfrich");
  EXPECT_DOUBLE_EQ(s.spontaneous_curvature, 0.0);
}

TEST(Scene, BendingModelAndSpontaneousCurvature) {
  const scene::Scene s =
      scene::parse("[cell]\nbending = 0.01\nbending_model = \"dihedral\"\nspontaneous_curvature = -2.09\n", "t");
  const sim::RunSetup r = scene::run_setup(s);
  EXPECT_EQ(r.bending_model, membrane::BendingModel::dihedral);
  EXPECT_DOUBLE_EQ(r.flow.spontaneous_curvature, -2.09);
  const scene::Scene back = scene::parse(scene::to_toml(s), "round trip");
  EXPECT_EQ(back.bending_model, "dihedral");
  EXPECT_DOUBLE_EQ(back.spontaneous_curvature, -2.09);
  EXPECT_THAT(error_of("[cell]\nbending_model = \"kantor\"\n"),
              HasSubstr("test.toml:2:17: cell.bending_model is \"kantor\"; allowed: \"helfrich\", \"dihedral\""));
  EXPECT_THAT(error_of("[cell]\nspontaneous_curvature = \"flat\"\n"), HasSubstr("cell.spontaneous_curvature must be a number"));
}

// cell.force_area: "reference" by default, written back only when set, so every other scene's
// text (stored in its results) stays what it was; the law the model builds carries it.
TEST(Scene, ForceArea) {
  const scene::Scene d = scene::parse("[cell]\nlaw = \"neo-hookean\"\n", "t");
  EXPECT_EQ(d.force_area, "reference");
  EXPECT_EQ(scene::run_setup(d).force_area, membrane::ForceArea::reference);
  EXPECT_EQ(scene::to_toml(d).find("force_area"), std::string::npos);
  const scene::Scene s = scene::parse("[cell]\nlaw = \"neo-hookean\"\nforce_area = \"deformed\"\n", "t");
  EXPECT_EQ(scene::run_setup(s).force_area, membrane::ForceArea::deformed);
  EXPECT_EQ(scene::parse(scene::to_toml(s), "round trip").force_area, "deformed");
  EXPECT_THAT(error_of("[cell]\nforce_area = \"current\"\n"),
              HasSubstr("test.toml:2:14: cell.force_area is \"current\"; allowed: \"reference\", \"deformed\""));
}

TEST(Scene, UnknownKeysAndSectionsAreErrorsWithTheirLine) {
  EXPECT_THAT(error_of("[cell]\nshape = \"sphere\"\nshapee = 1\n"),
              HasSubstr("test.toml:3:1: cell.shapee is not a key of [cell]; its keys are shape, aspect"));
  EXPECT_THAT(error_of("[fluid]\nG = 1\n"), HasSubstr("test.toml:1:2: fluid is not a section of a scene"));
}

TEST(Scene, BadValuesNameTheKeyAndWhatIsAllowed) {
  EXPECT_THAT(error_of("[cell]\nshape = \"cube\"\n"),
              HasSubstr("test.toml:2:9: cell.shape is \"cube\"; allowed: \"biconcave\", \"sphere\", \"spheroid\""));
  EXPECT_THAT(error_of("[cell]\nmesh_level = 7\n"), HasSubstr("cell.mesh_level must be an integer 0..5"));
  EXPECT_THAT(error_of("[flow]\nG = -1\n"), HasSubstr("flow.G must be a positive number"));
  EXPECT_THAT(error_of("[flow]\nRe = \"fast\"\n"), HasSubstr("flow.Re must be a positive number or \"auto\""));
  EXPECT_THAT(error_of("[domain]\nkernel = \"5-point\"\n"), HasSubstr("\"2-point\", \"3-point\", \"4-point\""));
  EXPECT_THAT(error_of("[cell]\naspect = 1.5\n"), HasSubstr("cell.aspect must be in (0, 1]"));
  EXPECT_THAT(error_of("[effects]\ndisable = [\"gravity\"]\n"), HasSubstr("\"shear\", \"elasticity\", \"bending\""));
  EXPECT_THAT(error_of("[cell\n"), HasSubstr("test.toml:1:"));  // TOML syntax, with its place
}

TEST(Scene, OverridesReplaceFileValuesAndAreCheckedTheSameWay) {
  const scene::Scene s = scene::parse("[flow]\nG = 0.2\n", "t.toml", {"flow.G=0.01", "cell.mesh_level=3", "cell.shape=sphere"});
  EXPECT_DOUBLE_EQ(s.G, 0.01);
  EXPECT_EQ(s.mesh_level, 3);
  EXPECT_EQ(s.shape, "sphere");  // a bare word is a string
  EXPECT_THAT(error_of("", {"cell.mesh_levl=3"}), HasSubstr("--set cell.mesh_levl is not a key of [cell]"));
  EXPECT_THAT(error_of("", {"flowG=1"}), HasSubstr("expected section.key=value"));
}

TEST(Scene, AutoReynoldsNumberKeepsTheMembraneCouplingStable) {
  const scene::Scene stiff = scene::parse("[flow]\nG = 0.0005\n", "t.toml");
  const sim::LatticeUnits u = sim::derive(scene::run_setup(stiff).flow);
  EXPECT_NEAR(u.membrane_stability, scene::max_membrane_stability, 1e-12);
  EXPECT_LT(stiff.Re, scene::re_auto_ceiling);
  const scene::Scene soft = scene::parse("[flow]\nG = 0.2\n", "t.toml");
  EXPECT_DOUBLE_EQ(soft.Re, scene::re_auto_ceiling);
  EXPECT_LT(sim::derive(scene::run_setup(soft).flow).membrane_stability, scene::max_membrane_stability);
}

// A global area penalty adds a stiff breathing mode: "auto" Re takes the smaller time step it
// needs (sim::area_stiffness), so the stability number stays at the bound and the steps grow.
TEST(Scene, AreaPenaltyTightensTheCouplingAndCostsSteps) {
  const scene::Scene plain = scene::parse("[flow]\nG = 0.0005\n", "t.toml");
  const scene::Scene held = scene::parse("[flow]\nG = 0.0005\n[cell]\narea_modulus = 2000\n", "t.toml");
  const sim::RunSetup r = scene::run_setup(held);
  EXPECT_DOUBLE_EQ(r.area_modulus, 2000.0);
  const double factor = 2000.0 / (sim::area_mode_factor * held.resolution);
  ASSERT_GT(factor, 1.0);
  EXPECT_NEAR(plain.Re / held.Re, factor, 1e-9 * factor);
  const sim::LatticeUnits u = sim::derive(r.flow);
  EXPECT_NEAR(u.membrane_stability, scene::max_membrane_stability, 1e-12);
  EXPECT_NEAR(u.steps_per_tstar / sim::derive(scene::run_setup(plain).flow).steps_per_tstar, factor, 1e-9 * factor);
  EXPECT_THAT(error_of("[cell]\narea_modulus = -1\n"), HasSubstr("cell.area_modulus"));
  EXPECT_THAT(error_of("[cell]\nvolume_modulus = -1\n"), HasSubstr("must be >= 0"));
  // Disabled, the penalty is not built and the "auto" Re is that of a scene without it.
  const scene::Scene masked =
      scene::parse("[flow]\nG = 0.0005\n[cell]\narea_modulus = 2000\n[effects]\ndisable = [\"area_constraint\"]\n", "t");
  EXPECT_FALSE(sim::has(masked.effects, sim::Effect::area_constraint));
  EXPECT_EQ(scene::run_setup(masked).area_modulus, 0.0);
  EXPECT_DOUBLE_EQ(masked.Re, plain.Re);
  EXPECT_FALSE(sim::has(plain.effects, sim::Effect::area_constraint));
  EXPECT_TRUE(sim::has(held.effects, sim::Effect::area_constraint));
}

// Effects follow the content, and the user's mask wins: a disabled effect is not computed
// whatever its modulus; shear off means walls at rest.
TEST(Scene, EffectsFollowTheContentAndTheMaskWins) {
  EXPECT_TRUE(sim::has(scene::parse("[cell]\nbending = 0.01\n", "t").effects, sim::Effect::bending));
  const scene::Scene off = scene::parse("[cell]\nbending = 0.01\n[effects]\ndisable = [\"bending\", \"shear\"]\n", "t");
  EXPECT_FALSE(sim::has(off.effects, sim::Effect::bending));
  EXPECT_EQ(scene::run_setup(off).flow.bending, 0.0);
  EXPECT_FALSE(scene::run_setup(off).shear);
  EXPECT_TRUE(scene::run_setup(scene::parse("", "t")).shear);
  const scene::Scene s = scene::parse("[effects]\ndisable = [\"bending\", \"marker\"]\n", "t");
  EXPECT_FALSE(sim::has(s.effects, sim::Effect::marker));
  ASSERT_EQ(s.warnings.size(), 1u);  // bending was off anyway
  EXPECT_THAT(s.warnings[0], HasSubstr("does not use anyway"));
}

// Text toml++ 3.3 would take into undefined behaviour (found by scripts/fuzz) is refused first
// with line and column: non-ASCII characters anywhere but on a comment line, NUL bytes.
// "[~cell]" (toml++'s debug assertion) is a clean error.
TEST(Scene, TextOutsideTomlIsRefusedWithItsPlace) {
  EXPECT_THAT(error_of("[cell]\nshape = \"sphere\" \xc3\xa9\n"), HasSubstr("test.toml:2:18: a non-ASCII character"));
  EXPECT_THAT(error_of("[cell]\nshape = \"sph\xc3\xa9re\"\n"), HasSubstr("test.toml:2:13: a non-ASCII character"));
  EXPECT_THAT(error_of("[cell] # caf\xc3\xa9\n"), HasSubstr("test.toml:1:13: a non-ASCII character"));
  EXPECT_THAT(error_of("\xef\xbb\xaf" "domase_se_tio "), HasSubstr("test.toml:1:1: a non-ASCII character"));
  EXPECT_THAT(error_of(std::string("[cell]\nC = 1\0\n", 13)), HasSubstr("test.toml:2:6: a NUL byte"));
  EXPECT_THAT(error_of("[~cell]\n"), HasSubstr("test.toml:1:2"));
  EXPECT_NO_THROW(scene::parse("# caf\xc3\xa9\n[cell]\n  # \xce\xb8 = 45\xc2\xb0\nshape = \"sphere\"\n", "test.toml"));
  EXPECT_THAT(error_of("", {"cell.law=\xc3\xa9"}), HasSubstr("a non-ASCII character"));
}

TEST(Scene, NameTablesParseBackAndListEveryName) {
  for (const auto& n : membrane::shape_names) EXPECT_EQ(membrane::parse_shape(n.name), n.value);
  for (const auto& n : coupling::kernel_names) EXPECT_EQ(coupling::parse_kernel(n.name), n.value);
  for (const auto& n : membrane::bending_models) EXPECT_EQ(membrane::parse_bending_model(n.name), n.value);
  for (const auto& n : membrane::law_names) EXPECT_STREQ(membrane::law_name(membrane::make_law(n.name, 1.0, 1.0)), n.name);
  for (const auto& n : lattice::collision_names) EXPECT_STREQ(lattice::name(n.value), n.name);
  EXPECT_THAT(error_of("[domain]\nkernel = \"5-point\"\n"), HasSubstr(name_list(coupling::kernel_names)));
  EXPECT_THAT(error_of("[cell]\nshape = \"cube\"\n"), HasSubstr(name_list(membrane::shape_names)));
  EXPECT_THAT(error_of("[domain]\ncollision = \"mrt\"\n"), HasSubstr(name_list(lattice::collision_names)));
}

TEST(Scene, ResolvedSceneRoundTripsThroughToml) {
  const scene::Scene a = scene::parse("[cell]\nshape = \"sphere\"\nC = 10\n[flow]\nG = 0.05\n", "t", {"run.t_end=3"});
  const scene::Scene b = scene::parse(scene::to_toml(a), "round-trip");
  EXPECT_EQ(b.shape, a.shape);
  EXPECT_DOUBLE_EQ(b.C, a.C);
  EXPECT_DOUBLE_EQ(b.G, a.G);
  EXPECT_DOUBLE_EQ(b.Re, a.Re);
  EXPECT_FALSE(b.Re_auto);  // the resolved value is written, not "auto"
  EXPECT_DOUBLE_EQ(b.resolution, a.resolution);
  EXPECT_DOUBLE_EQ(b.t_end, 3.0);
}

TEST(Scene, EveryShippedSceneLoads) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(RBCX_SOURCE_DIR "/assets/scenes")) {
    if (f.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(scene::load(f.path().string())) << f.path();
    ++n;
  }
  EXPECT_GE(n, 12);
}

// "auto" area penalty: what `rbcx check` recommends for the scene's G (ceil(170 G) where the
// law alone would let the area change by more than 2%), else none: then the effect is off and
// not computed. It follows live changes of G, and the warning it answers is gone.
TEST(Scene, AutoAreaModulusFollowsG) {
  const std::string base = "[cell]\nshape = \"biconcave\"\nC = 10.0\narea_modulus = \"auto\"\n[flow]\nG = ";
  const scene::Scene high = scene::parse(base + "1.0\n", "auto.toml");
  EXPECT_EQ(high.area_modulus, 170.0);
  EXPECT_TRUE(sim::has(high.effects, sim::Effect::area_constraint));
  for (const std::string& w : scene::warnings(high)) EXPECT_THAT(w, ::testing::Not(HasSubstr("area may change")));
  const scene::Scene low = scene::parse(base + "0.001\n", "auto.toml");
  EXPECT_EQ(low.area_modulus, 0.0);  // 1.7 G / Ks = 0.02% of area change: no penalty needed
  EXPECT_FALSE(sim::has(low.effects, sim::Effect::area_constraint));
  EXPECT_EQ(scene::with_G(low, 0.5).area_modulus, 85.0);
  EXPECT_EQ(scene::parse(base + "0.2\n", "auto.toml", {"flow.G=2.3"}).area_modulus, 391.0);
  EXPECT_THROW(scene::parse("[cell]\narea_modulus = \"stiff\"\n", "bad.toml"), scene::SceneError);
}
