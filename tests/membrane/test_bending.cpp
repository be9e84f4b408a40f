// Dihedral bending: forces = -grad E, zero in its reference, curvature of the Evans-Fung dimple.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fd.hpp"
#include "membrane/bending.hpp"
#include "membrane/shapes.hpp"

using namespace rbcx::membrane;
using namespace rbcx::membrane::testing;

namespace {
Cell rbc(int level, double theta0 = 30.0) {
  CellSpec s;
  s.level = level;
  s.theta0_deg = theta0;
  return make_cell(s);
}
}  // namespace

TEST(Bending, DihedralAngleIsPositiveWhereConvex) {
  // A roof ridge along x with the wings bent down: convex seen from above.
  const double h = 0.3;
  const double th = dihedral_angle({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, -h});
  EXPECT_NEAR(th, std::atan2(h, 1.0), 1e-14);
  EXPECT_NEAR(dihedral_angle({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, h}), -std::atan2(h, 1.0), 1e-14);
}

TEST(Bending, ForcesAreMinusTheEnergyGradient) {
  const Cell c = rbc(3);
  const Points x = perturbed(c.mesh.nodes, 0.02);
  for (BendingReference r : {BendingReference::flat, BendingReference::shape}) {
    const Bending b(c.mesh, 0.05, r);
    Points f = Points::Zero(3, c.mesh.size());
    b.add_forces(x, f);
    const Points g = fd_forces(x, [&](const Points& y) { return b.energy(y); }, 1e-6);
    EXPECT_LT(relative_error(f, g), 1e-5);
  }
}

TEST(Bending, ZeroInTheReferenceShapeNoNetForceOrTorqueRigidInvariance) {
  const Cell c = rbc(3);
  const Bending shape(c.mesh, 0.05, BendingReference::shape);
  Points f = Points::Zero(3, c.mesh.size());
  // Zero up to the roundoff of 1 - cos(theta - theta0) summed over 1920 hinges.
  EXPECT_NEAR(shape.add_forces(c.mesh.nodes, f), 0.0, 1e-13);
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-14);

  const Points x = perturbed(c.mesh.nodes, 0.05, 3);
  f.setZero();
  const double E = shape.add_forces(x, f);
  EXPECT_LT(f.rowwise().sum().norm(), 1e-12 * f.norm());
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (int i = 0; i < c.mesh.size(); ++i) torque += Eigen::Vector3d(x.col(i)).cross(Eigen::Vector3d(f.col(i)));
  EXPECT_LT(torque.norm(), 1e-12 * f.norm());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 0.5, 2).normalized()).toRotationMatrix();
  EXPECT_NEAR(shape.energy((R * x).colwise() + Eigen::Vector3d(1, 2, 3)), E, 1e-12 * E);
}

TEST(Bending, MeanCurvatureAtTheDimpleCentre) {
  // Evans-Fung with R0 = 1: H = -(C2 - C0/2) = -1.899 at the dimple centre (reference notes 2).
  const Mesh s = icosphere(4);
  Mesh rbc_mesh{evans_fung(s.nodes, 1.0), s.triangles};
  const Bending b(rbc_mesh, 1.0, BendingReference::flat);
  const std::vector<double> H = b.mean_curvature(rbc_mesh.nodes);
  const int top = nearest_node(s.nodes, Eigen::Vector3d(0, 1, 0));
  const int bottom = nearest_node(s.nodes, Eigen::Vector3d(0, -1, 0));
  EXPECT_NEAR(H[top] / -1.899, 1.0, 0.05);
  EXPECT_NEAR(H[bottom] / -1.899, 1.0, 0.05);
  // And the rim is convex.
  EXPECT_GT(H[nearest_node(s.nodes, Eigen::Vector3d(1, 0, 0))], 0.0);
}

TEST(Bending, MeanCurvatureOfASphereIsOneOverR) {
  const Mesh s = icosphere(4);
  const Points x = 2.0 * s.nodes;
  const std::vector<double> H = Bending({x, s.triangles}, 1.0, BendingReference::flat).mean_curvature(x);
  std::vector<int> valence(H.size(), 0);
  for (const Triangle& t : s.triangles)
    for (int k : t) ++valence[k];
  double mean = 0.0;
  for (std::size_t i = 0; i < H.size(); ++i) {
    mean += H[i] / static_cast<double>(H.size());
    // Six-valent nodes: within 1%. The twelve five-valent ones (the icosahedron's vertices) are
    // a known defect of the one-third-area rule, 15% high at every level (measured 1.146/R).
    const double tol = valence[i] == 6 ? 0.01 : 0.16;
    EXPECT_NEAR(H[i], 0.5, 0.5 * tol) << "valence " << valence[i];
  }
  EXPECT_NEAR(mean, 0.5, 0.5 * 0.002);
}

TEST(Bending, SphereEnergyConvergesWithLevel) {
  double E[6];
  for (int l = 1; l <= 5; ++l) {
    const Mesh s = icosphere(l);
    E[l] = Bending(s, 1.0, BendingReference::flat).energy(s.nodes);
  }
  // Past the coarse levels the increments shrink (measured 25.9, 26.0, 26.0, 26.05 for levels 2-5).
  for (int l = 3; l <= 4; ++l) EXPECT_LT(std::abs(E[l + 1] - E[l]), std::abs(E[l] - E[l - 1])) << l;
  EXPECT_LT(std::abs(E[5] - E[4]) / E[5], 0.002);
  // With kb = 2 sqrt(3) kappa the sphere's energy is Helfrich's 8 pi kappa (the reference notes,
  // section 6.2, find the best coefficient 3.35 kappa on icospheres: 2 sqrt(3) / 3.35 = 1.034).
  EXPECT_NEAR(E[5] / (8.0 * M_PI), 2.0 * std::sqrt(3.0) / 3.35, 0.01);
}

TEST(Bending, RefusesNegativeModulus) { EXPECT_THROW(Bending(icosphere(1), -1.0, BendingReference::flat), std::invalid_argument); }
