// Area and volume penalties, and the assembled membrane with its energy budget and its one-pass
// triangle terms.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fd.hpp"
#include "membrane/membrane.hpp"
#include "membrane/shapes.hpp"

using namespace rbcx::membrane;
using namespace rbcx::membrane::testing;

namespace {
Cell rbc() {
  CellSpec s;
  s.level = 3;
  s.theta0_deg = 10.0;
  return make_cell(s);
}

// Forces and energies of the terms one by one, the way the per-term classes compute them.
Points per_term_forces(const Mesh& ref, const MembraneParams& p, const Points& x, EnergyBudget& e) {
  Points f = Points::Zero(3, x.cols());
  if (p.elastic) e.elastic = Elasticity(ref, p.law).add_forces(x, f);
  if (p.bending.kappa > 0) e.bending = make_bending(ref, p.bending)->add_forces(x, f);
  if (p.k_area > 0 || p.k_local_area > 0) e.area = AreaPenalty(ref, p.k_area, p.k_local_area).add_forces(x, f);
  if (p.k_volume > 0) e.volume = VolumePenalty(ref, p.k_volume).add_forces(x, f);
  return f;
}
}  // namespace

TEST(Penalties, ForcesAreMinusTheEnergyGradient) {
  const Cell c = rbc();
  const Points x = perturbed(c.mesh.nodes, 0.02);
  const AreaPenalty global(c.mesh, 3.0, 0.0), local(c.mesh, 0.0, 2.0);
  const VolumePenalty vol(c.mesh, 5.0);
  auto check = [&](auto&& energy, auto&& add) {
    Points f = Points::Zero(3, c.mesh.size());
    add(f);
    EXPECT_GT(f.norm(), 0.0);
    EXPECT_LT(relative_error(f, fd_forces(x, energy, 1e-6)), 1e-5);
  };
  check([&](const Points& y) { return global.global_energy(y); }, [&](Points& f) { global.add_forces(x, f); });
  check([&](const Points& y) { return local.local_energy(y); }, [&](Points& f) { local.add_forces(x, f); });
  check([&](const Points& y) { return vol.energy(y); }, [&](Points& f) { vol.add_forces(x, f); });
}

TEST(Penalties, ZeroInTheReferenceShape) {
  const Cell c = rbc();
  Points f = Points::Zero(3, c.mesh.size());
  EXPECT_EQ(AreaPenalty(c.mesh, 3.0, 2.0).add_forces(c.mesh.nodes, f), 0.0);
  EXPECT_EQ(VolumePenalty(c.mesh, 5.0).add_forces(c.mesh.nodes, f), 0.0);
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Membrane, AllTermsTogetherMatchTheGradientAndReportEachEnergy) {
  const Cell c = rbc();
  MembraneParams p;
  p.law = Skalak{1.0, 10.0};
  p.bending.kappa = 0.01;
  p.k_area = 2.0;
  p.k_local_area = 1.0;
  p.k_volume = 4.0;
  const Membrane m(c.mesh, p);
  const Points x = perturbed(c.mesh.nodes, 0.02, 5);
  Points f;
  const EnergyBudget e = m.forces(x, f);
  EXPECT_GT(e.elastic, 0.0);
  EXPECT_GT(e.bending, 0.0);
  EXPECT_GT(e.area, 0.0);
  EXPECT_GT(e.volume, 0.0);
  EXPECT_NEAR(m.energy(x).total(), e.total(), 1e-14);
  EXPECT_LT(relative_error(f, fd_forces(x, [&](const Points& y) { return m.energy(y).total(); }, 1e-6)), 1e-5);
  // Net force and torque of the whole membrane vanish.
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (int i = 0; i < c.mesh.size(); ++i) torque += Eigen::Vector3d(x.col(i)).cross(Eigen::Vector3d(f.col(i)));
  EXPECT_LT(f.rowwise().sum().norm(), 1e-12 * f.norm());
  EXPECT_LT(torque.norm(), 1e-12 * f.norm());
}

TEST(Membrane, TermsWithZeroModulusAreNotBuilt) {
  const Cell c = rbc();
  MembraneParams p;
  const Membrane bare(c.mesh, p);
  EXPECT_EQ(bare.bending(), nullptr);
  EXPECT_FALSE(bare.has_area_penalty());
  EXPECT_FALSE(bare.has_volume_penalty());
  p.bending.kappa = 0.1;
  p.k_volume = 1.0;
  const Membrane more(c.mesh, p);
  EXPECT_NE(more.bending(), nullptr);
  EXPECT_TRUE(more.has_volume_penalty());
  EXPECT_FALSE(more.has_area_penalty());
}

// Membrane::forces takes the triangle terms in one pass (membrane/triangle_terms.*): it must
// give what the per-term classes give, term by term.
TEST(Membrane, OnePassEqualsTheTermsOneByOne) {
  const Cell cell = rbc();
  const Points x = perturbed(cell.mesh.nodes, 0.05);
  std::vector<MembraneParams> cases;
  MembraneParams all{Skalak{1.0, 10.0}};
  all.bending.kappa = 0.01;
  all.k_area = 2.0;
  all.k_local_area = 0.5;
  all.k_volume = 3.0;
  cases.push_back(all);
  MembraneParams nh = all;
  nh.law = NeoHookean{1.0};
  cases.push_back(nh);
  MembraneParams only_penalties = all;  // the effect "elasticity" off
  only_penalties.elastic = false;
  cases.push_back(only_penalties);
  MembraneParams only_volume{Skalak{1.0, 1.0}};
  only_volume.elastic = false;
  only_volume.k_volume = 1.0;
  cases.push_back(only_volume);
  MembraneParams elastic_only{Skalak{1.0, 1.0}};
  cases.push_back(elastic_only);
  // The deformed-area weighting (elastic.hpp, ForceArea) in the vector lanes as in Elasticity.
  MembraneParams nh_deformed = nh;
  nh_deformed.law = NeoHookean{1.0, ForceArea::deformed};
  cases.push_back(nh_deformed);
  MembraneParams skalak_deformed = elastic_only;
  skalak_deformed.law = Skalak{1.0, 10.0, ForceArea::deformed};
  cases.push_back(skalak_deformed);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const MembraneParams& p = cases[c];
    EnergyBudget ref_e;
    const Points ref_f = per_term_forces(cell.mesh, p, x, ref_e);
    Points f;
    const EnergyBudget e = Membrane(cell.mesh, p).forces(x, f);
    EXPECT_LT(relative_error(f, ref_f), 1e-12) << "case " << c;
    EXPECT_NEAR(e.elastic, ref_e.elastic, 1e-12 * (1 + std::abs(ref_e.elastic))) << "case " << c;
    EXPECT_NEAR(e.bending, ref_e.bending, 1e-12 * (1 + std::abs(ref_e.bending))) << "case " << c;
    EXPECT_NEAR(e.area, ref_e.area, 1e-12 * (1 + std::abs(ref_e.area))) << "case " << c;
    EXPECT_NEAR(e.volume, ref_e.volume, 1e-12 * (1 + std::abs(ref_e.volume))) << "case " << c;
    EXPECT_GT(ref_f.norm(), 0.0);
  }
}

// A live change of the moduli (Membrane::retune): in place, the forces and energies bit for bit
// those of a membrane built afresh with the new moduli, in both bending models; a change that
// switches a term on or off, or changes the law, the bending model or c0, is refused and leaves
// the old moduli in force.
TEST(Membrane, RetuneInPlaceGivesAFreshMembranesForces) {
  const Cell cell = rbc();
  const Points x = perturbed(cell.mesh.nodes, 0.05);
  for (BendingModel model : {BendingModel::helfrich, BendingModel::dihedral}) {
    MembraneParams a{Skalak{1.0, 10.0}};
    a.bending = {model, 0.01, 0.3};
    a.k_area = 2.0;
    a.k_local_area = 0.5;
    a.k_volume = 3.0;
    MembraneParams b = a;  // G halved: every modulus over Es doubled, and bending changed
    b.law = Skalak{2.0, 10.0};
    b.bending.kappa = 0.037;
    b.k_area = 4.0;
    b.k_local_area = 1.0;
    b.k_volume = 6.0;
    Membrane m(cell.mesh, a);
    const long built = membranes_built();
    ASSERT_TRUE(m.retune(b));
    EXPECT_EQ(membranes_built(), built);
    Points f, g;
    const EnergyBudget e = m.forces(x, f), want = Membrane(cell.mesh, b).forces(x, g);
    EXPECT_EQ(f, g) << name(model);
    EXPECT_EQ(e.elastic, want.elastic);
    EXPECT_EQ(e.bending, want.bending);
    EXPECT_EQ(e.area, want.area);
    EXPECT_EQ(e.volume, want.volume);
    // Refused: each leaves b's moduli in force.
    std::vector<MembraneParams> refused(6, b);
    refused[0].law = NeoHookean{2.0};
    refused[1].bending.kappa = 0.0;
    refused[2].bending.model = model == BendingModel::helfrich ? BendingModel::dihedral : BendingModel::helfrich;
    refused[3].bending.c0 = 0.0;
    refused[4].k_volume = 0.0;
    refused[5].elastic = false;
    for (const MembraneParams& r : refused) EXPECT_FALSE(m.retune(r));
    Points h;
    m.forces(x, h);
    EXPECT_EQ(h, g);
  }
}
