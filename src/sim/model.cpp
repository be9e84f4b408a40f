#include "sim/model.hpp"

namespace rbcx::sim {

namespace {
membrane::Cell build_cell(const RunSetup& s) {
  membrane::CellSpec spec = s.cell;
  spec.radius = s.flow.radius;
  return membrane::make_cell(spec);
}

lattice::Params lattice_params(const RunSetup& s, const LatticeUnits& u) {
  lattice::Params p;
  p.nx = p.ny = p.nz = u.n;
  p.tau = u.tau;
  p.collision = s.collision;
  p.wall_speed = s.shear ? u.wall_speed : 0.0;  // shear off: walls at rest, the fluid still
  p.force_field = true;
  p.threads = s.threads;
  return p;
}

// The effects, the stages they call for, and which membrane stage starts and ends the forces.
void compile_pipeline(Model& m) {
  EffectSet& e = m.effects;
  e.reset();
  set(e, Effect::shear, m.setup.shear);
  set(e, Effect::elasticity, m.membrane.elasticity() != nullptr);
  set(e, Effect::bending, m.membrane.bending() != nullptr);
  set(e, Effect::area_constraint, m.membrane.has_area_penalty());
  set(e, Effect::volume_constraint, m.membrane.has_volume_penalty());
  m.stages = compile_stages(e);
  m.first_force_stage_triangles = m.membrane.has_triangle_terms();
  m.last_force_stage = m.membrane.bending()                 ? StageKind::bending
                       : m.membrane.has_triangle_terms() ? StageKind::triangle_terms
                                                         : StageKind::spread;
}

}  // namespace

membrane::MembraneParams membrane_params(const RunSetup& s, const LatticeUnits& u) {
  membrane::MembraneParams p;
  p.law = membrane::make_law(s.law, u.Es, s.C, s.force_area);
  p.elastic = s.elastic;
  p.bending = {s.bending_model, u.kappa, u.c0};
  // Penalties scale with Es like the elastic law, so they keep their meaning when G changes.
  p.k_area = s.area_modulus * u.Es;
  p.k_volume = s.volume_modulus * u.Es / s.flow.radius;
  return p;
}

Model compile(const RunSetup& s) {
  const LatticeUnits u = derive(s.flow);
  membrane::Cell cell = build_cell(s);
  membrane::Membrane membrane(cell.mesh, membrane_params(s, u));
  Model m{s, u, std::move(cell), std::move(membrane), lattice_params(s, u), 0.0, 0.0, {}, {}};
  m.V0 = membrane::volume(m.cell.mesh.nodes, m.cell.mesh.triangles);
  m.A0 = membrane::area(m.cell.mesh.nodes, m.cell.mesh.triangles);
  compile_pipeline(m);
  return m;
}

std::string restart_needed(const RunSetup& o, const RunSetup& s) {
  const bool same_geometry = s.flow.radius == o.flow.radius && s.flow.box == o.flow.box && s.flow.tau == o.flow.tau &&
                             s.cell.shape == o.cell.shape && s.cell.aspect == o.cell.aspect &&
                             s.cell.level == o.cell.level && s.cell.theta0_deg == o.cell.theta0_deg && s.y0 == o.y0 &&
                             s.kernel == o.kernel && s.collision == o.collision;
  if (!same_geometry)
    return "this change needs a restart of the cell (mesh, shape, theta0, box, resolution, tau, kernel or collision "
           "differ)";
  if (s.single != o.single) return "a change of domain.precision needs a restart of the cell";
  return {};
}

bool same_dynamics(const RunSetup& a, const RunSetup& b) {
  const Dimensionless &f = a.flow, &g = b.flow;
  return f.G == g.G && f.Re == g.Re && f.bending == g.bending && f.spontaneous_curvature == g.spontaneous_curvature &&
         f.breathing_modulus == g.breathing_modulus && f.radius == g.radius && f.box == g.box && f.tau == g.tau &&
         a.law == b.law && a.force_area == b.force_area && a.bending_model == b.bending_model && a.C == b.C && a.area_modulus == b.area_modulus &&
         a.volume_modulus == b.volume_modulus && a.elastic == b.elastic && a.shear == b.shear && a.kernel == b.kernel &&
         a.collision == b.collision && a.single == b.single;
}

// A live change: new units and moduli in the same cell and lattice (Model::membrane retuned in
// place where the same terms stay on, else rebuilt from the mesh), and the stages again.
void recompile(Model& m, const RunSetup& s) {
  m.units = derive(s.flow);
  m.setup = s;
  m.lattice = lattice_params(s, m.units);
  const membrane::MembraneParams mp = membrane_params(s, m.units);
  if (!m.membrane.retune(mp)) m.membrane = membrane::Membrane(m.cell.mesh, mp);
  compile_pipeline(m);
}

}  // namespace rbcx::sim
