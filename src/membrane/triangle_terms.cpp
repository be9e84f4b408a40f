#include "membrane/triangle_terms.hpp"

#include <cmath>

#include "membrane/lanes.hpp"

namespace rbcx::membrane {

TriangleTerms::TriangleTerms(const Mesh& ref, const std::optional<ElasticLaw>& law, double k_area, double k_local_area,
                             double k_volume)
    : law_(law),
      k_area_(k_area),
      k_local_(k_local_area),
      k_volume_(k_volume),
      A0_(area(ref.nodes, ref.triangles)),
      V0_(volume(ref.nodes, ref.triangles)) {
  for (const Triangle& t : ref.triangles) {
    const ElasticElement m = elastic_element(ref.nodes, t);
    m11_.push_back(m.m11);
    m12_.push_back(m.m12);
    m22_.push_back(m.m22);
    inv_det_.push_back(m.inv_det);
    tri_area0_.push_back(m.A0);
    corners_.push_back({node_offset(t[0]), node_offset(t[1]), node_offset(t[2])});
  }
}

void TriangleTerms::set_moduli(const std::optional<ElasticLaw>& law, double k_area, double k_local_area, double k_volume) {
  // The terms switched on (accumulate's Switches) must stay the same.
  const bool same = law.has_value() == law_.has_value() && (!law || law->index() == law_->index()) &&
                    (k_area > 0.0) == (k_area_ > 0.0) && (k_local_area > 0.0) == (k_local_ > 0.0) &&
                    (k_volume > 0.0) == (k_volume_ > 0.0);
  if (!same) throw std::invalid_argument("a live change of the triangle terms keeps the same terms on");
  law_ = law;
  k_area_ = k_area;
  k_local_ = k_local_area;
  k_volume_ = k_volume;
}

TriangleEnergies TriangleTerms::add_forces(const NodeQuads& x, NodeQuads& f) const {
  if (!law_) return accumulate<Skalak>(nullptr, x.data(), f.data());
  return std::visit([&](const auto& law) { return accumulate(&law, x.data(), f.data()); }, *law_);
}

TriangleEnergies TriangleTerms::add_forces(const Points& x, Points& f) const {
  return add_through_quads(x, f, xq_, fq_, [this](const NodeQuads& xq, NodeQuads& fq) { return add_forces(xq, fq); });
}

namespace {
// What one triangle (or four, V = Lanes) needs besides its corners.
template <class V>
struct TriangleInput {
  V p[9];                        // corners x0, x1, x2
  V m11, m12, m22, inv_det, A0;  // reference element (Elasticity's), A0 also the local area's a0
};

// Twice the area and six times the signed volume of the tetrahedron with the origin.
template <class V>
[[gnu::always_inline]] inline void area_volume(const V (&p)[9], V& twice_area, V& six_volume) {
  const V e1x = p[3] - p[0], e1y = p[4] - p[1], e1z = p[5] - p[2];
  const V e2x = p[6] - p[0], e2y = p[7] - p[1], e2z = p[8] - p[2];
  const V nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
  twice_area = lane_sqrt(nx * nx + ny * ny + nz * nz);
  // x0 . (x1 x x2) = x0 . (e1 x e2): the other triple products repeat x0.
  six_volume = p[0] * nx + p[1] * ny + p[2] * nz;
}

struct Switches {
  bool elastic, area, local, volume;
  double global, sv, k_local;  // dE/dA, dE/dV, local modulus
};

// Corner forces out (x0, x1, x2; 9 values) of the terms that are on; returns the elastic energy
// and, in local_energy, the local area penalty's.
template <class V, class Law>
[[gnu::always_inline]] inline V triangle(const TriangleInput<V>& in, const Law* law, const Switches& sw, V (&out)[9],
                                         V& local_energy) {
  const V(&p)[9] = in.p;
  const V e1x = p[3] - p[0], e1y = p[4] - p[1], e1z = p[5] - p[2];
  const V e2x = p[6] - p[0], e2y = p[7] - p[1], e2z = p[8] - p[2];
  // Forces on corners 1 and 2; corner 0 gets what makes each term's sum vanish, except the
  // volume's, which depends on the positions themselves, not only on the edges.
  V f1x{}, f1y{}, f1z{}, f2x{}, f2y{}, f2z{}, elastic{};
  if (sw.elastic) {
    // Elasticity::accumulate: I1 = tr(Gr^-1 G) - 2, I2 = det G / det Gr - 1 (elastic.hpp).
    const V g11 = e1x * e1x + e1y * e1y + e1z * e1z, g12 = e1x * e2x + e1y * e2y + e1z * e2z,
            g22 = e2x * e2x + e2y * e2y + e2z * e2z;
    const V I1 = in.m11 * g11 + 2.0 * in.m12 * g12 + in.m22 * g22 - 2.0;
    const V I2 = (g11 * g22 - g12 * g12) * in.inv_det - 1.0;
    const LawValueOf<V> w = evaluate(*law, I1, I2);
    elastic = in.A0 * w.W;
    V a = 2.0 * in.A0 * w.dW_dI1, b = 2.0 * in.A0 * w.dW_dI2 * in.inv_det;
    if (law->area == ForceArea::deformed) {
      // Weighted by the present area J A0 (elastic.hpp, ForceArea); the same for every lane.
      const V J = lane_sqrt(I2 + 1.0);
      a = a * J;
      b = b * J;
    }
    // f1 = -(a (m11 e1 + m12 e2) + b (g22 e1 - g12 e2)), f2 = -(a (m12 e1 + m22 e2) + b (g11 e2 - g12 e1))
    const V c11 = a * in.m11 + b * g22, c12 = a * in.m12 - b * g12, c22 = a * in.m22 + b * g11;
    f1x = -(c11 * e1x + c12 * e2x), f1y = -(c11 * e1y + c12 * e2y), f1z = -(c11 * e1z + c12 * e2z);
    f2x = -(c12 * e1x + c22 * e2x), f2y = -(c12 * e1y + c22 * e2y), f2z = -(c12 * e1z + c22 * e2z);
  }
  local_energy = V{};
  if (sw.area) {
    // dA_t/dx1 = -1/2 n x e2, dA_t/dx2 = 1/2 n x e1 (n the unit normal; penalties.hpp).
    const V nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
    const V twice = lane_sqrt(nx * nx + ny * ny + nz * nz);
    V s = V{} + sw.global;
    if (sw.local) {
      const V d = 0.5 * twice - in.A0;
      s += sw.k_local * d / in.A0;
      local_energy = sw.k_local * d * d / (2.0 * in.A0);
    }
    const V h = 0.5 * s / twice;  // s/2 times the unit normal's 1/|n|
    f1x += h * (ny * e2z - nz * e2y), f1y += h * (nz * e2x - nx * e2z), f1z += h * (nx * e2y - ny * e2x);
    f2x -= h * (ny * e1z - nz * e1y), f2y -= h * (nz * e1x - nx * e1z), f2z -= h * (nx * e1y - ny * e1x);
  }
  out[0] = -(f1x + f2x), out[1] = -(f1y + f2y), out[2] = -(f1z + f2z);
  out[3] = f1x, out[4] = f1y, out[5] = f1z;
  out[6] = f2x, out[7] = f2y, out[8] = f2z;
  if (sw.volume) {
    // dV/dx0 = (x1 x x2)/6 and cyclic.
    const double g = -sw.sv / 6.0;
    out[0] += g * (p[4] * p[8] - p[5] * p[7]), out[1] += g * (p[5] * p[6] - p[3] * p[8]),
        out[2] += g * (p[3] * p[7] - p[4] * p[6]);
    out[3] += g * (p[7] * p[2] - p[8] * p[1]), out[4] += g * (p[8] * p[0] - p[6] * p[2]),
        out[5] += g * (p[6] * p[1] - p[7] * p[0]);
    out[6] += g * (p[1] * p[5] - p[2] * p[4]), out[7] += g * (p[2] * p[3] - p[0] * p[5]),
        out[8] += g * (p[0] * p[4] - p[1] * p[3]);
  }
  return elastic;
}
}  // namespace

template <class Law>
TriangleEnergies TriangleTerms::accumulate(const Law* law, const Lanes* X, Lanes* F) const {
  const int nt = static_cast<int>(corners_.size());
  // Corners (and reference data) of triangles k0 .. k0 + lanes - 1 into the lanes of `in`.
  auto load = [&](auto& in, int k0) {
    constexpr int lanes = sizeof(in.A0) / sizeof(double);
    for (int j = 0; j < 3; ++j) {
      NodeOffset off[lanes];
      for (int l = 0; l < lanes; ++l) off[l] = corners_[k0 + l][j];
      gather(X, off, in.p[3 * j], in.p[3 * j + 1], in.p[3 * j + 2]);
    }
    load_lanes(m11_.data() + k0, in.m11);
    load_lanes(m12_.data() + k0, in.m12);
    load_lanes(m22_.data() + k0, in.m22);
    load_lanes(inv_det_.data() + k0, in.inv_det);
    load_lanes(tri_area0_.data() + k0, in.A0);
  };
  TriangleEnergies e;
  Switches sw{law != nullptr, k_area_ > 0.0 || k_local_ > 0.0, k_local_ > 0.0, k_volume_ > 0.0, 0.0, 0.0, k_local_};
  // The global penalties need the totals before any force: a first pass. Sums (here and of the
  // energies below) run per lane, then over the lanes and the rest: the same order on any
  // machine, and no chain of scalar additions for the loop to wait on.
  if (k_area_ > 0.0 || k_volume_ > 0.0) {
    Lanes A4{}, V4{};
    double A1 = 0.0, V1 = 0.0;
    auto totals = [&](auto zero, int k0, auto& A, auto& V6) {
      TriangleInput<decltype(zero)> in;
      load(in, k0);
      decltype(zero) twice, six;
      area_volume(in.p, twice, six);
      A += twice;
      V6 += six;
    };
    int k = 0;
    for (; k + lane_count <= nt; k += lane_count) totals(Lanes{}, k, A4, V4);
    for (; k < nt; ++k) totals(0.0, k, A1, V1);
    const double A = 0.5 * (lane_sum(A4) + A1);
    const double V = (lane_sum(V4) + V1) / 6.0;
    sw.global = k_area_ * (A - A0_) / A0_;
    sw.sv = k_volume_ * (V - V0_) / V0_;
    e.area = k_area_ * (A - A0_) * (A - A0_) / (2.0 * A0_);
    e.volume = k_volume_ * (V - V0_) * (V - V0_) / (2.0 * V0_);
  }
  Lanes elastic4{}, local4{};
  double elastic1 = 0.0, local1 = 0.0;
  auto forces = [&](auto zero, int k0, auto& elastic, auto& local_area) {
    using V = decltype(zero);
    constexpr int lanes = sizeof(V) / sizeof(double);
    TriangleInput<V> in;
    load(in, k0);
    V out[9], local;
    elastic += triangle(in, law, sw, out, local);
    local_area += local;
    // Straight into f, triangle by triangle (a fixed order; see Bending::accumulate).
    Lanes r[3][lanes];
    for (int j = 0; j < 3; ++j) quads_of(out[3 * j], out[3 * j + 1], out[3 * j + 2], r[j]);
    for (int l = 0; l < lanes; ++l)
      for (int j = 0; j < 3; ++j) at(F, corners_[k0 + l][j]) += r[j][l];
  };
  int k = 0;
  for (; k + lane_count <= nt; k += lane_count) forces(Lanes{}, k, elastic4, local4);
  for (; k < nt; ++k) forces(0.0, k, elastic1, local1);
  e.elastic = lane_sum(elastic4) + elastic1;
  e.area += lane_sum(local4) + local1;
  return e;
}

template TriangleEnergies TriangleTerms::accumulate<Skalak>(const Skalak*, const Lanes*, Lanes*) const;
template TriangleEnergies TriangleTerms::accumulate<NeoHookean>(const NeoHookean*, const Lanes*, Lanes*) const;

}  // namespace rbcx::membrane
