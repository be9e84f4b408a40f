#pragma once
// Helfrich bending (Helfrich 1973), E = kappa/2 int (2H - c0)^2 dA, on Juelicher's discrete mean
// curvature (Juelicher 1996; the "Juelicher" kernel of Mirheo, Bian et al. 2020, without its
// area-difference term):
//   H_i = M_i / A_i,  M_i = 1/4 sum over edges e at i of L_e theta_e,  A_i its Voronoi area
//   (Meyer et al. 2003: 1/8 sum over its edges of (cot alpha + cot beta) L^2),
//   E = 2 kappa sum_i A_i (H_i - H0)^2,  H0 = c0 / 2.
// Why this form and not Meyer et al.'s cotangent mean-curvature normal: sum L_e theta_e is
// Steiner's integral of 2H over the edge's neighbourhood, exact for any polyhedron, and its
// gradient is exact in closed form from the dihedral angle, edge length and cotangent
// gradients, so forces are -grad E to roundoff. Why Voronoi areas and not a third of each
// triangle (Juelicher's and Mirheo's choice): on the icosphere the one-third rule puts H 14.6%
// high at the twelve five-valent nodes at every level and 0.25% off elsewhere, not converging;
// with Voronoi areas the error is 0.09% at level 4 and 0.02% at level 5 at every node, and the
// forces of a sphere, which must vanish, do so as the mesh is refined. The plain circumcentric
// areas (no mixed-area case split for obtuse triangles) keep E smooth; they sum to the area.
//   dE = sum_i 4 kappa (H_i - H0) dM_i - 2 kappa (H_i^2 - H0^2) dA_i.
#include <vector>

#include "membrane/bending.hpp"

namespace rbcx::membrane {

class HelfrichBending final : public Bending {
 public:
  HelfrichBending(const Mesh& reference, double kappa, double c0);

  using Bending::add_forces;
  double add_forces(const NodeQuads& x, NodeQuads& f) const override;
  double energy(const Points& x) const override;
  std::vector<double> mean_curvature(const Points& x) const override;
  void set_kappa(double kappa) override;

  // An element's corners as offsets into the node quads: a hinge's a, b, c, d (Hinge), a
  // triangle's three.
  template <int J>
  struct Corners {
    NodeOffset v[J];
  };

 private:
  // Pass 1: Voronoi areas, dihedral angles, mean curvatures of x; returns the energy. With
  // templates, also each hinge's gradient of L theta for the force pass (grad_).
  double curvatures(const NodeQuads& x, bool templates) const;

  std::vector<Corners<4>> hinges_;
  std::vector<Corners<3>> tri_;
  double kappa_, H0_;
  // Scratch of the last evaluation: M, A, H and H^2 - H0^2 per node; each hinge's share of M
  // before the shares are added up (share_); with templates, the gradient of L theta at each
  // hinge's corners a, b, c, d (x, y, z each: grad_width numbers), in blocks of four hinges
  // lane by lane (the block from hinge k0 at grad_[grad_width k0], component by component),
  // then the rest one by one.
  static constexpr int grad_width = 12;
  mutable std::vector<double> M_, A_, H_, h2_, share_, grad_;
};

}  // namespace rbcx::membrane
