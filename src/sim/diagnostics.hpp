#pragma once
// What a run measures of the cell's shape (seed section 3, Fig. 5).
//
// D_xy and theta come from the cell's cross-section with the shear plane through its centroid
// (z = z_c): the section polygon's area A and principal second moments J1 >= J2 define the
// ellipse with the same moments, semi-axes L1 = 2 sqrt(J1/A), L2 = 2 sqrt(J2/A), and
//   D_xy = (L1 - L2) / (L1 + L2),  theta = angle of the L1 axis from the flow direction x,
// in (-90, 90] degrees. The section is exact for the flat-triangle surface (Green's theorem on
// the cut segments), so it is as smooth in time as the mesh motion.
#include <vector>

#include "membrane/mesh.hpp"

namespace rbcx::sim {

struct Section {
  double area = 0;
  double cx = 0, cy = 0;  // centroid in the plane
  double L1 = 0, L2 = 0;  // semi-axes of the equivalent ellipse
  double D_xy = 0;
  double theta_deg = 0;
};

Section shear_plane_section(const membrane::Points& x, const std::vector<membrane::Triangle>& t, double z0);

// Angle of point p about (cx, cy) in the shear plane, degrees in (-180, 180].
double angle_deg(double px, double py, double cx, double cy);

}  // namespace rbcx::sim
