#include "membrane/helfrich.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace rbcx::membrane {

namespace {
using V3 = Eigen::Vector3d;
inline V3 pos(const NodeQuads& x, int i) { return {x[i][0], x[i][1], x[i][2]}; }
inline void add(NodeQuads& f, int i, const V3& v) { f[i] += Lanes{v.x(), v.y(), v.z(), 0.0}; }
}  // namespace

HelfrichBending::HelfrichBending(const Mesh& ref, double kappa, double c0)
    : hinges_(hinges(ref)), tri_(ref.triangles), kappa_(kappa), H0_(0.5 * c0) {}

double HelfrichBending::curvatures(const NodeQuads& x) const {
  const std::size_t n = x.size();
  M_.assign(n, 0.0);
  A_.assign(n, 0.0);
  H_.resize(n);
  len_.resize(hinges_.size());
  theta_.resize(hinges_.size());
  // Voronoi areas: corner m's angle gives each end of its opposite edge cot(theta_m) L_m^2 / 8.
  for (const Triangle& t : tri_)
    for (int m = 0; m < 3; ++m) {
      const int ia = t[(m + 1) % 3], ib = t[(m + 2) % 3];
      const V3 u = pos(x, ia) - pos(x, t[m]), v = pos(x, ib) - pos(x, t[m]);
      const double q = u.dot(v) / u.cross(v).norm() * (u - v).squaredNorm() / 8.0;
      A_[ia] += q;
      A_[ib] += q;
    }
  for (std::size_t e = 0; e < hinges_.size(); ++e) {
    const Hinge& h = hinges_[e];
    const V3 a = pos(x, h.a), b = pos(x, h.b);
    len_[e] = (b - a).norm();
    theta_[e] = dihedral_angle(a, b, pos(x, h.c), pos(x, h.d));
    const double m = 0.25 * len_[e] * theta_[e];
    M_[h.a] += m;
    M_[h.b] += m;
  }
  double E = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    H_[i] = M_[i] / A_[i];
    E += A_[i] * (H_[i] - H0_) * (H_[i] - H0_);
  }
  return 2.0 * kappa_ * E;
}

double HelfrichBending::add_forces(const NodeQuads& x, NodeQuads& f) const {
  const double E = curvatures(x);
  // Through M: each edge's L theta enters M_a and M_b with weight 1/4, so dE/d(L theta) =
  // kappa (H_a + H_b - 2 H0). Gradients of L (along the edge) and theta (Bridson, Marino &
  // Fedkiw 2003: the wings along their triangle's normal, the edge ends share the rest).
  for (std::size_t e = 0; e < hinges_.size(); ++e) {
    const Hinge& h = hinges_[e];
    const double w = kappa_ * (H_[h.a] + H_[h.b] - 2.0 * H0_);
    const V3 a = pos(x, h.a), b = pos(x, h.b), c = pos(x, h.c), d = pos(x, h.d);
    const V3 ed = b - a, n1 = ed.cross(c - a), n2 = (d - a).cross(ed);
    const double L = len_[e];
    const V3 u = ed / L;
    const V3 g1 = n1 / n1.squaredNorm(), g2 = n2 / n2.squaredNorm();
    const V3 dth_c = -L * g1, dth_d = -L * g2;
    const V3 dth_a = (b - c).dot(u) * g1 + (b - d).dot(u) * g2;
    const V3 dth_b = (c - a).dot(u) * g1 + (d - a).dot(u) * g2;
    const double th = theta_[e];
    add(f, h.a, -w * (-th * u + L * dth_a));
    add(f, h.b, -w * (th * u + L * dth_b));
    add(f, h.c, -w * L * dth_c);
    add(f, h.d, -w * L * dth_d);
  }
  // Through A: dE/dA_i = -2 kappa (H_i^2 - H0^2). Per corner m of a triangle, with u = p_a - p_m,
  // v = p_b - p_m (a, b the ends of the opposite edge), D = u.v, S = |u x v|, Q = |u - v|^2:
  // g = cot(theta_m) Q = D Q / S enters A_a and A_b with weight 1/8, and
  //   dg/du = (Q v + 2 D (u - v)) / S - (D Q / S^2) dS/du,  dS/du = (|v|^2 u - D v) / S,
  //   dg/dv = (Q u - 2 D (u - v)) / S - (D Q / S^2) dS/dv,  dS/dv = (|u|^2 v - D u) / S.
  for (const Triangle& t : tri_)
    for (int m = 0; m < 3; ++m) {
      const int ia = t[(m + 1) % 3], ib = t[(m + 2) % 3];
      const double w = -2.0 * kappa_ * ((H_[ia] * H_[ia] - H0_ * H0_) + (H_[ib] * H_[ib] - H0_ * H0_)) / 8.0;
      const V3 u = pos(x, ia) - pos(x, t[m]), v = pos(x, ib) - pos(x, t[m]), uv = u - v;
      const double D = u.dot(v), S = u.cross(v).norm(), Q = uv.squaredNorm(), r = D * Q / (S * S);
      const V3 dSu = (v.squaredNorm() * u - D * v) / S, dSv = (u.squaredNorm() * v - D * u) / S;
      const V3 gu = (Q * v + 2.0 * D * uv) / S - r * dSu, gv = (Q * u - 2.0 * D * uv) / S - r * dSv;
      add(f, ia, -w * gu);
      add(f, ib, -w * gv);
      add(f, t[m], w * (gu + gv));
    }
  return E;
}

double HelfrichBending::energy(const Points& x) const {
  to_quads(x, xq_);
  return curvatures(xq_);
}

std::vector<double> HelfrichBending::mean_curvature(const Points& x) const {
  to_quads(x, xq_);
  curvatures(xq_);
  return H_;
}

}  // namespace rbcx::membrane
