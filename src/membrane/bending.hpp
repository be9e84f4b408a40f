#pragma once
// Bending by dihedral angles (Kantor & Nelson 1987 form, as in Mirheo's "Kantor" kernel):
//   E = kb sum_edges [ 1 - cos(theta - theta0) ],   theta = angle between the normals of the two
// triangles at an edge (positive where the surface is convex), theta0 = 0 (no spontaneous
// curvature) or the reference shape's own angle.
//
// Calibration: kb = 2 sqrt(3) kappa, so that kappa is the Helfrich modulus (energy
// kappa/2 int (2H)^2) for the forces on these icosphere meshes. The reference notes (section 6.2)
// offer two calibrations a factor 3 apart: the flat / cylinder one, kb = 2 kappa / sqrt(3), and
// the sphere-energy one, kb = 2 sqrt(3) kappa (about 3.35 kappa on icospheres). The notes' own
// arbiter, the bending capsule of their section 1.4 (neo-Hookean, Ca = 0.05,
// kappa / (Es a^2) = 0.0375; published steady D 0.133-0.164, linear theory 0.140), decides it:
// measured steady D = 0.202 with the cylinder calibration and 0.141 with the sphere one
// (tests/sim/test_capsule_bending.cpp). With it the sphere's bending energy is 8 pi kappa
// within 4% at levels 3-5.
#include <vector>

#include "membrane/lanes.hpp"
#include "membrane/mesh.hpp"

namespace rbcx::membrane {

enum class BendingReference {
  flat,   // theta0 = 0: zero spontaneous curvature
  shape,  // theta0 = the reference shape's angles: the stress-free shape has no bending energy
};

class Bending {
 public:
  Bending(const Mesh& reference, double kappa, BendingReference ref);

  // Adds forces, returns energy; not for concurrent calls on one object.
  double add_forces(const Points& x, Points& f) const;
  double add_forces(const NodeQuads& x, NodeQuads& f) const;  // the same on quads (Membrane::forces)
  double energy(const Points& x) const;
  // Discrete mean curvature H_i = (1 / 4 A_i) sum over edges at i of theta_e |e| (Steiner's
  // formula shared between the edge's two ends; A_i = one third of the adjacent triangle areas).
  // Positive where convex; uses the same dihedral angles as the energy.
  std::vector<double> mean_curvature(const Points& x) const;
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
  mutable NodeQuads xq_, fq_;  // add_forces(Points) and energy() convert through these
  std::vector<Triangle> tri_;
  double kb_;
};

// Signed dihedral angle at edge (a, b) between triangles (a, b, c) and (b, a, d).
double dihedral_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d);

}  // namespace rbcx::membrane
