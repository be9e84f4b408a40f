// The step is compiled from the effects: turning one off removes exactly its stage (or its part
// of the shared triangle pass) and leaves the rest as it was; the staged membrane forces are
// Membrane::forces bit for bit; shear off is a cell at rest in still fluid.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "membrane/membrane.hpp"
#include "scene/scene.hpp"
#include "sim/simulation.hpp"

using namespace rbcx;

namespace {

// A small disc with every physics effect on: Skalak, bending, area and volume penalties, shear.
const char* all_on =
    "[cell]\nshape = \"biconcave\"\nmesh_level = 2\nbending = 0.05\narea_modulus = 20\nvolume_modulus = 20\n"
    "[flow]\nG = 0.2\n[domain]\nbox = 5\n";

sim::RunSetup setup(const std::vector<std::string>& disable = {}) {
  std::string list = "effects.disable=[";
  for (const std::string& d : disable) list += (list.back() == '[' ? "\"" : ", \"") + d + "\"";
  return scene::run_setup(scene::parse(all_on, "t.toml", {list + "]"}));
}

std::set<std::string> names(const sim::Simulation& s) {
  std::set<std::string> n;
  for (const sim::Stage& st : s.stages()) n.insert(st.name);
  return n;
}

bool computes(const sim::Simulation& s, sim::Effect e) {
  for (const sim::Stage& st : s.stages())
    if (sim::has(st.effects, e)) return true;
  return false;
}

}  // namespace

TEST(Pipeline, EveryEffectOnCompilesEveryStage) {
  const sim::Simulation s(setup());
  const std::set<std::string> expected{"elasticity+area_constraint+volume_constraint", "bending", "spread",
                                       "lattice+shear", "interpolate", "move"};
  EXPECT_EQ(names(s), expected);
}

// One case per physics effect: off, no stage computes it, every other effect is still
// computed, and the stages that never carried it keep their names.
class EffectOff : public ::testing::TestWithParam<sim::Effect> {};

TEST_P(EffectOff, RemovesExactlyItsStage) {
  const sim::Effect off = GetParam();
  const sim::Simulation all(setup()), without(setup({sim::effect_name(off)}));
  EXPECT_TRUE(computes(all, off));
  EXPECT_FALSE(computes(without, off)) << sim::effect_name(off);
  for (const sim::EffectInfo& i : sim::effect_table)
    if (i.effect != off && computes(all, i.effect)) {
      EXPECT_TRUE(computes(without, i.effect)) << i.name;
    }
  for (const sim::Stage& st : all.stages()) {
    if (sim::has(st.effects, off)) continue;
    EXPECT_TRUE(names(without).count(st.name)) << st.name << " lost with " << sim::effect_name(off);
  }
}

INSTANTIATE_TEST_SUITE_P(Physics, EffectOff,
                         ::testing::Values(sim::Effect::elasticity, sim::Effect::bending, sim::Effect::area_constraint,
                                           sim::Effect::volume_constraint, sim::Effect::shear),
                         [](const auto& p) { return std::string(sim::effect_name(p.param)); });

// Disabling a term is the term absent: the same motion, bit for bit, as a scene whose modulus is
// zero (no stage or part of one is left running on a zero modulus).
TEST(Pipeline, ADisabledTermMovesTheCellAsAnAbsentOne) {
  for (const auto& [effect, key] : {std::pair{"bending", "cell.bending=0"}, std::pair{"area_constraint", "cell.area_modulus=0"},
                                    std::pair{"volume_constraint", "cell.volume_modulus=0"}}) {
    sim::Simulation a(setup({effect}));
    sim::RunSetup z = scene::run_setup(scene::parse(all_on, "t.toml", {key}));
    sim::Simulation b(z);
    a.run(30);
    b.run(30);
    EXPECT_TRUE((a.positions().array() == b.positions().array()).all()) << effect;
  }
}

// The staged forces (begin, triangle terms, bending, finish) are Membrane::forces bit for bit.
TEST(Pipeline, StagedMembraneForcesEqualTheOnePass) {
  const sim::Simulation s(setup());
  membrane::MembraneParams p{membrane::Skalak{0.01, 10.0}};
  p.bending = {membrane::BendingModel::helfrich, 0.002, 0.0};
  p.k_area = 0.2;
  p.k_volume = 0.05;
  const membrane::Membrane m(s.cell().mesh, p);
  membrane::Points x = s.cell().mesh.nodes;
  for (Eigen::Index i = 0; i < x.cols(); ++i) x.col(i) *= 1.0 + 0.02 * std::sin(0.7 * i);  // deformed
  membrane::Points one, staged;
  m.forces(x, one);
  m.begin_forces(x);
  m.add_triangle_terms();
  m.add_bending();
  m.finish_forces(staged);
  ASSERT_EQ(one.cols(), staged.cols());
  EXPECT_TRUE((one.array() == staged.array()).all());
  EXPECT_GT(one.norm(), 0.0);
}

// Shear off: the walls rest and the fluid starts still, so a cell at its reference shape stays
// where it is (bending off too: with c0 = 0 the disc is not Helfrich's rest shape and would
// relax); with shear the cell moves.
TEST(Pipeline, ShearOffIsACellAtRestInStillFluid) {
  sim::Simulation still(setup({"shear", "bending"}));
  EXPECT_EQ(still.wall_speed(), 0.0);
  const membrane::Points x0 = still.positions();
  still.run(50);
  EXPECT_LT((still.positions() - x0).lpNorm<Eigen::Infinity>(), 1e-12);
  sim::Simulation sheared(setup({"bending"}));
  sheared.run(50);
  EXPECT_GT((sheared.positions() - x0).lpNorm<Eigen::Infinity>(), 1e-4);
}

// A live frame measures only what it shows (promise 3): those values are the full
// diagnostics' bit for bit, and what it leaves out (a pass over the lattice among them) is NaN,
// so a caller that reads them sees it was not measured instead of a plausible zero.
TEST(Pipeline, FrameDiagnosticsAreTheFullOnesWithoutTheLatticePass) {
  sim::Simulation s(setup());
  s.run(20);
  const sim::Diagnostics full = s.diagnostics(), frame = s.frame_diagnostics();
  EXPECT_EQ(frame.t_star, full.t_star);
  EXPECT_EQ(frame.section.D_xy, full.section.D_xy);
  EXPECT_EQ(frame.section.theta_deg, full.section.theta_deg);
  EXPECT_EQ(frame.marker_angle_deg, full.marker_angle_deg);
  EXPECT_EQ(frame.volume_rel, full.volume_rel);
  EXPECT_EQ(frame.area_rel, full.area_rel);
  EXPECT_GT(full.section.D_xy, 0.0);
  EXPECT_TRUE(std::isfinite(full.lattice_mass) && std::isfinite(full.energy.total()) && full.min_angle_deg > 0);
  EXPECT_TRUE(std::isnan(frame.lattice_mass));
  EXPECT_TRUE(std::isnan(frame.energy.total()));
  EXPECT_TRUE(std::isnan(frame.min_angle_deg));
  EXPECT_TRUE(std::isnan(frame.ellipsoid.D_xy));
}
