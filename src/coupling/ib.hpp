#pragma once
// Immersed-boundary transfer between membrane nodes and the lattice (seed eq. 8-11).
// Positions are in lattice coordinates: cell (i, j, k) is centred at (i, j, k). x and z are
// periodic (and y too when the lattice has no walls); with walls, kernel weights that would fall
// beyond them are dropped (a node that close to a wall is flagged by the run's checks first).
#include <vector>

#include "coupling/delta.hpp"
#include "lattice/lattice.hpp"
#include "membrane/mesh.hpp"

namespace rbcx::coupling {

using membrane::Points;

// Spreads nodal forces F (3 x Nn, force per node) into the lattice's force-density field
// (seed eq. 8: f(x) = sum_s F_s delta(x - X_s), dx = 1). Remembers the block of cells it wrote,
// so the next call clears only those instead of the whole field. Parallel over the box's
// z-planes: each plane is cleared and summed by one thread, bucket by bucket of the nodes whose
// stencils start in a plane, each bucket in node order: the same sums for any thread count.

// The 3-D stencil of one node: per axis the first lattice node and the weights.
struct Stencil3 {
  Stencil1D s[3];
};
// A node's stencil with its force, as spreading reads them plane by plane.
struct SpreadNode {
  Stencil3 s;
  double f[3];
  int node;  // its column in X and F
};
// A block of cells, unwrapped and inclusive; empty while hi < lo.
struct Block {
  int lo[3] = {0, 0, 0}, hi[3] = {-1, -1, -1};
};

template <class T>
class Spreader {
 public:
  explicit Spreader(Kernel k) : kernel_(k) {}
  void spread(const Points& X, const Points& F, lattice::Lattice<T>& lat);
  // spread() in two halves: plan_rows tells the lattice which rows the nodes at X will force
  // (the block of their stencils), so it may relax the others before the forces exist;
  // spread_planned then clears the last block and spreads F from the same X. Together the
  // same as spread().
  void plan_rows(const Points& X, lattice::Lattice<T>& lat);
  void spread_planned(const Points& X, const Points& F, lattice::Lattice<T>& lat);
  Kernel kernel() const { return kernel_; }
  // The nodes of the last spread in plane order, with their stencils (interpolate_kept reuses
  // them).
  const std::vector<SpreadNode>& packed() const { return packed_; }

 private:
  Kernel kernel_;
  Block block_;                          // the block the last call wrote (or plan_rows chose)
  Block old_block_;                      // the one before it, to clear
  // Kept between calls (no reallocation): nodes sorted by their first z-plane with stencils
  // and forces, where each plane's bucket starts, each node's first plane.
  std::vector<SpreadNode> packed_;
  std::vector<int> plane_start_, fill_, first_plane_;
};

// Interpolates the lattice velocity (the Guo velocity, including the half-force shift of the
// force field currently in the lattice; reference notes 6.6) to the nodes: seed eq. 11.
// From the populations at every stencil point: the reference for interpolate_kept, which the
// coupled step uses.
template <class T>
void interpolate(const lattice::Lattice<T>& lat, const Points& X, Kernel k, Points& U);

// The same interpolation from the velocity the last lattice step kept (Lattice::
// kept_velocity_row), at the positions `sp` last spread from: the velocity of the state before
// that step, the one interpolate() would have read then, without reading the populations
// again. Throws std::logic_error if a stencil reaches a row without a kept velocity (the
// lattice stepped since another spread, or was never stepped).
template <class T>
void interpolate_kept(const lattice::Lattice<T>& lat, const Spreader<T>& sp, Points& U);

}  // namespace rbcx::coupling
