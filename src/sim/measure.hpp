#pragma once
// What the run loop records of a State at each output (seed section 3): the cell's shape in the
// shear plane, its volume and area against the reference, the energy per membrane term, the
// mesh's quality, the fluid's mass.
#include "membrane/membrane.hpp"
#include "sim/diagnostics.hpp"
#include "sim/model.hpp"
#include "sim/state.hpp"

namespace rbcx::sim {

struct Diagnostics {
  double t_star = 0;
  Section section;                 // D_xy, theta in the shear plane
  Ellipsoid ellipsoid;             // the same from the volume's inertia ellipsoid (RP98's measure)
  double marker_angle_deg = 0;     // marker about the section centroid
  // The disc's long axis in the shear plane, its normal followed through time (sim/orientation.hpp):
  // set by the run loop, which keeps that history; the section's theta for a sphere, whose
  // normal is not defined.
  double axis_deg = 0;
  double volume_rel = 1, area_rel = 1;
  membrane::EnergyBudget energy;   // lattice units
  double min_angle_deg = 0;        // smallest triangle angle of the deformed mesh
  double lattice_mass = 0;         // sum of rho over the box
};

Diagnostics diagnostics(const Model& m, const State& s);

// Only what a live frame shows: t*, the shear-plane section, the marker's angle, volume and
// area. The rest (the inertia ellipsoid, energies, mesh quality, the fluid's mass, a pass over
// the whole lattice) is left NaN: a frame is made up to 30 times a second, an output far less
// often, and at level 3 the mass alone cost the solver about a tenth of its steps.
Diagnostics frame_diagnostics(const Model& m, const State& s);

}  // namespace rbcx::sim
