#pragma once
// Bending by dihedral angles (Kantor & Nelson 1987 form, as in Mirheo's "Kantor" kernel):
//   E = kb sum_edges [ 1 - cos(theta_e - theta0_e) ],   theta = angle between the normals of the
// two triangles at an edge (positive where the surface is convex).
//
// Calibration, by the fluid-free tests (tests/membrane/test_bending_modes.cpp): kb = 4 kappa / sqrt 3.
// For equilateral triangles of edge l, theta_e = (l / sqrt 3) k_e, k_e the surface's curvature
// across the edge; with 2 sqrt(3) / l^2 edges per area and the three edge directions averaged,
// (kb/2) sum theta_e^2 becomes the energy density (kb / sqrt 3)(3/2 H^2 - 1/2 K). That is
// Helfrich's 2 kappa H^2 for kb = 4 kappa / sqrt 3, plus a Gaussian term -(2 kappa / 3) K whose
// integral the topology fixes: it lowers the sphere's energy to 2/3 of 8 pi kappa but adds no
// force. (The sphere-energy calibration kb = 2 sqrt(3) kappa of the reference notes, 6.2, makes
// every shape mode 1.5 times too stiff.)
// Spontaneous curvature: theta0_e = c0 L_e / (2 sqrt 3), L_e the reference edge length, which
// turns H^2 into (H - c0/2)^2; the Gaussian term then becomes (c1 - c0/2)(c2 - c0/2), which is
// not topological, so the dihedral model is Helfrich's only for c0 = 0.
#include <vector>

#include "membrane/bending.hpp"

namespace rbcx::membrane {

class DihedralBending final : public Bending {
 public:
  DihedralBending(const Mesh& reference, double kappa, double c0);

  using Bending::add_forces;
  double add_forces(const NodeQuads& x, NodeQuads& f) const override;
  double energy(const Points& x) const override;
  // Discrete mean curvature H_i = (1 / 4 A_i) sum over edges at i of theta_e |e| (Steiner's
  // formula shared between the edge's two ends; A_i = one third of the adjacent triangle areas).
  // Positive where convex; uses the same dihedral angles as the energy.
  std::vector<double> mean_curvature(const Points& x) const override;
  double kb() const { return kb_; }

 private:
  // Per hinge: edge (a, b), wings c, d: triangle (a, b, c) and triangle (b, a, d), both
  // counter-clockwise, as offsets into NodeQuads; cos and sin of the reference angle theta0
  // (in arrays, four at a load).
  struct HingeCorners {
    NodeOffset v[4];  // a, b, c, d
  };
  double accumulate(const Lanes* x, Lanes* f) const;

  std::vector<HingeCorners> corners_;
  std::vector<double> cos0_, sin0_;
  std::vector<Triangle> tri_;
  double kb_;
};

}  // namespace rbcx::membrane
