#include "run/snapshot_of.hpp"

#include <utility>

#include "sim/slice.hpp"

namespace rbcx::run {

view::Snapshot snapshot_of(const sim::Simulation& sim, const scene::Scene& sc, const sim::Diagnostics& d, bool slice) {
  const sim::LatticeUnits& u = sim.units();
  const double c = 0.5 * (u.n - 1), R = sc.resolution;
  view::Snapshot s;
  s.t_star = d.t_star;
  s.G = sc.G;
  s.C = sc.C;
  s.D_xy = d.section.D_xy;
  s.theta_deg = d.section.theta_deg;
  s.positions = (sim.positions().array() - c) / R;
  s.reference = sim.cell().mesh.nodes / R;
  s.triangles = sim.cell().mesh.triangles;
  s.marker = sim::has(sc.effects, sim::Effect::marker) ? sim.cell().marker : -1;
  s.box = sc.box;
  if (slice) {
    sim::VelocitySlice v = sim.visit_lattice([](const auto& l) { return sim::centre_slice(l); });
    for (double& x : v.u) x /= u.gammadot * R;
    s.flow.nx = v.nx;
    s.flow.ny = v.ny;
    s.flow.h = 1.0 / R;
    s.flow.x0 = s.flow.y0 = -c / R;
    s.flow.u = std::move(v.u);
  }
  return s;
}

}  // namespace rbcx::run
