#include "sim/slice.hpp"

namespace rbcx::sim {

template <class T>
VelocitySlice centre_slice(const lattice::Lattice<T>& lat) {
  const lattice::Params& p = lat.params();
  VelocitySlice s;
  s.nx = p.nx;
  s.ny = p.ny;
  s.u.assign(2 * static_cast<std::size_t>(p.nx) * p.ny, 0.0);
  const int z0 = (p.nz - 1) / 2, z1 = p.nz / 2;  // equal when nz is odd
  const double w = z0 == z1 ? 1.0 : 0.5;
  for (int y = 0; y < p.ny; ++y)
    for (int x = 0; x < p.nx; ++x) {
      double* out = &s.u[2 * (static_cast<std::size_t>(x) + static_cast<std::size_t>(p.nx) * y)];
      for (int z : {z0, z1}) {
        const lattice::Macro m = lat.macro(x, y, z);
        out[0] += w * m.u[0];
        out[1] += w * m.u[1];
        if (z0 == z1) break;
      }
    }
  return s;
}

template VelocitySlice centre_slice(const lattice::Lattice<double>&);
template VelocitySlice centre_slice(const lattice::Lattice<float>&);

}  // namespace rbcx::sim
