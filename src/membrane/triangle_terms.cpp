#include "membrane/triangle_terms.hpp"

#include <cmath>

namespace rbcx::membrane {

TriangleTerms::TriangleTerms(const Mesh& ref, const std::optional<ElasticLaw>& law, double k_area, double k_local_area,
                             double k_volume)
    : tri_(ref.triangles),
      law_(law),
      k_area_(k_area),
      k_local_(k_local_area),
      k_volume_(k_volume),
      A0_(area(ref.nodes, ref.triangles)),
      V0_(volume(ref.nodes, ref.triangles)) {
  std::vector<int> corners;
  corners.reserve(3 * tri_.size());
  for (const Triangle& t : tri_) corners.insert(corners.end(), t.begin(), t.end());
  gather_ = NodeGather(ref.size(), corners);
  contrib_.resize(3, static_cast<Eigen::Index>(corners.size()));
  ref_.reserve(tri_.size());
  for (const Triangle& t : tri_) {
    const Eigen::Vector3d e1 = ref.nodes.col(t[1]) - ref.nodes.col(t[0]);
    const Eigen::Vector3d e2 = ref.nodes.col(t[2]) - ref.nodes.col(t[0]);
    const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2);
    const double det = g11 * g22 - g12 * g12;
    ref_.push_back({g22 / det, -g12 / det, g11 / det, 1.0 / det, 0.5 * std::sqrt(det)});
  }
}

TriangleEnergies TriangleTerms::add_forces(const Points& x, Points& f) const {
  if (!law_) return accumulate<Skalak>(nullptr, x, f);
  return std::visit([&](const auto& law) { return accumulate(&law, x, f); }, *law_);
}

template <class Law>
TriangleEnergies TriangleTerms::accumulate(const Law* law, const Points& x, Points& f) const {
  const int nt = static_cast<int>(tri_.size());
  const double* X = x.data();
  TriangleEnergies e;
  // The global penalties need the totals before any force: a first pass, in triangle order
  // (the same sums on any machine).
  double global = 0.0, sv = 0.0;
  if (k_area_ > 0.0 || k_volume_ > 0.0) {
    double A = 0.0, V = 0.0;
    for (const Triangle& t : tri_) {
      const double* p0 = X + 3 * t[0];
      const double* p1 = X + 3 * t[1];
      const double* p2 = X + 3 * t[2];
      const double e1x = p1[0] - p0[0], e1y = p1[1] - p0[1], e1z = p1[2] - p0[2];
      const double e2x = p2[0] - p0[0], e2y = p2[1] - p0[1], e2z = p2[2] - p0[2];
      const double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
      A += std::sqrt(nx * nx + ny * ny + nz * nz);
      // x0 . (x1 x x2) = x0 . (e1 x e2) + 0 (the rest vanish): 6 times the tetrahedron's volume.
      V += p0[0] * nx + p0[1] * ny + p0[2] * nz;
    }
    A *= 0.5;
    V /= 6.0;
    global = k_area_ * (A - A0_) / A0_;  // dE/dA
    sv = k_volume_ * (V - V0_) / V0_;    // dE/dV
    e.area = k_area_ * (A - A0_) * (A - A0_) / (2.0 * A0_);
    e.volume = k_volume_ * (V - V0_) * (V - V0_) / (2.0 * V0_);
  }
  const bool area_on = k_area_ > 0.0 || k_local_ > 0.0, volume_on = k_volume_ > 0.0;
  double* C = contrib_.data();
  for (int k = 0; k < nt; ++k) {
    const Triangle& t = tri_[k];
    const double* p0 = X + 3 * t[0];
    const double* p1 = X + 3 * t[1];
    const double* p2 = X + 3 * t[2];
    const double e1x = p1[0] - p0[0], e1y = p1[1] - p0[1], e1z = p1[2] - p0[2];
    const double e2x = p2[0] - p0[0], e2y = p2[1] - p0[1], e2z = p2[2] - p0[2];
    // Forces on corners 1 and 2; corner 0 gets what makes each term's sum vanish, except the
    // volume's, which depends on the positions themselves, not only on the edges.
    double f1x = 0, f1y = 0, f1z = 0, f2x = 0, f2y = 0, f2z = 0;
    if (law) {
      // Elasticity::accumulate: I1 = tr(Gr^-1 G) - 2, I2 = det G / det Gr - 1 (elastic.hpp).
      const Reference& m = ref_[k];
      const double g11 = e1x * e1x + e1y * e1y + e1z * e1z, g12 = e1x * e2x + e1y * e2y + e1z * e2z,
                   g22 = e2x * e2x + e2y * e2y + e2z * e2z;
      const double I1 = m.m11 * g11 + 2.0 * m.m12 * g12 + m.m22 * g22 - 2.0;
      const double I2 = (g11 * g22 - g12 * g12) * m.inv_det - 1.0;
      const LawValue w = evaluate(*law, I1, I2);
      e.elastic += m.A0 * w.W;
      const double a = 2.0 * m.A0 * w.dW_dI1, b = 2.0 * m.A0 * w.dW_dI2 * m.inv_det;
      // f1 = -(a (m11 e1 + m12 e2) + b (g22 e1 - g12 e2)), f2 = -(a (m12 e1 + m22 e2) + b (g11 e2 - g12 e1))
      const double c11 = a * m.m11 + b * g22, c12 = a * m.m12 - b * g12, c22 = a * m.m22 + b * g11;
      f1x = -(c11 * e1x + c12 * e2x), f1y = -(c11 * e1y + c12 * e2y), f1z = -(c11 * e1z + c12 * e2z);
      f2x = -(c12 * e1x + c22 * e2x), f2y = -(c12 * e1y + c22 * e2y), f2z = -(c12 * e1z + c22 * e2z);
    }
    if (area_on) {
      // dA_t/dx1 = -1/2 n x e2, dA_t/dx2 = 1/2 n x e1 (n the unit normal; penalties.hpp).
      const double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
      const double twice = std::sqrt(nx * nx + ny * ny + nz * nz), a_t = 0.5 * twice;
      double s = global;
      if (k_local_ > 0.0) {
        const double a0 = ref_[k].A0;
        s += k_local_ * (a_t - a0) / a0;
        e.area += k_local_ * (a_t - a0) * (a_t - a0) / (2.0 * a0);
      }
      const double h = 0.5 * s / twice;  // s/2 times the unit normal's 1/|n|
      f1x += h * (ny * e2z - nz * e2y), f1y += h * (nz * e2x - nx * e2z), f1z += h * (nx * e2y - ny * e2x);
      f2x -= h * (ny * e1z - nz * e1y), f2y -= h * (nz * e1x - nx * e1z), f2z -= h * (nx * e1y - ny * e1x);
    }
    double* o = C + 9 * static_cast<std::size_t>(k);
    o[0] = -(f1x + f2x), o[1] = -(f1y + f2y), o[2] = -(f1z + f2z);
    o[3] = f1x, o[4] = f1y, o[5] = f1z;
    o[6] = f2x, o[7] = f2y, o[8] = f2z;
    if (volume_on) {
      // dV/dx0 = (x1 x x2)/6 and cyclic.
      const double g = -sv / 6.0;
      o[0] += g * (p1[1] * p2[2] - p1[2] * p2[1]), o[1] += g * (p1[2] * p2[0] - p1[0] * p2[2]),
          o[2] += g * (p1[0] * p2[1] - p1[1] * p2[0]);
      o[3] += g * (p2[1] * p0[2] - p2[2] * p0[1]), o[4] += g * (p2[2] * p0[0] - p2[0] * p0[2]),
          o[5] += g * (p2[0] * p0[1] - p2[1] * p0[0]);
      o[6] += g * (p0[1] * p1[2] - p0[2] * p1[1]), o[7] += g * (p0[2] * p1[0] - p0[0] * p1[2]),
          o[8] += g * (p0[0] * p1[1] - p0[1] * p1[0]);
    }
  }
  gather_.add(contrib_, f);
  return e;
}

template TriangleEnergies TriangleTerms::accumulate<Skalak>(const Skalak*, const Points&, Points&) const;
template TriangleEnergies TriangleTerms::accumulate<NeoHookean>(const NeoHookean*, const Points&, Points&) const;

}  // namespace rbcx::membrane
