#include "membrane/bending.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace rbcx::membrane {

double dihedral_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d) {
  const Eigen::Vector3d e = b - a;
  const Eigen::Vector3d n1 = e.cross(c - a), n2 = (a - b).cross(d - b);
  return std::atan2(n1.cross(n2).dot(e) / e.norm(), n1.dot(n2));
}

Bending::Bending(const Mesh& ref, double kappa, BendingReference mode)
    : tri_(ref.triangles), kb_(2.0 * std::sqrt(3.0) * kappa) {
  if (!(kappa >= 0.0) || !std::isfinite(kappa))
    throw std::invalid_argument("bending modulus must be >= 0, got " + std::to_string(kappa));
  // Each directed edge (a, b) belongs to exactly one counter-clockwise triangle; its wing is the
  // third node. The hinge pairs it with the triangle holding (b, a).
  std::map<std::pair<int, int>, int> wing;
  for (const Triangle& t : ref.triangles)
    for (int k = 0; k < 3; ++k) wing[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
  for (const auto& [edge, c] : wing) {
    const auto [a, b] = edge;
    if (a > b) continue;  // one hinge per undirected edge
    const auto other = wing.find({b, a});
    if (other == wing.end()) throw std::invalid_argument("bending needs a closed, consistently oriented mesh");
    const int d = other->second;
    const double theta0 = mode == BendingReference::shape
                              ? dihedral_angle(ref.nodes.col(a), ref.nodes.col(b), ref.nodes.col(c), ref.nodes.col(d))
                              : 0.0;
    hinges_.push_back({a, b, c, d, std::cos(theta0), std::sin(theta0)});
  }
  std::vector<int> corners;
  corners.reserve(4 * hinges_.size());
  for (const Hinge& h : hinges_) corners.insert(corners.end(), {h.a, h.b, h.c, h.d});
  gather_ = NodeGather(ref.size(), corners);
  contrib_.resize(3, static_cast<Eigen::Index>(corners.size()));
  energy_.resize(hinges_.size());
}

double Bending::accumulate(const Points& x, Points* f) const {
  const int nh = static_cast<int>(hinges_.size());
  const double* X = x.data();
  double* C = contrib_.data();
  double* E = energy_.data();
  // Written out in scalars with the edge start a as origin (e = b - a, c' = c - a, d' = d - a):
  // GCC keeps every value in a register, which it did not with small vector structs (measured:
  // 2.5x faster per hinge).
  for (int k = 0; k < nh; ++k) {
    const Hinge& h = hinges_[k];
    const double* pa = X + 3 * h.a;
    const double* pb = X + 3 * h.b;
    const double* pc = X + 3 * h.c;
    const double* pd = X + 3 * h.d;
    const double ax = pa[0], ay = pa[1], az = pa[2];
    const double ex = pb[0] - ax, ey = pb[1] - ay, ez = pb[2] - az;
    const double cx = pc[0] - ax, cy = pc[1] - ay, cz = pc[2] - az;
    const double dx = pd[0] - ax, dy = pd[1] - ay, dz = pd[2] - az;
    // Normals of (a, b, c) and (b, a, d): n1 = e x c', n2 = (a - b) x (d - b) = d' x e.
    const double n1x = ey * cz - ez * cy, n1y = ez * cx - ex * cz, n1z = ex * cy - ey * cx;
    const double n2x = dy * ez - dz * ey, n2y = dz * ex - dx * ez, n2z = dx * ey - dy * ex;
    const double len2 = ex * ex + ey * ey + ez * ez, inv_len = 1.0 / std::sqrt(len2);
    const double inv1 = 1.0 / (n1x * n1x + n1y * n1y + n1z * n1z);
    const double inv2 = 1.0 / (n2x * n2x + n2y * n2y + n2z * n2z);
    const double inv12 = std::sqrt(inv1 * inv2);
    // cos and sin of theta straight from the normals; theta - theta0 by the angle-difference
    // identities, so no trigonometric call per hinge.
    const double mx = n1y * n2z - n1z * n2y, my = n1z * n2x - n1x * n2z, mz = n1x * n2y - n1y * n2x;
    const double cos_t = (n1x * n2x + n1y * n2y + n1z * n2z) * inv12;
    const double sin_t = (mx * ex + my * ey + mz * ez) * inv_len * inv12;
    const double cos_d = cos_t * h.cos0 + sin_t * h.sin0;  // cos(theta - theta0)
    const double sin_d = sin_t * h.cos0 - cos_t * h.sin0;  // sin(theta - theta0)
    E[k] = kb_ * (1.0 - cos_d);
    if (!f) continue;
    // Gradient of theta (Bridson, Marino & Fedkiw 2003, with theta > 0 convex): the wings move
    // along their triangle's normal, the edge ends share the rest so the sum vanishes.
    const double s = -kb_ * sin_d;  // -dE/dtheta
    const double a1 = s * inv1, a2 = s * inv2;
    const double len = len2 * inv_len;
    const double ca = (cx * ex + cy * ey + cz * ez) * inv_len;  // (c - a).e / |e|
    const double da = (dx * ex + dy * ey + dz * ez) * inv_len;
    const double cb = len - ca, db = len - da;  // (c - b).e/|e| = (c - a).e/|e| - |e|
    double* o = C + 12 * static_cast<std::size_t>(k);
    const double p1 = a1 * cb, p2 = a2 * db, q1 = a1 * ca, q2 = a2 * da, r1 = -len * a1, r2 = -len * a2;
    o[0] = p1 * n1x + p2 * n2x, o[1] = p1 * n1y + p2 * n2y, o[2] = p1 * n1z + p2 * n2z;  // a
    o[3] = q1 * n1x + q2 * n2x, o[4] = q1 * n1y + q2 * n2y, o[5] = q1 * n1z + q2 * n2z;  // b
    o[6] = r1 * n1x, o[7] = r1 * n1y, o[8] = r1 * n1z;                                   // c
    o[9] = r2 * n2x, o[10] = r2 * n2y, o[11] = r2 * n2z;                                 // d
  }
  if (f) gather_.add(contrib_, *f);
  double energy = 0.0;
  for (double e : energy_) energy += e;
  return energy;
}

double Bending::add_forces(const Points& x, Points& f) const { return accumulate(x, &f); }
double Bending::energy(const Points& x) const { return accumulate(x, nullptr); }

std::vector<double> Bending::mean_curvature(const Points& x) const {
  const Eigen::Index n = x.cols();
  std::vector<double> H(static_cast<std::size_t>(n), 0.0), A(static_cast<std::size_t>(n), 0.0);
  for (const Hinge& h : hinges_) {
    const double w = dihedral_angle(x.col(h.a), x.col(h.b), x.col(h.c), x.col(h.d)) * (x.col(h.b) - x.col(h.a)).norm();
    H[h.a] += 0.25 * w;
    H[h.b] += 0.25 * w;
  }
  for (const Triangle& t : tri_) {
    const double a = 0.5 * (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0])).norm() / 3.0;
    for (int k = 0; k < 3; ++k) A[t[k]] += a;
  }
  for (std::size_t i = 0; i < H.size(); ++i) H[i] /= A[i];
  return H;
}

}  // namespace rbcx::membrane
