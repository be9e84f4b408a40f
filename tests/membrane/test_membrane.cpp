// The assembled membrane (Membrane::forces): the triangle terms in one pass must give what the
// per-term classes give, term by term (the gradient of the total is checked in
// test_penalties.cpp).
#include <gtest/gtest.h>

#include "fd.hpp"
#include "membrane/membrane.hpp"
#include "membrane/shapes.hpp"

using namespace rbcx::membrane;
using namespace rbcx::membrane::testing;

namespace {
Cell level3() {
  CellSpec s;
  s.level = 3;
  return make_cell(s);
}

// Forces and energies of the terms one by one, the way the per-term classes compute them.
Points per_term_forces(const Mesh& ref, const MembraneParams& p, const Points& x, EnergyBudget& e) {
  Points f = Points::Zero(3, x.cols());
  if (p.elastic) e.elastic = Elasticity(ref, p.law).add_forces(x, f);
  if (p.kappa > 0) e.bending = Bending(ref, p.kappa, p.bending_reference).add_forces(x, f);
  if (p.k_area > 0 || p.k_local_area > 0) e.area = AreaPenalty(ref, p.k_area, p.k_local_area).add_forces(x, f);
  if (p.k_volume > 0) e.volume = VolumePenalty(ref, p.k_volume).add_forces(x, f);
  return f;
}
}  // namespace

TEST(Membrane, OnePassEqualsTheTermsOneByOne) {
  const Cell cell = level3();
  const Points x = perturbed(cell.mesh.nodes, 0.05);
  std::vector<MembraneParams> cases;
  MembraneParams all{Skalak{1.0, 10.0}};
  all.kappa = 0.01;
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
