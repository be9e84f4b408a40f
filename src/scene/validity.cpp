#include "scene/validity.hpp"

#include <cmath>
#include <cstdio>

#include "membrane/shapes.hpp"
#include "sim/units.hpp"
#include "sim/watchdog.hpp"

namespace rbcx::scene {

std::vector<std::string> warnings(const Scene& s) {
  const sim::RunSetup setup = run_setup(s);
  const sim::LatticeUnits u = sim::derive(setup.flow);
  membrane::CellSpec cs = setup.cell;
  cs.radius = setup.flow.radius;
  const membrane::Cell cell = membrane::make_cell(cs);
  const membrane::MeshQuality q = membrane::quality(cell.mesh.nodes, cell.mesh.triangles);
  std::vector<std::string> warn = s.warnings;
  char buf[512];
  if (u.membrane_stability > max_membrane_stability * (1 + 1e-9)) {  // "auto" Re sits on it
    std::snprintf(buf, sizeof buf,
                  "flow.Re = %g makes Es dt/(mu dx) = %.3g > %g: the explicit membrane update may blow up; "
                  "use flow.Re <= %.3g or flow.Re = \"auto\" (costs %.3g x the steps)",
                  s.Re, u.membrane_stability, max_membrane_stability,
                  s.Re * max_membrane_stability / u.membrane_stability,
                  u.membrane_stability / max_membrane_stability);
    warn.push_back(buf);
  }
  if (u.wall_mach > max_wall_mach) {
    std::snprintf(buf, sizeof buf, "wall Mach number %.3g > %g (compressibility error ~Ma^2): lower flow.Re to %.3g",
                  u.wall_mach, max_wall_mach, s.Re * max_wall_mach / u.wall_mach);
    warn.push_back(buf);
  }
  if (u.tau < min_tau) {
    std::snprintf(buf, sizeof buf, "domain.tau = %g is close to 1/2 (under-resolved viscosity, unstable); use 0.6 or more",
                  u.tau);
    warn.push_back(buf);
  }
  if (q.mean_edge < min_mean_edge || q.mean_edge > max_mean_edge) {
    std::snprintf(buf, sizeof buf,
                  "mean mesh edge is %.3g lattice spacings (fluid leaks through edges much longer than dx, "
                  "much shorter ones waste nodes): use domain.resolution = \"match\" (R = %.3g)",
                  q.mean_edge, s.resolution / q.mean_edge);
    warn.push_back(buf);
  }
  // The IB kernel widens the cell by about half a lattice spacing (measured: steady D 9% high at
  // R = 6, 5.6% at R = 8 for a small-deformation capsule), so coarse cells are inaccurate.
  if (s.resolution < min_quantitative_R) {
    std::snprintf(buf, sizeof buf,
                  "R = %.3g lattice spacings: the IB kernel's effective radius makes deformations ~%.0f%% too large; "
                  "use domain.resolution >= 8 (with cell.mesh_level >= 3) for quantitative results",
                  s.resolution, 100.0 * kernel_widening_dx / s.resolution);
    warn.push_back(buf);
  }
  // Area: the membrane's small-strain area modulus Ks (Skalak Es (1 + 2C)/3, neo-Hookean Es;
  // reference notes 0) plus the global penalty bounds the area change under the flow's load
  // mu gammadot R = G Es to about 1.7 G Es / Ks (measured at G = 2.3 with kS = 100-2000 Es).
  // RBC membranes keep their area to a few percent at most (Ks/Gs ~ 1e4, reference notes 5);
  // for capsules (sphere, spheroid) the area change is the law's own business.
  if (s.shape == "biconcave" && sim::has(s.effects, sim::Effect::elasticity)) {
    const double ks = (s.law == "skalak" ? (1.0 + 2.0 * s.C) / 3.0 : 1.0) + setup.area_modulus;
    const double expected = area_load_factor * s.G / ks;
    if (expected > max_area_change) {
      const double suggest = std::ceil(area_modulus_per_G * s.G);
      std::snprintf(buf, sizeof buf,
                    "the membrane's area may change by ~%.0f%% (area modulus %.3g Es at G = %g): set "
                    "cell.area_modulus = %g for ~1%% (costs %.3g x the steps) or raise cell.C",
                    100.0 * expected, ks, s.G, suggest, sim::area_stiffness(suggest, s.resolution));
      warn.push_back(buf);
    }
  }
  // Long runs of a tank-treading RBC without enough bending fold (issue 15, measured at level 3:
  // G = 0.2 at t* = 49, G = 0.87-2.3 at t* = 16-43): its tips pass the Skalak law's compressive
  // limit and crumple. About 0.04 G of bending kept them well to t* = 60.
  const double fold_free = sim::fold_free_bending_per_G * s.G;
  if (s.shape == "biconcave" && s.G >= fold_G && s.t_end > fold_t_end && s.bending < fold_free) {
    std::snprintf(buf, sizeof buf,
                  "cell.bending = %g at G = %g: a tank-treading membrane with less than ~0.04 G of bending folds "
                  "after t* ~ 16-50 (its compressed tips pass the Skalak law's compressive limit); set "
                  "cell.bending = %.2g or expect the watchdog to stop the run",
                  s.bending, s.G, fold_free);
    warn.push_back(buf);
  }
  return warn;
}

}  // namespace rbcx::scene
