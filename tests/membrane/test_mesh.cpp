// Icosphere meshes and the cell shapes built on them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <set>

#include "membrane/mesh.hpp"
#include "membrane/shapes.hpp"

using namespace rbcx::membrane;
using ::testing::HasSubstr;

TEST(Icosphere, NodeAndTriangleCountsPerLevel) {
  const int nodes[] = {12, 42, 162, 642, 2562, 10242};
  const int tris[] = {20, 80, 320, 1280, 5120, 20480};
  for (int l = 0; l <= 5; ++l) {
    const Mesh m = icosphere(l);
    EXPECT_EQ(m.size(), nodes[l]);
    EXPECT_EQ(icosphere_nodes(l), nodes[l]);
    EXPECT_EQ(static_cast<int>(m.triangles.size()), tris[l]);
  }
}

TEST(Icosphere, ClosedOutwardOrientedAndOnTheUnitSphere) {
  for (int l = 0; l <= 4; ++l) {
    const Mesh m = icosphere(l);
    // Every directed edge appears once and its reverse once: closed and consistently oriented.
    std::set<std::pair<int, int>> edges;
    for (const Triangle& t : m.triangles)
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(edges.insert({t[k], t[(k + 1) % 3]}).second);
    for (const auto& [a, b] : edges) EXPECT_TRUE(edges.count({b, a}));
    EXPECT_EQ(quality(m.nodes, m.triangles).inverted, 0);
    EXPECT_GT(volume(m.nodes, m.triangles), 0.0);
    EXPECT_NEAR((m.nodes.colwise().norm().array() - 1.0).abs().maxCoeff(), 0.0, 1e-14);
    // The discrete volume and area approach the sphere's from below.
    EXPECT_LT(volume(m.nodes, m.triangles), 4.0 * M_PI / 3.0);
    EXPECT_LT(area(m.nodes, m.triangles), 4.0 * M_PI);
  }
  // The volume deficit of the inscribed polyhedron falls as edge^2: by 4 per level.
  auto deficit = [](int l) {
    const Mesh m = icosphere(l);
    return 4.0 * M_PI / 3.0 - volume(m.nodes, m.triangles);
  };
  EXPECT_NEAR(deficit(4) / deficit(5), 4.0, 0.05);
}

TEST(Icosphere, AxisPointsAreNodesAtEveryLevelFromOne) {
  for (int l = 1; l <= 5; ++l) {
    const Mesh m = icosphere(l);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, -1)})
      EXPECT_LT((m.nodes.col(nearest_node(m.nodes, p)) - p).norm(), 1e-14) << "level " << l;
  }
}

TEST(Icosphere, QualityAndEdgeLengths) {
  // Radial projection distorts the sub-triangles a little, the same at every level: measured
  // smallest angle 54.0 deg and edge spread 1.195 at level 5.
  // Mean edge / R from the reference notes (section 7): 0.301, 0.151, 0.075, 0.038 at levels 2-5.
  const double mean_edge[] = {0, 0, 0.301, 0.151, 0.075, 0.038};
  for (int l = 0; l <= 5; ++l) {
    const Mesh m = icosphere(l);
    const MeshQuality q = quality(m.nodes, m.triangles);
    EXPECT_GT(q.min_angle_deg, 54.0) << l;
    EXPECT_LT(q.edge_spread, 1.2) << l;
    if (l >= 2) {
      EXPECT_NEAR(q.mean_edge / mean_edge[l], 1.0, 0.01) << l;  // the notes give 2-3 digits
    }
  }
}

TEST(Cell, BiconcaveMeshQuality) {
  // The Evans-Fung map squeezes the rim: measured smallest angle 31.4 deg, spread 2.30 (level 5).
  for (int l = 1; l <= 5; ++l) {
    CellSpec s;
    s.level = l;
    const Cell c = make_cell(s);
    const MeshQuality q = quality(c.mesh.nodes, c.mesh.triangles);
    EXPECT_GT(q.min_angle_deg, 31.0) << l;
    EXPECT_LT(q.edge_spread, 2.31) << l;
    EXPECT_EQ(q.inverted, 0) << l;
  }
}

TEST(Icosphere, RefusesLevelsOutsideZeroToFive) {
  for (int l : {-1, 6}) {
    try {
      icosphere(l);
      FAIL() << l;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("0..5"));
    }
  }
}

TEST(EvansFung, VolumeAreaAndRadiiAtTheReferenceDiscRadius) {
  // R0 = 3.91 um: V = 94.1 um^3, A = 134.1 um^2 (reference notes, section 2; Evans & Fung 1972).
  const double R0 = 3.91;
  const struct {
    int level;
    double tol;
  } cases[] = {{3, 0.01}, {4, 0.003}};
  for (const auto& c : cases) {
    const Mesh s = icosphere(c.level);
    const Points x = evans_fung(s.nodes, R0);
    EXPECT_NEAR(volume(x, s.triangles) / 94.1, 1.0, c.tol) << "level " << c.level;
    EXPECT_NEAR(area(x, s.triangles) / 134.1, 1.0, c.tol) << "level " << c.level;
  }
  const Mesh s = icosphere(4);
  const double R = std::cbrt(3.0 * volume(evans_fung(s.nodes, R0), s.triangles) / (4.0 * M_PI));
  EXPECT_NEAR(R0 / R, 1.386, 0.005);
}

TEST(Cell, ScaledToTheVolumeEquivalentRadius) {
  for (Shape shape : {Shape::sphere, Shape::biconcave, Shape::spheroid}) {
    CellSpec s;
    s.shape = shape;
    s.level = 3;
    s.radius = 6.5;
    const Cell c = make_cell(s);
    EXPECT_NEAR(std::cbrt(3.0 * volume(c.mesh.nodes, c.mesh.triangles) / (4.0 * M_PI)), 6.5, 1e-12) << name(shape);
    EXPECT_NEAR(c.mesh.nodes.rowwise().mean().norm(), 0.0, 1e-12);
  }
}

TEST(Cell, Theta0InclinesTheLongAxisAndKeepsTheSymmetryAxisInTheShearPlane) {
  for (double th : {0.0, 45.0, 90.0}) {
    CellSpec s;
    s.level = 3;
    s.theta0_deg = th;
    const Cell c = make_cell(s);
    // The marker sits on the rim in the shear plane, along the long axis at theta0.
    const Eigen::Vector3d m = c.mesh.nodes.col(c.marker);
    EXPECT_NEAR(m.z(), 0.0, 1e-12);
    EXPECT_NEAR(std::atan2(m.y(), m.x()) * 180.0 / M_PI, th, 1e-9);
    // It is the farthest node from the centre (a rim point of the disc).
    EXPECT_NEAR(m.norm(), c.mesh.nodes.colwise().norm().maxCoeff(), 1e-12);
    // The thinnest direction (symmetry axis) is perpendicular to the marker, in the shear plane.
    const Eigen::Vector3d axis(-std::sin(th * M_PI / 180.0), std::cos(th * M_PI / 180.0), 0.0);
    const double half_thickness = (axis.transpose() * c.mesh.nodes).cwiseAbs().maxCoeff();
    // Evans-Fung: maximum thickness 2.566 um at R0 = 3.91 um (reference notes, section 2).
    EXPECT_NEAR(half_thickness / m.norm(), 0.5 * 2.566 / 3.91, 0.01);
  }
}

TEST(Cell, MarkerIsTheSameMaterialPointAtEveryLevel) {
  for (int l = 1; l <= 5; ++l) {
    CellSpec s;
    s.level = l;
    s.theta0_deg = 0.0;
    const Cell c = make_cell(s);
    const Mesh sphere = icosphere(l);
    EXPECT_LT((sphere.nodes.col(c.marker) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-14);
  }
}

TEST(Cell, RefusesBadInput) {
  auto refusal = [](CellSpec s) -> std::string {
    try {
      make_cell(s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  CellSpec s;
  s.level = 6;
  EXPECT_THAT(refusal(s), HasSubstr("mesh_level must be 0..5"));
  s = CellSpec{};
  s.radius = 0.0;
  EXPECT_THAT(refusal(s), HasSubstr("radius must be a positive"));
  s = CellSpec{};
  s.shape = Shape::spheroid;
  s.aspect = 1.5;
  EXPECT_THAT(refusal(s), HasSubstr("(0, 1]"));
  EXPECT_THROW(parse_shape("cube"), std::invalid_argument);
  try {
    parse_shape("cube");
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("\"biconcave\", \"sphere\", \"spheroid\""));
  }
}
