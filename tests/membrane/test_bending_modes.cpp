// The bending models against Helfrich's continuum energy E = kappa/2 int (2H - c0)^2 dA, without
// any fluid (issue 14): shape modes of a sphere, the sphere's equilibrium and its pressure under
// a spontaneous curvature, and the Evans-Fung disc's mean curvature and normal force density
// along its profile against the exact curves of the analytic shape.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>

#include "membrane/bending.hpp"
#include "membrane/shapes.hpp"

using namespace rbcx::membrane;

namespace {

// Normalised axisymmetric spherical harmonic Y_l0(cos theta) = sqrt((2l+1)/4pi) P_l, l = 2..4.
double Y(int l, double c) {
  const double P = l == 2 ? 0.5 * (3 * c * c - 1) : l == 3 ? 0.5 * (5 * c * c * c - 3 * c)
                                                            : (35 * c * c * c * c - 30 * c * c + 3) / 8.0;
  return std::sqrt((2 * l + 1) / (4 * M_PI)) * P;
}

// The icosphere of radius a with r = a (1 + eps Y_l0) about z.
Points mode(const Mesh& unit, double a, int l, double eps) {
  Points x = unit.nodes;
  for (Eigen::Index i = 0; i < x.cols(); ++i) x.col(i) *= a * (1.0 + eps * Y(l, unit.nodes(2, i)));
  return x;
}

// E = E0 + c eps^2 + O(eps^4): c from the second difference, in units of kappa.
double mode_coefficient(BendingModel model, int level, int l) {
  const Mesh s = icosphere(level);
  const double a = 1.3, eps = 1e-3;
  const auto b = make_bending(s, {model, 1.0, 0.0});
  const double E0 = b->energy(mode(s, a, l, 0.0));
  return (b->energy(mode(s, a, l, eps)) + b->energy(mode(s, a, l, -eps)) - 2.0 * E0) / (2.0 * eps * eps);
}

// Helfrich: with c0 = 0 the sphere is a critical point of E (Willmore), and the second variation
// of r = a (1 + eps Y_l) is (kappa/2)(l-1) l (l+1)(l+2) eps^2, independent of a.
double helfrich_mode(int l) { return 0.5 * (l - 1) * l * (l + 1) * (l + 2); }

// Outward normal force density F_i . n_i / A_i at every node (n_i the area-weighted normal,
// A_i a third of the adjacent triangles' area).
std::vector<double> normal_force_density(const Bending& b, const Points& x, const std::vector<Triangle>& tri) {
  Points f = Points::Zero(3, x.cols()), n = Points::Zero(3, x.cols());
  std::vector<double> A(x.cols(), 0.0), fn(x.cols());
  b.add_forces(x, f);
  for (const Triangle& t : tri) {
    const Eigen::Vector3d an = (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0]));
    for (int k : t) {
      n.col(k) += an;
      A[k] += an.norm() / 6.0;
    }
  }
  for (Eigen::Index i = 0; i < x.cols(); ++i) fn[i] = f.col(i).dot(n.col(i).normalized()) / A[i];
  return fn;
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double e : v) s += e * e;
  return std::sqrt(s / static_cast<double>(v.size()));
}

// The Evans-Fung surface with R0 = 1 as a surface of revolution h(r) (upper half), and its exact
// curvatures (positive where convex, outward normal): meridional c_m = -h'' / (1 + h'^2)^(3/2),
// azimuthal c_a = -h' / (r sqrt(1 + h'^2)), H = (c_m + c_a)/2, K = c_m c_a.
struct EvansFung {
  static constexpr double C0 = evans_fung_c0, C2 = evans_fung_c2, C4 = evans_fung_c4;
  static double slope(double r) {  // h'
    const double q = r * r, s = std::sqrt(1 - q), P = C0 + C2 * q + C4 * q * q, dP = C2 + 2 * C4 * q;
    return 0.5 * (-r / s * P + s * dP * 2 * r);
  }
  static double curvature(double r) {  // h''
    const double q = r * r, s = std::sqrt(1 - q), P = C0 + C2 * q + C4 * q * q, dP = C2 + 2 * C4 * q;
    return 0.5 * (-P / (s * s * s) - 4 * r * r / s * dP + s * (2 * dP + 8 * C4 * q));
  }
  static double H(double r) {
    const double hp = slope(r), w = 1 + hp * hp;
    return -0.5 * (curvature(r) / std::pow(w, 1.5) + hp / (r * std::sqrt(w)));
  }
  static double K(double r) {
    const double hp = slope(r), w = 1 + hp * hp;
    return curvature(r) / std::pow(w, 1.5) * hp / (r * std::sqrt(w));
  }
  // Helfrich's normal force density with c0 = 0 (reference notes 6.2, kappa = 1):
  // f_n = 2 [Lap_s H + 2 H (H^2 - K)], Lap_s H = 1/(r g) d/dr (r/g dH/dr), g = sqrt(1 + h'^2),
  // the derivatives of the analytic H by central differences (truncation ~1e-6 here).
  static double force(double r) {
    auto d = [](const std::function<double(double)>& f, double x, double e) { return (f(x + e) - f(x - e)) / (2 * e); };
    auto g = [](double x) { return std::sqrt(1 + slope(x) * slope(x)); };
    auto flux = [&](double x) { return x / g(x) * d(H, x, 1e-4); };
    const double lap = d(flux, r, 1e-3) / (r * g(r));
    return 2.0 * (lap + 2.0 * H(r) * (H(r) * H(r) - K(r)));
  }
  // At the pole (r -> 0) the same limits, from f(r) = f0 + f2 r^2 + ... at two small r.
  static double at_pole(double (*f)(double)) { return (4.0 * f(0.02) - f(0.04)) / 3.0; }
};

}  // namespace

TEST(BendingModes, HelfrichSphereModesMatchTheContinuumAndConverge) {
  for (int l = 2; l <= 4; ++l) {
    double err[6];
    for (int level = 2; level <= 5; ++level) {
      err[level] = mode_coefficient(BendingModel::helfrich, level, l) / helfrich_mode(l) - 1.0;
      char key[32];
      std::snprintf(key, sizeof key, "l%d_level%d", l, level);
      RecordProperty(key, std::to_string(err[level]));
    }
    if (l <= 3) {
      EXPECT_LT(std::abs(err[4]), 0.02) << "l = " << l;
    }
    EXPECT_LT(std::abs(err[5]), std::abs(err[3])) << "l = " << l;
    EXPECT_LT(std::abs(err[5]), 0.02) << "l = " << l;
  }
}

TEST(BendingModes, DihedralCalibrationGivesHelfrichsModes) {
  // kb = 4 kappa / sqrt 3 (dihedral.hpp): the same modes within the Helfrich operator's 2%.
  for (int l = 2; l <= 3; ++l)
    EXPECT_NEAR(mode_coefficient(BendingModel::dihedral, 4, l) / helfrich_mode(l), 1.0, 0.02) << "l = " << l;
}

// The unit icosphere moved to x + W Y n + p grad_s Y (Y = Y20 about z): the l = 2 displacement
// of the small-deformation theory of a capsule (reference notes 1.1), W normal, p tangential.
Points normal_and_tangential(const Mesh& u, double W, double p) {
  const double c = std::sqrt(5.0 / (4.0 * M_PI));
  Points x = u.nodes;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Eigen::Vector3d n = u.nodes.col(i);
    const double z = n.z();
    // grad_s Y20 = dY/dtheta e_theta = -3 c z sin(theta) e_theta = -3 c z (z x, z y, -(x^2 + y^2)).
    const Eigen::Vector3d grad = -3.0 * c * z * Eigen::Vector3d(z * n.x(), z * n.y(), -(n.x() * n.x() + n.y() * n.y()));
    x.col(i) = n + W * c * 0.5 * (3 * z * z - 1) * n + p * grad;
  }
  return x;
}

// Second derivatives of E(W, p) at 0 (kappa = 1, a = 1).
Eigen::Vector3d mode_hessian(BendingModel model, int level) {
  const Mesh u = icosphere(level);
  const auto b = make_bending(u, {model, 1.0, 0.0});
  const double e = 1e-3;
  auto E = [&](double W, double p) { return b->energy(normal_and_tangential(u, W, p)); };
  const double E0 = E(0, 0);
  return {(E(e, 0) + E(-e, 0) - 2 * E0) / (e * e),
          (E(e, e) - E(e, -e) - E(-e, e) + E(-e, -e)) / (4 * e * e),
          (E(0, e) + E(0, -e) - 2 * E0) / (e * e)};
}

TEST(BendingModes, TangentialMotionCostsNoBendingEnergy) {
  // Helfrich: sliding the membrane along itself is no bending (to first order a tangential
  // displacement keeps the surface; its second-order normal part costs nothing at a critical
  // point of E): d2E/dW2 = 2 x 12, d2E/dW dp = 0, d2E/dp2 = 0. The Helfrich operator converges
  // to that; the dihedral model does not (dihedral.hpp: why its capsules deform ~3x too much).
  double cross[6], tangential[6];
  for (int level = 3; level <= 5; ++level) {
    const Eigen::Vector3d h = mode_hessian(BendingModel::helfrich, level);
    EXPECT_NEAR(h[0] / 24.0, 1.0, 0.02) << "level " << level;
    cross[level] = std::abs(h[1]);
    tangential[level] = std::abs(h[2]);
  }
  EXPECT_LT(cross[4], 0.02 * 24.0);
  EXPECT_LT(tangential[4], 0.02 * 24.0);
  EXPECT_LT(cross[5], cross[4]);
  EXPECT_LT(tangential[5], tangential[4]);
  const Eigen::Vector3d d = mode_hessian(BendingModel::dihedral, 4);
  RecordProperty("dihedral_WW", std::to_string(d[0]));
  RecordProperty("dihedral_Wp", std::to_string(d[1]));
  RecordProperty("dihedral_pp", std::to_string(d[2]));
  EXPECT_GT(std::abs(d[1]), 24.0) << "the dihedral model's W-p coupling is documented in dihedral.hpp";
}

TEST(BendingModes, SphereEnergyAndEquilibrium) {
  // E = kappa/2 (2/a - c0)^2 4 pi a^2 = 2 pi kappa (2 - c0 a)^2; with c0 = 0 the sphere is in
  // equilibrium, with c0 it feels the pressure f_n = kappa c0 (2 - c0 a) / a^2 (the shape
  // equation with H = 1/a, K = 1/a^2).
  const double a = 1.3;
  double residual[6];
  for (int level = 3; level <= 5; ++level) {
    const Mesh u = icosphere(level);
    const Points x = a * u.nodes;
    for (double c0a : {0.0, -2.09, 1.0}) {
      const auto b = make_bending({x, u.triangles}, {BendingModel::helfrich, 1.0, c0a / a});
      const double exact = 2 * M_PI * (2 - c0a) * (2 - c0a);
      if (level >= 4) {
        EXPECT_NEAR(b->energy(x) / exact, 1.0, 0.02) << "c0 a = " << c0a;
      }
      const std::vector<double> fn = normal_force_density(*b, x, u.triangles);
      if (c0a == 0.0) {
        residual[level] = rms(fn) * a * a * a;
      } else if (level >= 4) {
        // The pressure: total normal force over total area (sum of f_i A_i over sum of A_i).
        Points f = Points::Zero(3, x.cols());
        b->add_forces(x, f);
        double normal = 0.0;
        for (Eigen::Index i = 0; i < x.cols(); ++i) normal += f.col(i).dot(x.col(i).normalized());
        const double pressure = normal / area(x, u.triangles);
        EXPECT_NEAR(pressure / (c0a * (2 - c0a) / (a * a * a)), 1.0, 0.02) << "c0 a = " << c0a;
      }
    }
  }
  // The c0 = 0 residual is discretisation error: it shrinks with the mesh, and by level 4 it is
  // small beside the l = 2 restoring pressure of a 1% mode, 24 kappa 0.01 / a^3.
  EXPECT_LT(residual[5], residual[4]);
  EXPECT_LT(residual[4], residual[3]);
  EXPECT_LT(residual[4], 0.24);
  RecordProperty("residual_level4", std::to_string(residual[4]));
}

// Errors of H and of the normal force density f_n against the exact curves, over the nodes
// within r_max of the axis, each node's error in units of the exact curve's largest magnitude
// there. f_n both pointwise and as the fluid receives it: averaged (by area) over the nodes
// within `window` of each node, the exact curve likewise.
struct ProfileErrors {
  double H, f_node, f_window, f_ring;
};
ProfileErrors disc_errors(int level, double r_max, double window) {
  const Mesh u = icosphere(level);
  const Points x = evans_fung(u.nodes, 1.0);
  const auto b = make_bending({x, u.triangles}, {BendingModel::helfrich, 1.0, 0.0});
  const std::vector<double> H = b->mean_curvature(x), fn = normal_force_density(*b, x, u.triangles);
  std::vector<double> A(x.cols(), 0.0), H_exact(x.cols()), f_exact(x.cols()), r(x.cols());
  for (const Triangle& t : u.triangles)
    for (int k : t) A[k] += (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0])).norm() / 6.0;
  double H_max = 0.0, f_max = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    r[i] = std::hypot(x(0, i), x(2, i));
    H_exact[i] = r[i] < 0.02 ? EvansFung::at_pole(EvansFung::H) : r[i] < 1.0 ? EvansFung::H(r[i]) : 0.0;
    f_exact[i] = r[i] < 0.02 ? EvansFung::at_pole(EvansFung::force) : r[i] < 0.999 ? EvansFung::force(r[i]) : 0.0;
    if (r[i] <= r_max) {
      H_max = std::max(H_max, std::abs(H_exact[i]));
      f_max = std::max(f_max, std::abs(f_exact[i]));
    }
  }
  ProfileErrors e{0.0, 0.0, 0.0, 0.0};
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    if (r[i] > r_max) continue;
    e.H = std::max(e.H, std::abs(H[i] - H_exact[i]) / H_max);
    e.f_node = std::max(e.f_node, std::abs(fn[i] - f_exact[i]) / f_max);
    double sum = 0.0, sum_exact = 0.0, area = 0.0;
    for (Eigen::Index j = 0; j < x.cols(); ++j)
      if ((x.col(j) - x.col(i)).norm() <= window && r[j] <= 0.999) {
        sum += fn[j] * A[j];
        sum_exact += f_exact[j] * A[j];
        area += A[j];
      }
    e.f_window = std::max(e.f_window, std::abs(sum - sum_exact) / area / f_max);
  }
  // The profile curve of f_n: area-weighted means over rings of width `window` in r (both faces).
  const int bins = static_cast<int>(r_max / window);
  std::vector<double> fs(bins, 0.0), es(bins, 0.0), as(bins, 0.0);
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const int k = static_cast<int>(r[i] / window);
    if (k >= bins) continue;
    fs[k] += fn[i] * A[i];
    es[k] += f_exact[i] * A[i];
    as[k] += A[i];
  }
  for (int k = 0; k < bins; ++k) e.f_ring = std::max(e.f_ring, std::abs(fs[k] - es[k]) / as[k] / f_max);
  return e;
}

TEST(BendingModes, EvansFungCurvatureAndForceAlongTheProfile) {
  // The exact curves at the dimple centre agree with the reference notes (section 2):
  // H = -1.899, f_n = 123.59 kappa / R0^3.
  EXPECT_NEAR(EvansFung::at_pole(EvansFung::H), -1.899, 0.002);
  EXPECT_NEAR(EvansFung::at_pole(EvansFung::force) / 123.59, 1.0, 0.002);
  // H along the whole profile inside r = 0.8 R0 (slope |h'| < 0.41; the rim beyond is the
  // steep region): within 5% at levels 4 and 5, and converging. The force density f_n, a fourth
  // derivative of the shape, converges as a profile (area means over rings two mesh edges wide,
  // within 5% at level 5) and at the dimple's centre (a regular six-valent patch), but not node
  // by node: its node-wise errors, and those over a ball of two mesh edges (the reach of the
  // 4-point kernel at edge = dx), are recorded, not asserted (issue 14 keeps this open).
  double H_err[6], pole_err[6], ring_err[6];
  for (int level = 3; level <= 5; ++level) {
    const double edge = 0.6 / (1 << level);  // mean edge of the unit-R0 disc, ~0.6 R0 / 2^level
    const ProfileErrors e = disc_errors(level, 0.8, 2.0 * edge);
    H_err[level] = e.H;
    const Mesh u = icosphere(level);
    const Points x = evans_fung(u.nodes, 1.0);
    const auto b = make_bending({x, u.triangles}, {BendingModel::helfrich, 1.0, 0.0});
    const int pole = nearest_node(u.nodes, Eigen::Vector3d(0, 1, 0));
    pole_err[level] = std::abs(normal_force_density(*b, x, u.triangles)[pole] / 123.59 - 1.0);
    char key[32];
    std::snprintf(key, sizeof key, "level%d", level);
    RecordProperty(std::string(key) + "_H", std::to_string(e.H));
    RecordProperty(std::string(key) + "_f_node", std::to_string(e.f_node));
    RecordProperty(std::string(key) + "_f_window", std::to_string(e.f_window));
    RecordProperty(std::string(key) + "_f_ring", std::to_string(e.f_ring));
    ring_err[level] = e.f_ring;
    RecordProperty(std::string(key) + "_f_pole", std::to_string(pole_err[level]));
  }
  EXPECT_LT(H_err[4], 0.05);
  EXPECT_LT(H_err[5], H_err[4]);
  EXPECT_LT(H_err[4], H_err[3]);
  EXPECT_LT(pole_err[5], 0.05);
  EXPECT_LT(pole_err[5], pole_err[4]);
  EXPECT_LT(pole_err[4], pole_err[3]);
  EXPECT_LT(ring_err[5], 0.05);
  EXPECT_LT(ring_err[5], ring_err[4]);
  EXPECT_LT(ring_err[4], ring_err[3]);
}

TEST(BendingModes, EvansFungForceInTheWeakSense) {
  // The fluid receives the bending force spread by a smooth kernel, so what must converge is
  // the force against smooth fields: for a normal displacement phi(r) n of the disc,
  // dE = -sum_i F_i . phi(r_i) n_i must approach -int f_n phi dA of the exact curve. Test fields
  // vanish beyond r = 0.8 R0 (the steep rim left out, as above), s = r / 0.8:
  //   phi_0 = (1 - s^2)^2,  phi_1 = s^2 (1 - s^2)^2,  phi_2 = s^4 (1 - s^2)^2.
  auto phi = [](int k, double r) {
    const double s2 = r * r / 0.64;
    return s2 >= 1.0 ? 0.0 : std::pow(s2, k) * (1.0 - s2) * (1.0 - s2);
  };
  // Exact: both faces, dA = 2 pi r sqrt(1 + h'^2) dr; Simpson on [0.01, 0.8], the pole's disc
  // of radius 0.01 from the pole value.
  auto exact = [&](int k) {
    const int n = 1600;
    const double a = 0.01, b = 0.8, h = (b - a) / n;
    double sum = 0.0;
    for (int j = 0; j <= n; ++j) {
      const double r = a + j * h, w = (j == 0 || j == n) ? 1.0 : (j % 2 ? 4.0 : 2.0);
      sum += w * EvansFung::force(r) * phi(k, r) * 2.0 * M_PI * r * std::sqrt(1.0 + EvansFung::slope(r) * EvansFung::slope(r));
    }
    return 2.0 * (sum * h / 3.0 + EvansFung::at_pole(EvansFung::force) * phi(k, 0.0) * M_PI * a * a);
  };
  for (int k = 0; k <= 2; ++k) {
    const double want = exact(k);
    double err[6];
    for (int level = 3; level <= 5; ++level) {
      const Mesh u = icosphere(level);
      const Points x = evans_fung(u.nodes, 1.0);
      const auto b = make_bending({x, u.triangles}, {BendingModel::helfrich, 1.0, 0.0});
      Points f = Points::Zero(3, x.cols());
      b->add_forces(x, f);
      double got = 0.0;
      for (Eigen::Index i = 0; i < x.cols(); ++i) {
        const double r = std::hypot(x(0, i), x(2, i));
        if (r >= 0.8) continue;
        // The exact outward normal of the face the node is on: grad(+-y - h(r)).
        const double hp = EvansFung::slope(r), side = x(1, i) >= 0.0 ? 1.0 : -1.0;
        const Eigen::Vector3d n(r > 0 ? -hp * x(0, i) / r : 0.0, side, r > 0 ? -hp * x(2, i) / r : 0.0);
        got += f.col(i).dot(n.normalized()) * phi(k, r);
      }
      err[level] = std::abs(got / want - 1.0);
      char key[32];
      std::snprintf(key, sizeof key, "phi%d_level%d", k, level);
      RecordProperty(key, std::to_string(got / want - 1.0));
    }
    EXPECT_LT(err[4], 0.05) << "phi_" << k;
    EXPECT_LT(err[5], err[4]) << "phi_" << k;
  }
}
