#include "membrane/mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace rbcx::membrane {

Mesh icosphere(int level) {
  if (level < 0 || level > max_level)
    throw std::invalid_argument("mesh level must be 0..5 (12 to 10242 nodes), got " + std::to_string(level));
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{0, 1, phi},  {0, -1, phi},  {0, 1, -phi},  {0, -1, -phi},
                                    {1, phi, 0},  {-1, phi, 0},  {1, -phi, 0},  {-1, -phi, 0},
                                    {phi, 0, 1},  {-phi, 0, 1},  {phi, 0, -1},  {-phi, 0, -1}};
  for (auto& p : v) p.normalize();
  // The 20 faces: every triple of mutually adjacent vertices (edge length 2 before normalising).
  std::vector<Triangle> t;
  const double edge = (Eigen::Vector3d(0, 1, phi) - Eigen::Vector3d(0, -1, phi)).norm() / std::hypot(1.0, phi);
  auto adjacent = [&](int a, int b) { return std::abs((v[a] - v[b]).norm() - edge) < 1e-9; };
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b)
      for (int c = b + 1; c < 12; ++c)
        if (adjacent(a, b) && adjacent(b, c) && adjacent(a, c)) t.push_back({a, b, c});

  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<Triangle> finer;
    finer.reserve(4 * t.size());
    for (const Triangle& f : t) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    t.swap(finer);
  }

  Mesh m;
  m.nodes.resize(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) m.nodes.col(static_cast<Eigen::Index>(i)) = v[i];
  // Orient every face outwards (the sphere is centred at the origin).
  for (Triangle& f : t) {
    const Eigen::Vector3d a = v[f[0]], b = v[f[1]], c = v[f[2]];
    if ((b - a).cross(c - a).dot(a + b + c) < 0) std::swap(f[1], f[2]);
  }
  m.triangles = std::move(t);
  return m;
}

int nearest_node(const Points& x, const Eigen::Vector3d& p) {
  Eigen::Index best = 0;
  (x.colwise() - p).colwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

double volume(const Points& x, const std::vector<Triangle>& t) {
  double v = 0.0;
  for (const Triangle& f : t) v += x.col(f[0]).dot(x.col(f[1]).cross(x.col(f[2])));
  return v / 6.0;
}

double area(const Points& x, const std::vector<Triangle>& t) {
  double a = 0.0;
  for (const Triangle& f : t) a += (x.col(f[1]) - x.col(f[0])).cross(x.col(f[2]) - x.col(f[0])).norm();
  return 0.5 * a;
}

MeshQuality quality(const Points& x, const std::vector<Triangle>& t) {
  MeshQuality q{180.0, 0.0, std::numeric_limits<double>::max(), 0.0, 0.0, 0.0, 0};
  const Eigen::Vector3d centre = x.rowwise().mean();
  double sum = 0.0;
  for (const Triangle& f : t) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = x.col(f[k]), b = x.col(f[(k + 1) % 3]), c = x.col(f[(k + 2) % 3]);
      const double ang = std::acos(std::clamp((b - a).normalized().dot((c - a).normalized()), -1.0, 1.0)) * 180.0 / M_PI;
      q.min_angle_deg = std::min(q.min_angle_deg, ang);
      q.max_angle_deg = std::max(q.max_angle_deg, ang);
      const double e = (b - a).norm();
      q.min_edge = std::min(q.min_edge, e);
      q.max_edge = std::max(q.max_edge, e);
      sum += e;
    }
    const Eigen::Vector3d a = x.col(f[0]), b = x.col(f[1]), c = x.col(f[2]);
    if ((b - a).cross(c - a).dot((a + b + c) / 3.0 - centre) <= 0) ++q.inverted;
  }
  // Every edge is counted twice (once from each face), which leaves the mean unchanged.
  q.mean_edge = t.empty() ? 0.0 : sum / (3.0 * static_cast<double>(t.size()));
  q.edge_spread = q.min_edge > 0 ? q.max_edge / q.min_edge : 0.0;
  return q;
}

}  // namespace rbcx::membrane
