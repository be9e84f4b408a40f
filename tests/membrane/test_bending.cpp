// Both bending models through the one interface: forces = -grad E, no net force or torque,
// rigid-motion invariance, the discrete mean curvature of a sphere and of the Evans-Fung dimple.
// Their agreement with Helfrich's continuum energy is in test_bending_modes.cpp.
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

class EachModel : public ::testing::TestWithParam<BendingModel> {
 protected:
  std::unique_ptr<Bending> make(const Mesh& m, double kappa, double c0 = 0.0) const {
    return make_bending(m, {GetParam(), kappa, c0});
  }
};
}  // namespace

TEST(Bending, DihedralAngleIsPositiveWhereConvex) {
  // A roof ridge along x with the wings bent down: convex seen from above.
  const double h = 0.3;
  const double th = dihedral_angle({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, -h});
  EXPECT_NEAR(th, std::atan2(h, 1.0), 1e-14);
  EXPECT_NEAR(dihedral_angle({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, h}), -std::atan2(h, 1.0), 1e-14);
}

TEST(Bending, ModelNamesRoundTripAndUnknownNamesSayWhatIsAllowed) {
  for (const auto& m : bending_models) EXPECT_EQ(parse_bending_model(m.name), m.value);
  try {
    parse_bending_model("kantor");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"helfrich\", \"dihedral\""), std::string::npos) << e.what();
  }
}

TEST_P(EachModel, ForcesAreMinusTheEnergyGradient) {
  const Cell c = rbc(3);
  const Points x = perturbed(c.mesh.nodes, 0.02);
  for (double c0 : {0.0, -1.5}) {
    const auto b = make(c.mesh, 0.05, c0);
    Points f = Points::Zero(3, c.mesh.size());
    const double E = b->add_forces(x, f);
    EXPECT_NEAR(E, b->energy(x), 1e-14 * std::abs(E));
    const Points g = fd_forces(x, [&](const Points& y) { return b->energy(y); }, 1e-6);
    EXPECT_LT(relative_error(f, g), 1e-5) << "c0 = " << c0;
  }
}

TEST_P(EachModel, NoNetForceOrTorqueAndRigidInvariance) {
  const Cell c = rbc(3);
  const auto b = make(c.mesh, 0.05, 0.7);
  const Points x = perturbed(c.mesh.nodes, 0.05, 3);
  Points f = Points::Zero(3, c.mesh.size());
  const double E = b->add_forces(x, f);
  EXPECT_LT(f.rowwise().sum().norm(), 1e-12 * f.norm());
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (int i = 0; i < c.mesh.size(); ++i) torque += Eigen::Vector3d(x.col(i)).cross(Eigen::Vector3d(f.col(i)));
  EXPECT_LT(torque.norm(), 1e-12 * f.norm());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 0.5, 2).normalized()).toRotationMatrix();
  EXPECT_NEAR(b->energy((R * x).colwise() + Eigen::Vector3d(1, 2, 3)), E, 1e-12 * E);
}

TEST_P(EachModel, MeanCurvatureAtTheDimpleCentre) {
  // Evans-Fung with R0 = 1: H = -(C2 - C0/2) = -1.899 at the dimple centre (reference notes 2).
  const Mesh s = icosphere(4);
  Mesh rbc_mesh{evans_fung(s.nodes, 1.0), s.triangles};
  const std::vector<double> H = make(rbc_mesh, 1.0)->mean_curvature(rbc_mesh.nodes);
  const int top = nearest_node(s.nodes, Eigen::Vector3d(0, 1, 0));
  const int bottom = nearest_node(s.nodes, Eigen::Vector3d(0, -1, 0));
  EXPECT_NEAR(H[top] / -1.899, 1.0, 0.05);
  EXPECT_NEAR(H[bottom] / -1.899, 1.0, 0.05);
  // And the rim is convex.
  EXPECT_GT(H[nearest_node(s.nodes, Eigen::Vector3d(1, 0, 0))], 0.0);
}

TEST_P(EachModel, MeanCurvatureOfASphereIsOneOverR) {
  const Mesh s = icosphere(4);
  const Points x = 2.0 * s.nodes;
  const std::vector<double> H = make({x, s.triangles}, 1.0)->mean_curvature(x);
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

TEST_P(EachModel, RefusesNegativeModulus) { EXPECT_THROW(make(icosphere(1), -1.0), std::invalid_argument); }

INSTANTIATE_TEST_SUITE_P(Model, EachModel, ::testing::Values(BendingModel::helfrich, BendingModel::dihedral),
                         [](const auto& p) { return std::string(name(p.param)); });
