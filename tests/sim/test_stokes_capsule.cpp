// The Stokes boundary-integral capsule (stokes_capsule.hpp), checked on its own against exact
// Stokes results before it serves as the lattice's like-with-like reference (issue 14).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "stokes_capsule.hpp"

using namespace rbcx;
using rbcx::stokes::StokesCapsule;
using rbcx::stokes::unit_sphere;

namespace {
// Each node's third of its triangles' area.
Eigen::VectorXd node_areas(const membrane::Mesh& m) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(m.size());
  for (const auto& t : m.triangles) {
    const double At = 0.5 * (m.nodes.col(t[1]) - m.nodes.col(t[0])).cross(m.nodes.col(t[2]) - m.nodes.col(t[0])).norm();
    for (int k = 0; k < 3; ++k) a[t[k]] += At / 3.0;
  }
  return a;
}

// The disturbance velocity (u minus the shear) of a sphere whose every node carries load q A_j.
membrane::Points disturbance(const StokesCapsule& bi, const membrane::Mesh& m, const membrane::Points& q) {
  membrane::Points F = q;
  const Eigen::VectorXd a = node_areas(m);
  for (int i = 0; i < m.size(); ++i) F.col(i) *= a[i];
  membrane::Points u = bi.velocity(m.nodes, F);
  u.row(0) -= m.nodes.row(1);
  return u;
}
}  // namespace

// A uniform load q on a sphere is the traction of Stokes drag: it translates rigidly at
// U = 2 a q / (3 mu) (total force 4 pi a^2 q = 6 pi mu a U). The error is the flat mesh's and
// the quadrature's, so it must shrink from level 3 to 4. The 1% is set from the mesh, not from a
// run: the level-3 polyhedron of the sphere's volume departs from the sphere by about 0.3% in
// radius (its nodes sit at 1.0029 a) and 0.1% in area.
TEST(StokesCapsule, UniformLoadTranslatesAsStokesDrag) {
  double err[2];
  for (int level : {3, 4}) {
    const membrane::Mesh m = unit_sphere(level);
    const StokesCapsule bi(m, membrane::NeoHookean{1.0});
    membrane::Points q = membrane::Points::Zero(3, m.size());
    q.row(0).setOnes();
    const membrane::Points u = disturbance(bi, m, q);
    err[level - 3] = ((u.row(0).array() - 2.0 / 3.0).abs().maxCoeff()) / (2.0 / 3.0);
    EXPECT_LT(err[level - 3], 0.01) << "level " << level;
    EXPECT_LT(u.row(1).cwiseAbs().maxCoeff(), 0.01 * 2.0 / 3.0);
    EXPECT_LT(u.row(2).cwiseAbs().maxCoeff(), 0.01 * 2.0 / 3.0);
  }
  EXPECT_LT(err[1], err[0]);
}

// A uniform pressure (load along the normal) on a sphere moves no fluid: the single layer of the
// normal vanishes on and inside a sphere.
TEST(StokesCapsule, UniformPressureMovesNothing) {
  const membrane::Mesh m = unit_sphere(3);
  const StokesCapsule bi(m, membrane::NeoHookean{1.0});
  membrane::Points n = m.nodes;
  n.colwise().normalize();
  const membrane::Points u = disturbance(bi, m, n);
  EXPECT_LT(u.cwiseAbs().maxCoeff(), 0.01 * 2.0 / 3.0);
}
