#pragma once
// What a run is, compiled once from its setup: the units, the cell's reference shape, the
// membrane's terms with their moduli, the lattice's parameters, the effects and the stages of
// the step they call for (issue 16, the MuJoCo split: mjModel / mjData). The step reads a Model
// and changes only a State (sim/state.hpp); a live change re-derives the Model (retune, in
// sim/step.hpp) and keeps the State. Unlike mjModel, one Model steps one State at a time: the
// membrane's terms keep their per-node scratch inside themselves (membrane.hpp, "not for
// concurrent calls"), and the fluid object of a State carries a copy of Model::lattice.
#include <string>
#include <vector>

#include "coupling/delta.hpp"
#include "lattice/params.hpp"
#include "membrane/membrane.hpp"
#include "membrane/shapes.hpp"
#include "sim/pipeline.hpp"
#include "sim/units.hpp"

namespace rbcx::sim {

// The scene as the solver takes it, dimensionless (scene/scene.hpp: run_setup makes it).
struct RunSetup {
  Dimensionless flow;
  membrane::CellSpec cell;  // radius is ignored: flow.radius sets it (in lattice spacings)
  std::string law = "skalak";
  membrane::ForceArea force_area = membrane::ForceArea::reference;
  membrane::BendingModel bending_model = membrane::BendingModel::helfrich;
  double C = 1.0;
  double area_modulus = 0.0;    // kS / Es, global area penalty (0: off)
  double volume_modulus = 0.0;  // kV R / Es, global volume penalty (0: off)
  bool elastic = true;  // the effect "elasticity"
  bool shear = true;    // the effect "shear": moving walls (false: walls at rest, still fluid)
  bool marker = true;   // the effect "marker": the marker's angle is measured (off: NaN)
  double y0 = 0.0;      // start above the centre plane, lattice spacings
  coupling::Kernel kernel = coupling::Kernel::four_point;
  lattice::Collision collision = lattice::Collision::trt;
  bool single = false;  // single-precision populations and force field (domain.precision)
  int threads = 0;
};

struct Model {
  RunSetup setup;
  LatticeUnits units;
  membrane::Cell cell;          // reference shape, centred at the origin
  membrane::Membrane membrane;  // its terms, built from the reference mesh, with the moduli
  lattice::Params lattice;      // box, tau, collision, wall speed (0 with shear off), threads
  double V0 = 0, A0 = 0;        // reference volume and area, for the diagnostics
  EffectSet effects;            // the physics effects computed: what the stages come from
  std::vector<Stage> stages;    // the step, in order (pipeline.hpp)
  // The membrane's staged forces (membrane.hpp): the first stage converts the nodes, the last
  // one writes the force; spread means no membrane term is on (the force stays zero).
  bool first_force_stage_triangles = false;
  StageKind last_force_stage = StageKind::spread;
};

Model compile(const RunSetup& s);

// The membrane's parameters for a setup in the units derived from it (lattice units).
membrane::MembraneParams membrane_params(const RunSetup& s, const LatticeUnits& u);

// Everything but the moduli and G-derived speeds equal: a live change can keep the cell and the
// fluid (sim/step.hpp, retune). Empty when so, else what differs, for the error.
std::string restart_needed(const RunSetup& now, const RunSetup& next);

// Whether two setups give the cell the same dynamics (shear rate, Re, moduli, membrane terms,
// walls): what the regime is classified over runs from the last change that is not so
// (run::Runner). The marker, the stored slices and the thread count do not count.
bool same_dynamics(const RunSetup& a, const RunSetup& b);

// The Model of `next` in place, for a setup restart_needed allows: new units, moduli (the
// membrane's terms retuned in place where the same ones stay on, else built from the mesh),
// lattice parameters and stages; the cell and its reference stay.
void recompile(Model& m, const RunSetup& next);

}  // namespace rbcx::sim
