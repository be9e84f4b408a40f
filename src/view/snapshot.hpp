#pragma once
// A snapshot: the plain copy of what drawing needs, taken from a results file or handed over by
// the solver thread. Lengths are in R about the box centre, velocities in gammadot R.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace rbcx::view {

// A velocity field on a regular grid in the shear plane: node (i, j) sits at
// (x0 + i h, y0 + j h); u holds (ux, uy) per node, i fastest.
struct PlaneField {
  int nx = 0, ny = 0;
  double x0 = 0, y0 = 0, h = 1;
  std::vector<double> u;
  bool empty() const { return nx == 0; }
  // Bilinear interpolation; false outside the grid.
  bool at(double x, double y, double& ux, double& uy) const;
};

struct Snapshot {
  double t_star = 0, G = 0, C = 1;
  double D_xy = 0, theta_deg = 0;
  Eigen::Matrix3Xd positions;                   // 3 x Nn
  Eigen::Matrix3Xd reference;                   // 3 x Nn, the unstressed cell (for strains)
  std::vector<std::array<int, 3>> triangles;
  int marker = -1;                              // node index, or -1 for none
  double box = 10;                              // edge of the box in R
  PlaneField flow;                              // empty if the run stored none
};

}  // namespace rbcx::view
