#include "membrane/helfrich.hpp"

#include <cmath>

namespace rbcx::membrane {

namespace {
// Three coordinates of one element (double) or four (Lanes), with the few operations the
// passes need; always inlined, so the components stay in registers.
template <class V>
struct P3 {
  V x, y, z;
};
template <class V>
[[gnu::always_inline]] inline P3<V> operator-(const P3<V>& a, const P3<V>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
[[gnu::always_inline]] inline P3<V> operator+(const P3<V>& a, const P3<V>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
[[gnu::always_inline]] inline P3<V> operator-(V s, const P3<V>& a) {  // s - a, for V{} - a
  return {s - a.x, s - a.y, s - a.z};
}
template <class V>
[[gnu::always_inline]] inline P3<V> operator*(V s, const P3<V>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class V>
[[gnu::always_inline]] inline V dot(const P3<V>& a, const P3<V>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class V>
[[gnu::always_inline]] inline P3<V> cross(const P3<V>& a, const P3<V>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline double lane_of(double v, int) { return v; }
inline double lane_of(Lanes v, int l) { return v[l]; }

// Per-node scalars of the element corners at off[] into lanes.
inline void node_values(const double* a, const NodeOffset (&off)[1], double& v) { v = a[node_of(off[0])]; }
inline void node_values(const double* a, const NodeOffset (&off)[4], Lanes& v) {
  v = Lanes{a[node_of(off[0])], a[node_of(off[1])], a[node_of(off[2])], a[node_of(off[3])]};
}

// Both passes walk the hinges and the triangles four at a time in vector lanes, then the rest
// one by one (the same arithmetic), adding into the per-node sums in element order:
// fn(Lanes{}, k) for each block of four from k, fn(0.0, k) for each of the rest.
template <class Fn>
void in_blocks(std::size_t count, Fn&& fn) {
  const int n = static_cast<int>(count);
  int k = 0;
  for (; k + lane_count <= n; k += lane_count) fn(Lanes{}, k);
  for (; k < n; ++k) fn(0.0, k);
}

// off[j][l] = the offset of corner j of element k0 + l.
template <int J, int lanes>
[[gnu::always_inline]] inline void corner_offsets(const std::vector<HelfrichBending::Corners<J>>& c, int k0,
                                                  NodeOffset (&off)[J][lanes]) {
  for (int j = 0; j < J; ++j)
    for (int l = 0; l < lanes; ++l) off[j][l] = c[static_cast<std::size_t>(k0 + l)].v[j];
}

template <class V, int n>
[[gnu::always_inline]] inline P3<V> corner(const Lanes* X, const NodeOffset (&off)[n]) {
  P3<V> p;
  gather(X, off, p.x, p.y, p.z);
  return p;
}

template <int n>
[[gnu::always_inline]] inline void add_corner(Lanes* F, const NodeOffset (&off)[n], const P3<Lanes>& v) {
  Lanes r[4];
  quads_of(v.x, v.y, v.z, r);
  for (int l = 0; l < n; ++l) at(F, off[l]) += r[l];
}
template <int n>
[[gnu::always_inline]] inline void add_corner(Lanes* F, const NodeOffset (&off)[n], const P3<double>& v) {
  at(F, off[0]) += Lanes{v.x, v.y, v.z, 0.0};
}

// atan2(s, c) in lanes, for angles short of +-pi: three half-angle steps t -> t / (1 + sqrt(1 + t^2))
// (tan(theta/2) = s / (r + c) first) bring tan(theta/8) below tan(pi/16) = 0.199 for |theta| <=
// pi/2, where the Taylor series of atan to t^21 is exact to 1e-17 (still 1e-10 at pi).
template <class V>
[[gnu::always_inline]] inline V lane_atan2(V s, V c) {
  V t = s / (lane_sqrt(s * s + c * c) + c);
  t = t / (1.0 + lane_sqrt(1.0 + t * t));
  t = t / (1.0 + lane_sqrt(1.0 + t * t));
  const V z = t * t;
  V p = V{} + 1.0 / 21.0;
  for (int k = 9; k >= 0; --k) p = ((k % 2 ? -1.0 : 1.0) / (2 * k + 1)) + z * p;
  return 8.0 * t * p;
}
}  // namespace

HelfrichBending::HelfrichBending(const Mesh& ref, double kappa, double c0) : kappa_(kappa), H0_(0.5 * c0) {
  for (const Hinge& h : hinges(ref)) hinges_.push_back({{node_offset(h.a), node_offset(h.b), node_offset(h.c), node_offset(h.d)}});
  for (const Triangle& t : ref.triangles) tri_.push_back({{node_offset(t[0]), node_offset(t[1]), node_offset(t[2])}});
}

void HelfrichBending::set_kappa(double kappa) {
  if (!(kappa > 0.0 && std::isfinite(kappa))) throw std::invalid_argument("bending modulus must be positive and finite");
  kappa_ = kappa;
}

double HelfrichBending::curvatures(const NodeQuads& xq, bool templates) const {
  const Lanes* X = xq.data();
  const std::size_t nn = xq.size();
  M_.assign(nn, 0.0);
  A_.assign(nn, 0.0);
  H_.resize(nn);
  h2_.resize(nn);
  // Voronoi areas: corner m's angle gives each end of its opposite edge cot(theta_m) L_m^2 / 8,
  // cot(theta_m) = D_m / S with S = |e01 x e02| the same at every corner.
  in_blocks(tri_.size(), [&](auto zero, int k0) {
    using V = decltype(zero);
    constexpr int lanes = sizeof(V) / sizeof(double);
    NodeOffset off[3][lanes];
    corner_offsets(tri_, k0, off);
    const P3<V> p0 = corner<V>(X, off[0]), p1 = corner<V>(X, off[1]), p2 = corner<V>(X, off[2]);
    const P3<V> e01 = p1 - p0, e02 = p2 - p0, e12 = p2 - p1;
    const P3<V> n = cross(e01, e02);
    const V s8 = 0.125 / lane_sqrt(dot(n, n));
    const V q0 = dot(e01, e02) * dot(e12, e12) * s8;   // corner 0: its edge 1-2
    const V q1 = -dot(e12, e01) * dot(e02, e02) * s8;  // corner 1: edge 2-0
    const V q2 = dot(e02, e12) * dot(e01, e01) * s8;   // corner 2: edge 0-1
    const V a0 = q1 + q2, a1 = q0 + q2, a2 = q0 + q1;
    for (int l = 0; l < lanes; ++l) {
      A_[node_of(off[0][l])] += lane_of(a0, l);
      A_[node_of(off[1][l])] += lane_of(a1, l);
      A_[node_of(off[2][l])] += lane_of(a2, l);
    }
  });
  // Edge terms: theta, and L theta / 4 into both ends' M, added in a loop of their own (added
  // lane by lane inside the vector loop, a node's sum waited on the last hinge's store: 6% of
  // the bending time; the areas' sums above gain nothing so, and stay). With `templates`, also
  // the hinge's gradient of L theta at its four corners, so that the force pass only scales it
  // by the two ends' curvatures and spares its corner loads and geometry, a quarter of the
  // bending time (Bridson, Marino & Fedkiw 2003 for grad theta: the wings along their
  // triangle's normal, the edge ends share the rest):
  //   grad_a theta = (b - c).u g1 + (b - d).u g2, grad_b theta = (c - a).u g1 + (d - a).u g2,
  //   grad_c theta = -L g1, grad_d theta = -L g2;  grad_a L = -u, grad_b L = u,
  // with u = e / L and g_k = n_k / |n_k|^2.
  const std::size_t nh = hinges_.size();
  share_.resize(nh);
  if (templates) grad_.resize(nh * grad_width);
  in_blocks(nh, [&](auto zero, int k0) {
    using V = decltype(zero);
    constexpr int lanes = sizeof(V) / sizeof(double);
    NodeOffset off[4][lanes];
    corner_offsets(hinges_, k0, off);
    const P3<V> a = corner<V>(X, off[0]);
    const P3<V> e = corner<V>(X, off[1]) - a, c = corner<V>(X, off[2]) - a, d = corner<V>(X, off[3]) - a;
    const P3<V> n1 = cross(e, c), n2 = cross(d, e);
    const V L = lane_sqrt(dot(e, e));
    const V th = lane_atan2(dot(cross(n1, n2), e) / L, dot(n1, n2));
    store_lanes(share_.data() + k0, 0.25 * L * th);
    if (!templates) return;
    const V inv_L = 1.0 / L;
    const P3<V> g1 = (1.0 / dot(n1, n1)) * n1, g2 = (1.0 / dot(n2, n2)) * n2;
    const V ca = dot(c, e) * inv_L, da = dot(d, e) * inv_L;  // (c - a).u, (d - a).u
    const V tL = th * inv_L;
    const P3<V> t[4] = {(L * (L - ca)) * g1 + (L * (L - da)) * g2 + (V{} - tL) * e,
                        (L * ca) * g1 + (L * da) * g2 + tL * e, (V{} - L * L) * g1, (V{} - L * L) * g2};
    double* out = grad_.data() + static_cast<std::size_t>(k0) * grad_width;
    for (int j = 0; j < 4; ++j) {
      store_lanes(out + (3 * j + 0) * lanes, t[j].x);
      store_lanes(out + (3 * j + 1) * lanes, t[j].y);
      store_lanes(out + (3 * j + 2) * lanes, t[j].z);
    }
  });
  for (std::size_t k = 0; k < nh; ++k) {
    M_[node_of(hinges_[k].v[0])] += share_[k];
    M_[node_of(hinges_[k].v[1])] += share_[k];
  }
  double E = 0.0;
  for (std::size_t i = 0; i < nn; ++i) {
    H_[i] = M_[i] / A_[i];
    h2_[i] = H_[i] * H_[i] - H0_ * H0_;
    E += A_[i] * (H_[i] - H0_) * (H_[i] - H0_);
  }
  return 2.0 * kappa_ * E;
}

double HelfrichBending::add_forces(const NodeQuads& xq, NodeQuads& fq) const {
  const double E = curvatures(xq, true);
  const Lanes* X = xq.data();
  Lanes* F = fq.data();
  // Through M: each edge's L theta enters M_a and M_b with weight 1/4, so dE/d(L theta) =
  // kappa (H_a + H_b - 2 H0): the force at each corner is -that times the kept gradient.
  in_blocks(hinges_.size(), [&](auto zero, int k0) {
    using V = decltype(zero);
    constexpr int lanes = sizeof(V) / sizeof(double);
    NodeOffset off[4][lanes];
    corner_offsets(hinges_, k0, off);
    V Ha, Hb;
    node_values(H_.data(), off[0], Ha);
    node_values(H_.data(), off[1], Hb);
    const V w = -kappa_ * (Ha + Hb - 2.0 * H0_);
    const double* in = grad_.data() + static_cast<std::size_t>(k0) * grad_width;
    for (int j = 0; j < 4; ++j) {
      P3<V> t;
      load_lanes(in + (3 * j + 0) * lanes, t.x);
      load_lanes(in + (3 * j + 1) * lanes, t.y);
      load_lanes(in + (3 * j + 2) * lanes, t.z);
      add_corner(F, off[j], w * t);
    }
  });
  // Through A: dE/dA_i = -2 kappa (H_i^2 - H0^2). Per corner m, with u = p_a - p_m, v = p_b - p_m
  // (a, b the ends of the opposite edge ed_m = p_b - p_a), D_m = u.v, Q_m = |ed_m|^2 and S = |n|
  // twice the triangle's area: cot(theta_m) Q_m = D_m Q_m / S enters A_a and A_b with weight 1/8,
  // so the triangle's share of -E is P / S with P = sum_m w_m D_m Q_m, w_m = kappa (h_a + h_b) / 4,
  // and the force on node j is
  //   f_j = (1/S) sum_m w_m (Q_m grad_j D_m + D_m grad_j Q_m) - (P / S^2) grad_j S,
  // grad D_m: v at a, u at b, -(u + v) at m; grad Q_m: -2 ed_m at a, 2 ed_m at b;
  // grad_j S = n^ x ed_j (one per node, shared by the three corners).
  in_blocks(tri_.size(), [&](auto zero, int k0) {
    using V = decltype(zero);
    constexpr int lanes = sizeof(V) / sizeof(double);
    NodeOffset off[3][lanes];
    corner_offsets(tri_, k0, off);
    const P3<V> p[3] = {corner<V>(X, off[0]), corner<V>(X, off[1]), corner<V>(X, off[2])};
    V h[3];
    for (int j = 0; j < 3; ++j) node_values(h2_.data(), off[j], h[j]);
    P3<V> g[3] = {{V{}, V{}, V{}}, {V{}, V{}, V{}}, {V{}, V{}, V{}}};
    // Edges ed_m opposite corner m (ed_0 = p2 - p1, cyclic): corner m has u = ed_{m+2} and
    // v = -ed_{m+1}.
    const P3<V> ed[3] = {p[2] - p[1], p[0] - p[2], p[1] - p[0]};
    const P3<V> n = cross(ed[2], ed[0]);
    const V inv_S = 1.0 / lane_sqrt(dot(n, n));
    V P = V{};
    for (int m = 0; m < 3; ++m) {
      const int ia = (m + 1) % 3, ib = (m + 2) % 3;
      const V w = (0.25 * kappa_) * (h[ia] + h[ib]);
      const V D = -dot(ed[ib], ed[ia]), Q = dot(ed[m], ed[m]);
      const V wQ = w * Q, wD2 = 2.0 * w * D;
      P = P + w * D * Q;
      g[ia] = g[ia] - (wQ * ed[ia]) - (wD2 * ed[m]);
      g[ib] = g[ib] + (wQ * ed[ib]) + (wD2 * ed[m]);
      g[m] = g[m] + wQ * (ed[ia] - ed[ib]);
    }
    const V s = P * inv_S * inv_S;
    const P3<V> nh = inv_S * n;
    for (int j = 0; j < 3; ++j) add_corner(F, off[j], inv_S * g[j] - s * cross(nh, ed[j]));
  });
  return E;
}

double HelfrichBending::energy(const Points& x) const {
  to_quads(x, xq_);
  return curvatures(xq_, false);
}

std::vector<double> HelfrichBending::mean_curvature(const Points& x) const {
  to_quads(x, xq_);
  curvatures(xq_, false);
  return H_;
}

}  // namespace rbcx::membrane
