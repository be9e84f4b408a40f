#pragma once
// The velocity field in the shear plane through the box centre, the field the renderer draws
// streamlines in (seed Fig. 8). Lattice units; converting to gammadot R is the caller's edge.
#include <vector>

#include "lattice/lattice.hpp"

namespace rbcx::sim {

struct VelocitySlice {
  int nx = 0, ny = 0;
  std::vector<double> u;  // (ux, uy) per cell, x fastest: u[2 (x + nx y) + c]
  double ux(int x, int y) const { return u[2 * (static_cast<std::size_t>(x) + static_cast<std::size_t>(nx) * y)]; }
  double uy(int x, int y) const { return u[2 * (static_cast<std::size_t>(x) + static_cast<std::size_t>(nx) * y) + 1]; }
};

// The plane z = (nz - 1)/2 (cell-centred coordinates): one lattice plane when nz is odd, the mean
// of the two planes either side when it is even. Velocities are the lattice's macroscopic ones
// (Guo: with the half-force correction of the force field last spread).
template <class T>
VelocitySlice centre_slice(const lattice::Lattice<T>& lat);

}  // namespace rbcx::sim
