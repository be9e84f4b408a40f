#pragma once
// An independent fluid for the capsule validations: the Stokes boundary integral of a capsule in
// unbounded simple shear with viscosity ratio 1 (issue 14). With equal viscosities inside and
// out the double layer drops out and the membrane moves with
//   u(x0) = u_inf(x0) + 1/(8 pi mu) int S(x0 - y) . f(y) dA(y),   S = I/r + r r^T / r^3
// (Pozrikidis 1992, Boundary integral and singularity methods, eq. 5.3.8 with lambda = 1; the
// method of Ramanujan & Pozrikidis 1998), f the force per area the membrane exerts on the fluid.
// The membrane is rbcx's own (membrane::Elasticity on the same mesh), so comparing this with a
// lattice run isolates what the lattice, the immersed boundary, the walls and the finite Re add.
//
// Discretisation: f is linear on each flat triangle from the nodal loads F_j / A_j (A_j a third
// of the adjacent area); a 7-point degree-5 rule integrates the triangles near x0, the centroid
// rule those beyond `far` mean edges, and the triangles that hold x0 go through the Duffy map
// y = x0 + s (e1 + w (e2 - e1)), which cancels the 1/r singularity (8 x 8 Gauss points).
// Units: the volume-equivalent radius a = 1, mu = 1, gammadot = 1 (u_inf = (y, 0, 0)), so the
// time is t* and Es = 1 / G. Time stepping: the explicit midpoint rule.
#include <vector>

#include "membrane/elastic.hpp"
#include "membrane/mesh.hpp"

namespace rbcx::stokes {

class StokesCapsule {
 public:
  // The reference mesh (its shape at t = 0, stress-free) and the law in these units (Es = 1 / G).
  StokesCapsule(const membrane::Mesh& reference, const membrane::ElasticLaw& law, double far = 4.0);
  // Node velocities for positions x carrying nodal forces F (3 x Nn, the force on the fluid).
  membrane::Points velocity(const membrane::Points& x, const membrane::Points& F) const;
  // The membrane's elastic nodal forces at x.
  membrane::Points forces(const membrane::Points& x) const;
  void step(double dt);
  const membrane::Points& positions() const { return x_; }
  const std::vector<membrane::Triangle>& triangles() const { return tri_; }
  double time() const { return t_; }

 private:
  std::vector<membrane::Triangle> tri_;
  membrane::Elasticity elastic_;
  membrane::Points x_;
  double far_;
  double t_ = 0.0;
};

// The initially spherical capsule's reference mesh: the level's icosphere with unit
// volume-equivalent radius (as the lattice's sphere cell, membrane::make_cell).
membrane::Mesh unit_sphere(int level);

// The references' D (reference notes 1.2): (r_max - r_min) / (r_max + r_min) of the nodes'
// distances from their centroid.
double nodes_D(const membrane::Points& x);

}  // namespace rbcx::stokes
