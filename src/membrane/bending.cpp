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

namespace {
// Plain 3-vectors for the hinge loop: Eigen's fixed-size 3-vectors cost more here than they
// help (odd size, unaligned columns).
struct V3 {
  double x, y, z;
};
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline V3 load(const double* p, int i) { return {p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }
inline void store(double* p, int i, V3 v) {
  p[3 * i] = v.x;
  p[3 * i + 1] = v.y;
  p[3 * i + 2] = v.z;
}
}  // namespace

double Bending::accumulate(const Points& x, Points* f) const {
  const int nh = static_cast<int>(hinges_.size());
  const double* X = x.data();
  double* C = contrib_.data();
#pragma omp parallel for schedule(static) if (nh > parallel_threshold)
  for (int k = 0; k < nh; ++k) {
    const Hinge& h = hinges_[k];
    const V3 a = load(X, h.a), b = load(X, h.b), c = load(X, h.c), d = load(X, h.d);
    const V3 e = b - a;
    const V3 n1 = cross(e, c - a), n2 = cross(a - b, d - b);
    const double len2 = dot(e, e), inv_len = 1.0 / std::sqrt(len2);
    // cos and sin of theta straight from the normals; theta - theta0 by the angle-difference
    // identities, so no trigonometric call per hinge.
    const double inv1 = 1.0 / dot(n1, n1), inv2 = 1.0 / dot(n2, n2);
    const double inv12 = std::sqrt(inv1 * inv2);
    const double cos_t = dot(n1, n2) * inv12, sin_t = dot(cross(n1, n2), e) * inv_len * inv12;
    const double cos_d = cos_t * h.cos0 + sin_t * h.sin0;  // cos(theta - theta0)
    const double sin_d = sin_t * h.cos0 - cos_t * h.sin0;  // sin(theta - theta0)
    energy_[k] = kb_ * (1.0 - cos_d);
    if (!f) continue;
    // Gradient of theta (Bridson, Marino & Fedkiw 2003, with theta > 0 convex): the wings move
    // along their triangle's normal, the edge ends share the rest so the sum vanishes.
    const double s = -kb_ * sin_d;  // -dE/dtheta
    const V3 u1 = (s * inv1) * n1, u2 = (s * inv2) * n2;
    const double len = len2 * inv_len;
    const double ca = dot(c - a, e) * inv_len, da = dot(d - a, e) * inv_len;
    const double cb = len - ca, db = len - da;  // (c - b).e/|e| = (c - a).e/|e| - |e|
    store(C, 4 * k, cb * u1 + db * u2);
    store(C, 4 * k + 1, ca * u1 + da * u2);
    store(C, 4 * k + 2, (-len) * u1);
    store(C, 4 * k + 3, (-len) * u2);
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
