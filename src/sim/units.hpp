#pragma once
// The one place where the dimensionless inputs of a run (the seed's G and Re, the cell radius in
// lattice spacings, the box in radii) become lattice units. Lattice units: dx = dt = 1, rho = 1.
//   nu = (tau - 1/2)/3,  mu = rho nu,  Re = rho gammadot R^2 / mu  ->  gammadot = Re nu / R^2,
//   G = mu gammadot R / Es  ->  Es = mu gammadot R / G,  kappa = bending * Es R^2,  c0 = (c0 R) / R,
//   wall speed = gammadot * n / 2 (walls n apart),  steps per unit t* = 1 / gammadot.
#include <string>

namespace rbcx::sim {

struct Dimensionless {
  double G = 0.2;          // mu gammadot R / Es (seed section 3)
  double Re = 0.1;         // rho gammadot R^2 / mu
  double bending = 0.0;    // kappa / (Es R^2)
  double spontaneous_curvature = 0.0;  // c0 R
  // The global penalties' stiffness of the cell's breathing mode, as an area modulus kS / Es:
  // area_modulus + 0.75 volume_modulus (a normal shift d of a sphere's surface gives the
  // pressure 4 kS d / R^2 through the area, 3 kV d / R through the volume; kV = vm Es / R).
  double breathing_modulus = 0.0;
  double radius = 6.0;     // R, the volume-equivalent radius, in lattice spacings
  double box = 10.0;       // cube edge in R (seed: 10 R)
  double tau = 1.0;        // LBM relaxation time
};

struct LatticeUnits {
  int n = 0;                  // cells per box edge
  double tau = 0, nu = 0, mu = 0;
  double gammadot = 0;        // shear rate, 1/step
  double wall_speed = 0;      // each wall, along +-x
  double wall_mach = 0;       // wall_speed / cs
  double Es = 0, kappa = 0;   // membrane moduli (energy/area, energy)
  double c0 = 0;              // spontaneous curvature, 1 / lattice spacing
  double steps_per_tstar = 0; // 1 / gammadot
  // Explicit membrane coupling: a node pulled by the stiffest elastic mode relaxes on a time
  // ~ mu dx / Es; Es dt / (mu dx) = Re nu / (G R) is its inverse in steps and must stay below ~1.
  // A global area (or volume) penalty adds one stiff mode, the cell's breathing, which relaxes
  // on a time ~ mu R / kS; it counts as breathing_modulus / (area_mode_factor R) times the
  // elastic number when that is larger (see area_stiffness).
  double membrane_stability = 0;
};

// How much stiffer than the elastic law the explicit coupling is with a global area penalty:
// max(1, area_modulus / (area_mode_factor R)). Measured: a level-2 RBC at R = 2.78 dx with
// Es dt/(mu dx) = 0.5 ran with kS = 170 Es and blew up with kS = 200 Es (kS dt/(mu R) ~ 33);
// the factor 60 puts that limit at the same stability number, 0.5 x (200 / 170), as the rest.
inline constexpr double area_mode_factor = 60.0;
double area_stiffness(double area_modulus, double radius);
// The breathing mode's modulus of the two global penalties (see Dimensionless::breathing_modulus).
inline double breathing_modulus(double area_modulus, double volume_modulus) {
  return area_modulus + 0.75 * volume_modulus;
}

// Throws std::invalid_argument naming the input and what is allowed.
LatticeUnits derive(const Dimensionless& d);

}  // namespace rbcx::sim
