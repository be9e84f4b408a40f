#pragma once
// Four elements at once for the membrane's element loops, with GCC's vector extensions (AVX2
// under the project's -march=x86-64-v3): GCC does not vectorise these loops itself (indexed
// loads of the corners; with them the cost model declines), so they are written once as
// templates on the value type and run on `Lanes` for blocks of four elements and on double for
// the rest. Each lane computes exactly what the double version computes.
#include <cmath>
#include <cstdint>
#include <vector>

#include "membrane/mesh.hpp"

namespace rbcx::membrane {

using Lanes = double __attribute__((vector_size(32)));
inline constexpr int lane_count = 4;

inline double lane_sqrt(double v) { return std::sqrt(v); }
inline Lanes lane_sqrt(Lanes v) { return Lanes{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])}; }

// v = p[0 .. lanes - 1], one (unaligned) vector load for a Lanes: filling lanes one by one
// goes through the stack, and the vector read back waits for the four scalar writes.
inline void load_lanes(const double* p, double& v) { v = *p; }
inline void load_lanes(const double* p, Lanes& v) { __builtin_memcpy(&v, p, sizeof v); }
inline void store_lanes(double* p, double v) { *p = v; }
inline void store_lanes(double* p, Lanes v) { __builtin_memcpy(p, &v, sizeof v); }

// Sum of the lanes, in a fixed order.
inline double lane_sum(Lanes v) { return (v[0] + v[1]) + (v[2] + v[3]); }

// Node coordinates as (x, y, z, 0) quads, one vector per node. Four elements' corner j are then
// four vector loads and a 4 x 4 transpose, and their forces a transpose and four vector
// additions: with scalar loads into lanes (12 per corner, each read back through the stack)
// and scalar adds out of them, the element loops spent more time moving numbers than on the
// mechanics.
using NodeQuads = std::vector<Lanes>;
void to_quads(const Points& x, NodeQuads& q);    // q = x, sized to fit
void add_quads(const NodeQuads& q, Points& f);   // f += q

// The Points face of a term that works on quads: add(xq, fq) on x as quads and zero forces,
// whose result is then added to f; returns what add returns. xq and fq are the caller's
// scratch (no allocation after the first call).
template <class Add>
auto add_through_quads(const Points& x, Points& f, NodeQuads& xq, NodeQuads& fq, Add&& add) {
  to_quads(x, xq);
  fq.assign(xq.size(), Lanes{});
  const auto result = add(xq, fq);
  add_quads(fq, f);
  return result;
}

using LaneIndex = long long __attribute__((vector_size(32)));

// Two quads' lanes picked by constant indices (0-3 the first, 4-7 the second): GCC's and
// clang's spellings of the same shuffle (clang builds the fuzzers, scripts/fuzz).
#if defined(__clang__)
#define RBCX_SHUFFLE(a, b, i0, i1, i2, i3) __builtin_shufflevector(a, b, i0, i1, i2, i3)
#else
#define RBCX_SHUFFLE(a, b, i0, i1, i2, i3) __builtin_shuffle(a, b, LaneIndex{i0, i1, i2, i3})
#endif

// A node's place in a NodeQuads as a byte offset: the element loops keep their corners so, as
// an index cost two instructions per corner and access (sign extension, scaling by 32 bytes;
// x86 addressing scales by 8 at most), a tenth of the loops' instructions.
using NodeOffset = std::uint32_t;
inline NodeOffset node_offset(int node) { return static_cast<NodeOffset>(node) * sizeof(Lanes); }
inline int node_of(NodeOffset o) { return static_cast<int>(o / sizeof(Lanes)); }
[[gnu::always_inline]] inline const Lanes& at(const Lanes* q, NodeOffset o) {
  return *reinterpret_cast<const Lanes*>(reinterpret_cast<const char*>(q) + o);
}
[[gnu::always_inline]] inline Lanes& at(Lanes* q, NodeOffset o) {
  return *reinterpret_cast<Lanes*>(reinterpret_cast<char*>(q) + o);
}

// Corner coordinates of four elements: x[l], y[l], z[l] of the node at off[l].
[[gnu::always_inline]] inline void gather(const Lanes* q, const NodeOffset (&off)[4], Lanes& x, Lanes& y, Lanes& z) {
  const Lanes r0 = at(q, off[0]), r1 = at(q, off[1]), r2 = at(q, off[2]), r3 = at(q, off[3]);
  const Lanes t0 = RBCX_SHUFFLE(r0, r1, 0, 4, 2, 6);  // x0 x1 z0 z1
  const Lanes t1 = RBCX_SHUFFLE(r0, r1, 1, 5, 3, 7);  // y0 y1 .  .
  const Lanes t2 = RBCX_SHUFFLE(r2, r3, 0, 4, 2, 6);  // x2 x3 z2 z3
  const Lanes t3 = RBCX_SHUFFLE(r2, r3, 1, 5, 3, 7);  // y2 y3 .  .
  x = RBCX_SHUFFLE(t0, t2, 0, 1, 4, 5);
  y = RBCX_SHUFFLE(t1, t3, 0, 1, 4, 5);
  z = RBCX_SHUFFLE(t0, t2, 2, 3, 6, 7);
}
[[gnu::always_inline]] inline void gather(const Lanes* q, const NodeOffset (&off)[1], double& x, double& y, double& z) {
  const Lanes& r = at(q, off[0]);
  x = r[0], y = r[1], z = r[2];
}

// The inverse: the quad (x[l], y[l], z[l], 0) of each lane l, to be added to its node.
[[gnu::always_inline]] inline void quads_of(Lanes x, Lanes y, Lanes z, Lanes (&r)[4]) {
  const Lanes zero{};
  const Lanes t0 = RBCX_SHUFFLE(x, y, 0, 4, 2, 6);     // x0 y0 x2 y2
  const Lanes t1 = RBCX_SHUFFLE(x, y, 1, 5, 3, 7);     // x1 y1 x3 y3
  const Lanes t2 = RBCX_SHUFFLE(z, zero, 0, 4, 2, 6);  // z0 0 z2 0
  const Lanes t3 = RBCX_SHUFFLE(z, zero, 1, 5, 3, 7);  // z1 0 z3 0
  r[0] = RBCX_SHUFFLE(t0, t2, 0, 1, 4, 5);
  r[1] = RBCX_SHUFFLE(t1, t3, 0, 1, 4, 5);
  r[2] = RBCX_SHUFFLE(t0, t2, 2, 3, 6, 7);
  r[3] = RBCX_SHUFFLE(t1, t3, 2, 3, 6, 7);
}
[[gnu::always_inline]] inline void quads_of(double x, double y, double z, Lanes (&r)[1]) { r[0] = Lanes{x, y, z, 0.0}; }

}  // namespace rbcx::membrane
