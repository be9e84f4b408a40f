#include "stokes_capsule.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "membrane/shapes.hpp"

namespace rbcx::stokes {

namespace {
using Eigen::Vector3d;

// Dunavant's 7-point rule of degree 5 on a triangle: barycentric points and weights (sum 1).
constexpr double qa = 0.059715871789770, qb = 0.470142064105115;
constexpr double qc = 0.797426985353087, qd = 0.101286507323456;
constexpr double wb = 0.132394152788506, wd = 0.125939180544827;
constexpr double QB[7][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {qa, qb, qb}, {qb, qa, qb}, {qb, qb, qa},
                             {qc, qd, qd}, {qd, qc, qd}, {qd, qd, qc}};
constexpr double QW[7] = {0.225, wb, wb, wb, wd, wd, wd};

// Gauss-Legendre points and weights on [0, 1] (Newton on the Legendre recurrence).
struct Gauss {
  std::vector<double> x, w;
  explicit Gauss(int n) {
    for (int k = 0; k < n; ++k) {
      double z = std::cos(M_PI * (k + 0.75) / (n + 0.5)), dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int j = 2; j <= n; ++j) {
          const double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
          p0 = p1, p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-15) break;
      }
      x.push_back(0.5 * (z + 1.0));
      w.push_back(1.0 / ((1.0 - z * z) * dp * dp));
    }
  }
};
const Gauss& duffy_rule() {
  static const Gauss g(8);
  return g;
}

// Adds S(r) . f = f / |r| + r (r . f) / |r|^3 to u.
inline void add_stokeslet(const Vector3d& r, const Vector3d& f, Vector3d& u) {
  const double ir = 1.0 / r.norm();
  u += f * ir + r * (r.dot(f) * ir * ir * ir);
}
}  // namespace

StokesCapsule::StokesCapsule(const membrane::Mesh& reference, const membrane::ElasticLaw& law, double far)
    : tri_(reference.triangles), elastic_(reference, law), x_(reference.nodes), far_(far) {}

membrane::Points StokesCapsule::forces(const membrane::Points& x) const {
  membrane::Points f = membrane::Points::Zero(3, x.cols());
  elastic_.add_forces(x, f);
  return f;
}

membrane::Points StokesCapsule::velocity(const membrane::Points& x, const membrane::Points& F) const {
  const int N = static_cast<int>(x.cols()), T = static_cast<int>(tri_.size());
  // Areas, the nodal load densities, and each triangle's centroid load for the far rule.
  std::vector<double> At(T);
  std::vector<double> An(N, 0.0);
  std::vector<Vector3d> centre(T), centre_load(T);
  double edge2 = 0.0;
  for (int t = 0; t < T; ++t) {
    const auto& v = tri_[t];
    const Vector3d e1 = x.col(v[1]) - x.col(v[0]), e2 = x.col(v[2]) - x.col(v[0]);
    At[t] = 0.5 * e1.cross(e2).norm();
    for (int k = 0; k < 3; ++k) An[v[k]] += At[t] / 3.0;
    centre[t] = (x.col(v[0]) + x.col(v[1]) + x.col(v[2])) / 3.0;
    edge2 = std::max({edge2, e1.squaredNorm(), e2.squaredNorm()});
  }
  membrane::Points load(3, N);
  for (int i = 0; i < N; ++i) load.col(i) = F.col(i) / An[i];
  for (int t = 0; t < T; ++t) {
    const auto& v = tri_[t];
    centre_load[t] = (load.col(v[0]) + load.col(v[1]) + load.col(v[2])) * (At[t] / 3.0);
  }
  const double far2 = far_ * far_ * edge2;
  const Gauss& g = duffy_rule();
  membrane::Points u(3, N);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < N; ++i) {
    const Vector3d xi = x.col(i);
    Vector3d ui = Vector3d::Zero();
    for (int t = 0; t < T; ++t) {
      const auto& v = tri_[t];
      const int at = v[0] == i ? 0 : v[1] == i ? 1 : v[2] == i ? 2 : -1;
      if (at < 0) {
        const Vector3d rc = xi - centre[t];
        if (rc.squaredNorm() > far2) {
          add_stokeslet(rc, centre_load[t], ui);
          continue;
        }
        for (int q = 0; q < 7; ++q) {
          Vector3d y = Vector3d::Zero(), f = Vector3d::Zero();
          for (int k = 0; k < 3; ++k) {
            y += QB[q][k] * x.col(v[k]);
            f += QB[q][k] * load.col(v[k]);
          }
          add_stokeslet(xi - y, f * (QW[q] * At[t]), ui);
        }
        continue;
      }
      // The triangle holds x0 at corner `at`: Duffy, dA = 2 A s ds dw.
      const int v0 = v[at], v1 = v[(at + 1) % 3], v2 = v[(at + 2) % 3];
      for (size_t a = 0; a < g.x.size(); ++a)
        for (size_t b = 0; b < g.x.size(); ++b) {
          const double s = g.x[a], w = g.x[b], jac = 2.0 * At[t] * s * g.w[a] * g.w[b];
          const double c0 = 1.0 - s, c1 = s * (1.0 - w), c2 = s * w;
          const Vector3d y = c0 * x.col(v0) + c1 * x.col(v1) + c2 * x.col(v2);
          const Vector3d f = (c0 * load.col(v0) + c1 * load.col(v1) + c2 * load.col(v2)) * jac;
          add_stokeslet(xi - y, f, ui);
        }
    }
    u.col(i) = ui / (8.0 * M_PI);
    u(0, i) += xi.y();
  }
  return u;
}

void StokesCapsule::step(double dt) {
  const membrane::Points mid = x_ + 0.5 * dt * velocity(x_, forces(x_));
  x_ += dt * velocity(mid, forces(mid));
  t_ += dt;
}

membrane::Mesh unit_sphere(int level) {
  membrane::CellSpec c;
  c.shape = membrane::Shape::sphere;
  c.level = level;
  c.radius = 1.0;
  return membrane::make_cell(c).mesh;
}

double nodes_D(const membrane::Points& x) {
  const Eigen::Vector3d c = x.rowwise().mean();
  const Eigen::VectorXd r = (x.colwise() - c).colwise().norm();
  return (r.maxCoeff() - r.minCoeff()) / (r.maxCoeff() + r.minCoeff());
}

}  // namespace rbcx::stokes
