// Flat-triangle elasticity: exact energies, exact tensions, forces = -grad E, invariances.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fd.hpp"
#include "membrane/elastic.hpp"
#include "membrane/shapes.hpp"

using namespace rbcx::membrane;
using namespace rbcx::membrane::testing;
using ::testing::HasSubstr;

namespace {
Mesh tetrahedron() {
  Mesh m;
  m.nodes.resize(3, 4);
  m.nodes << 0, 1, 0, 0,  //
      0, 0, 1, 0,         //
      0, 0, 0, 1;
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  return m;
}

// A flat unit square in the x-y plane, two triangles.
Mesh square() {
  Mesh m;
  m.nodes.resize(3, 4);
  m.nodes << 0, 1, 1, 0,  //
      0, 0, 1, 1,         //
      0, 0, 0, 0;
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// Cauchy tensions (force per deformed length) of the square stretched by (l1, l2): the force
// the right edge (x = l1) pulls with, over its length l2, and likewise for the top edge.
std::array<double, 2> patch_tensions(const ElasticLaw& law, double l1, double l2) {
  const Mesh ref = square();
  Points x = ref.nodes;
  x.row(0) *= l1;
  x.row(1) *= l2;
  Points f = Points::Zero(3, 4);
  Elasticity(ref, law).add_forces(x, f);
  return {-(f(0, 1) + f(0, 2)) / l2, -(f(1, 2) + f(1, 3)) / l1};
}

// Closed forms (reference notes, section 0 and 1.2).
double skalak_T1(double Es, double C, double l1, double l2) { return Es * skalak_tension(l1, l2, C); }
double neo_hookean_T1(double Es, double l1, double l2) {
  return Es / (3.0 * l1 * l2) * (l1 * l1 - 1.0 / (l1 * l1 * l2 * l2));
}

Cell rbc(int level) {
  CellSpec s;
  s.level = level;
  s.radius = 1.0;
  return make_cell(s);
}
}  // namespace

TEST(Elasticity, TetrahedronFixtureEnergy) {
  // Reference notes 6.1: vertex 3 moved to z = 1/sqrt(2), shear 1 and dilation 2 (Es = 1, C = 2).
  const Mesh ref = tetrahedron();
  Points x = ref.nodes;
  x(2, 3) = 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(Elasticity(ref, Skalak{1.0, 2.0}).energy(x), 0.0865562612162, 1e-10);
}

TEST(Elasticity, UniaxialAndEquibiaxialTensionsMatchClosedForms) {
  const double Es = 2.5;
  for (double C : {1.0, 10.0, 100.0})
    for (auto [l1, l2] : {std::pair{1.3, 1.0}, std::pair{1.1, 1.1}, std::pair{0.9, 1.05}, std::pair{1.6, 0.8}}) {
      const auto T = patch_tensions(Skalak{Es, C}, l1, l2);
      EXPECT_NEAR(T[0] / skalak_T1(Es, C, l1, l2), 1.0, 1e-12) << "C=" << C << " l=" << l1 << "," << l2;
      EXPECT_NEAR(T[1] / skalak_T1(Es, C, l2, l1), 1.0, 1e-12) << "C=" << C << " l=" << l1 << "," << l2;
    }
  for (auto [l1, l2] : {std::pair{1.3, 1.0}, std::pair{1.1, 1.1}, std::pair{1.6, 0.8}}) {
    const auto T = patch_tensions(NeoHookean{Es}, l1, l2);
    EXPECT_NEAR(T[0] / neo_hookean_T1(Es, l1, l2), 1.0, 1e-12);
    EXPECT_NEAR(T[1] / neo_hookean_T1(Es, l2, l1), 1.0, 1e-12);
  }
}

// The deformed-area weighting (cell.force_area = "deformed", as Basilisk's front tracking
// weights dW/dlambda by the triangle's present area): every tension is the law's times the area
// ratio l1 l2, exactly; in the reference shape nothing changes. Checked in closed form, like the
// law itself above, before any fluid sees it.
TEST(Elasticity, DeformedAreaWeightingScalesEachTensionByTheAreaRatio) {
  const double Es = 2.5;
  for (auto [l1, l2] : {std::pair{1.3, 1.0}, std::pair{1.1, 1.1}, std::pair{1.6, 0.8}, std::pair{0.9, 1.05}}) {
    const auto nh = patch_tensions(NeoHookean{Es, ForceArea::deformed}, l1, l2);
    EXPECT_NEAR(nh[0] / (l1 * l2 * neo_hookean_T1(Es, l1, l2)), 1.0, 1e-12) << l1 << "," << l2;
    EXPECT_NEAR(nh[1] / (l1 * l2 * neo_hookean_T1(Es, l2, l1)), 1.0, 1e-12) << l1 << "," << l2;
    const auto sk = patch_tensions(Skalak{Es, 10.0, ForceArea::deformed}, l1, l2);
    EXPECT_NEAR(sk[0] / (l1 * l2 * skalak_T1(Es, 10.0, l1, l2)), 1.0, 1e-12) << l1 << "," << l2;
  }
  // make_law passes the choice on; the default is the energy's gradient.
  EXPECT_EQ(force_area(make_law("neo-hookean", 1.0, 1.0, ForceArea::deformed)), ForceArea::deformed);
  EXPECT_EQ(force_area(make_law("skalak", 1.0, 1.0)), ForceArea::reference);
}

// Weighted per triangle, the forces still sum to no net force or torque (each triangle's share
// is a rotation-invariant gradient times a number), but they are no longer -grad E: the option
// is a different model, not a different discretisation of the same one.
TEST(Elasticity, DeformedAreaWeightingKeepsBalanceButIsNoGradient) {
  const Cell c = rbc(3);
  const Points x = perturbed(c.mesh.nodes, 0.05, 11);
  const Elasticity el(c.mesh, NeoHookean{1.0, ForceArea::deformed});
  Points f = Points::Zero(3, c.mesh.size());
  el.add_forces(x, f);
  EXPECT_LT(f.rowwise().sum().norm(), 1e-12 * f.norm());
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (int i = 0; i < c.mesh.size(); ++i) torque += Eigen::Vector3d(x.col(i)).cross(Eigen::Vector3d(f.col(i)));
  EXPECT_LT(torque.norm(), 1e-12 * f.norm());
  const Points g = fd_forces(x, [&](const Points& y) { return el.energy(y); }, 1e-6);
  EXPECT_GT(relative_error(f, g), 1e-3);
  Points f0 = Points::Zero(3, c.mesh.size());
  Elasticity(c.mesh, NeoHookean{1.0, ForceArea::deformed}).add_forces(c.mesh.nodes, f0);
  EXPECT_LT(f0.cwiseAbs().maxCoeff(), 1e-14);
}

// Compressed equally in both directions, the Skalak patch's tension (from its nodal forces) has a
// minimum, the law's compressive limit: -1.43 Es at C = 10 (l = 0.740), -6.56 Es at C = 50.
// Past it a region shrinks with less force (issue 15: why swinging cells without bending fold).
TEST(Elasticity, SkalakCompressionHasALimit) {
  for (double C : {10.0, 50.0}) {
    double lowest = 0.0, at = 1.0;
    for (double l = 0.30; l <= 1.0; l += 0.0005) {
      const double T = patch_tensions(make_law("skalak", 1.0, C), l, l)[0];
      if (T < lowest) lowest = T, at = l;
    }
    EXPECT_NEAR(lowest, skalak_compressive_limit(C), 1e-5) << "C = " << C;
    EXPECT_NEAR(at, std::pow((C - 1.0) / (3.0 * C), 0.25), 1e-3) << "C = " << C;
  }
  EXPECT_NEAR(skalak_compressive_limit(10.0), -1.4288, 1e-4);
}

TEST(Elasticity, SmallStrainModuliAreEsOverThreeAndEsOnePlusTwoCOverThree) {
  // The factor-3 convention (reference notes, section 0): Gs = Es/3, Ks = Es (1 + 2C)/3.
  const double Es = 1.0, C = 4.0, e = 1e-6;
  const auto shear = patch_tensions(Skalak{Es, C}, 1.0 + e, 1.0 - e);  // pure shear: T1 = 2 Gs e
  EXPECT_NEAR(shear[0] / (2.0 * e), Es / 3.0, 1e-5);
  const auto bi = patch_tensions(Skalak{Es, C}, 1.0 + e, 1.0 + e);  // area strain 2e: T = Ks 2e
  EXPECT_NEAR(bi[0] / (2.0 * e), Es * (1.0 + 2.0 * C) / 3.0, 1e-4);
}

TEST(Elasticity, LargeCKeepsTheAreaNearlyFixed) {
  // Equibiaxial tension T = 0.05 Es: solve for the stretch by bisection on the FEM tension.
  auto area_strain = [](double C) {
    double lo = 1.0, hi = 1.5;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (patch_tensions(Skalak{1.0, C}, mid, mid)[0] < 0.05 ? lo : hi) = mid;
    }
    return lo * lo - 1.0;
  };
  const double a1 = area_strain(1.0), a100 = area_strain(100.0);
  EXPECT_LT(a100, 0.05 * 3.0 / 201.0 * 1.01);  // linear theory T = Ks alpha, Ks = Es (1+2C)/3
  EXPECT_GT(a1 / a100, 50.0);
}

TEST(Elasticity, ZeroEnergyAndForceInTheReferenceShape) {
  const Cell c = rbc(3);
  for (const ElasticLaw& law : {ElasticLaw{Skalak{1.0, 10.0}}, ElasticLaw{NeoHookean{1.0}}}) {
    const Elasticity el(c.mesh, law);
    Points f = Points::Zero(3, c.mesh.size());
    EXPECT_NEAR(el.add_forces(c.mesh.nodes, f), 0.0, 1e-15);
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(Elasticity, ForcesAreMinusTheEnergyGradient) {
  const Cell c = rbc(3);
  const Points x = perturbed(c.mesh.nodes, 0.02);
  for (const ElasticLaw& law : {ElasticLaw{Skalak{1.0, 1.0}}, ElasticLaw{Skalak{1.0, 50.0}}, ElasticLaw{NeoHookean{1.0}}}) {
    const Elasticity el(c.mesh, law);
    Points f = Points::Zero(3, c.mesh.size());
    el.add_forces(x, f);
    const Points g = fd_forces(x, [&](const Points& y) { return el.energy(y); }, 1e-6);
    EXPECT_LT(relative_error(f, g), 1e-5) << law_name(law);
  }
}

TEST(Elasticity, NoNetForceOrTorqueAndRigidMotionInvariance) {
  const Cell c = rbc(3);
  const Points x = perturbed(c.mesh.nodes, 0.05, 11);
  const Elasticity el(c.mesh, Skalak{1.0, 10.0});
  Points f = Points::Zero(3, c.mesh.size());
  const double E = el.add_forces(x, f);
  EXPECT_GT(E, 1e-4);
  EXPECT_LT(f.rowwise().sum().norm(), 1e-12 * f.norm());
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (int i = 0; i < c.mesh.size(); ++i) torque += Eigen::Vector3d(x.col(i)).cross(Eigen::Vector3d(f.col(i)));
  EXPECT_LT(torque.norm(), 1e-12 * f.norm());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Points moved = (R * x).colwise() + Eigen::Vector3d(0.3, -4.0, 2.0);
  EXPECT_NEAR(el.energy(moved), E, 1e-12 * E);
}

TEST(Elasticity, RefusesBadLaws) {
  auto refusal = [](const char* n, double Es, double C) -> std::string {
    try {
      make_law(n, Es, C);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(refusal("hooke", 1.0, 1.0), HasSubstr("allowed: \"skalak\", \"neo-hookean\""));
  EXPECT_THAT(refusal("skalak", 0.0, 1.0), HasSubstr("Es must be a positive"));
  EXPECT_THAT(refusal("skalak", 1.0, -1.0), HasSubstr("cell.C"));
  EXPECT_EQ(refusal("neo-hookean", 1.0, 0.0), "");
}
