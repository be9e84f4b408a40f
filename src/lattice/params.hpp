#pragma once
// Parameters of the D3Q19 lattice, all in lattice units (dx = dt = 1, rho0 = 1).
// Conversion from the dimensionless scene inputs (G, Re, R) happens elsewhere, once.
#include <string>

#include "common/names.hpp"

namespace rbcx::lattice {

// Collision operator. BGK is the seed's eq. 1; TRT relaxes the odd (antisymmetric) part with
// its own rate so that Lambda = (tau+ - 1/2)(tau- - 1/2) is fixed (Ginzburg's "magic" value 3/16
// puts half-way bounce-back walls exactly half-way for every tau).
enum class Collision { bgk, trt };
inline constexpr Name<Collision> collision_names[] = {
    {Collision::bgk, "bgk", "BGK", "single relaxation time, the seed's eq. 1"},
    {Collision::trt, "trt", "TRT", "two relaxation times, magic Lambda = 3/16 (default)"},
};

// Body-force scheme. Guo, Zheng & Shi (PRE 65, 046308, 2002) with u = (sum c f + F/2) / rho is
// second-order accurate and the default; Luo's source term 3 w_i c_i.F with u = sum c f / rho is the
// seed's choice (section 2.1), kept to reproduce the paper.
enum class Forcing { guo, luo };

const char* name(Collision);
const char* name(Forcing);

struct Params {
  int nx = 0, ny = 0, nz = 0;  // cells per edge; x = flow, y = gradient (walls), z = vorticity
  double tau = 1.0;            // (symmetric) relaxation time; nu = (tau - 1/2) / 3
  Collision collision = Collision::bgk;
  double magic = 3.0 / 16.0;   // TRT Lambda; ignored by BGK
  Forcing forcing = Forcing::guo;
  bool walls = true;           // y = -1/2 and y = ny - 1/2 are walls; false: periodic in y too
  double wall_speed = 0.0;     // top wall moves at +wall_speed along x, bottom at -wall_speed
  bool force_field = false;    // allocate and apply a per-cell body-force density
  int threads = 0;             // OpenMP threads for the step; 0 = OpenMP's default
};

// Largest wall Mach number U/cs accepted: the equilibrium (seed eq. 3) is a low-Mach expansion
// whose compressibility error grows as Ma^2 (about 9% at 0.3).
inline constexpr double max_wall_mach = 0.3;

// Throws std::invalid_argument naming the offending field and what is allowed.
void validate(const Params& p);

// TRT odd relaxation time for a given tau and Lambda: tau- = 1/2 + Lambda / (tau - 1/2).
double tau_minus(const Params& p);

}  // namespace rbcx::lattice
