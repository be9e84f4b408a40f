#include "bench/step_bench.hpp"

#include <chrono>

#include "lattice/lattice.hpp"
#include "membrane/shapes.hpp"
#include "sim/simulation.hpp"

namespace rbcx::perf {

namespace {
using clock = std::chrono::steady_clock;
double since(clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); }

// Mean edge of a level's biconcave mesh in units of R (what "match" resolution inverts).
double mean_edge(int level) {
  membrane::CellSpec c;
  c.level = level;
  const membrane::Cell cell = membrane::make_cell(c);
  return membrane::quality(cell.mesh.nodes, cell.mesh.triangles).mean_edge;
}
}  // namespace

const char* step_terms_name(StepTerms t) {
  switch (t) {
    case StepTerms::skalak: return "skalak";
    case StepTerms::skalak_bending: return "skalak+bending";
    case StepTerms::all: return "skalak+bending+area+volume";
  }
  return "?";
}

StepBenchResult bench_step(int level, StepTerms terms, double seconds, double radius) {
  const bool bending = terms != StepTerms::skalak;
  sim::RunSetup s;
  s.flow.G = 0.2;
  s.flow.Re = 0.1;
  s.flow.radius = radius > 0.0 ? radius : 1.0 / mean_edge(level);
  s.flow.bending = bending ? 0.01 : 0.0;
  s.cell.level = level;
  s.C = 10.0;
  if (terms == StepTerms::all) {
    // The G = 0.2 validation scene's area constraint, and a volume penalty as stiff.
    s.area_modulus = 34.0;
    s.volume_modulus = 34.0;
  }
  StepBenchResult r = bench_setup(s, seconds);
  r.terms = terms;
  return r;
}

namespace {
// Wall clock per step of `run` over about `seconds` (at least 4 steps).
double ms_per_step(sim::Simulation& run, double seconds) {
  const long s0 = run.steps();
  const auto t0 = clock::now();
  while (since(t0) < seconds || run.steps() - s0 < 4) run.step();
  return since(t0) * 1e3 / static_cast<double>(run.steps() - s0);
}
}  // namespace

StepBenchResult bench_setup(const sim::RunSetup& s, double seconds) {
  sim::Simulation run(s);
  run.run(2);
  // The same step with its stages in sequence first, then the timed one as a run takes it.
  StepBenchResult r;
  r.overlapped = run.overlapped();
  if (r.overlapped) {
    run.set_overlapped(false);
    r.in_sequence_step_ms = ms_per_step(run, 0.5 * seconds);
    run.set_overlapped(true);
  }
  const sim::StepTimes before = run.times();
  const std::vector<sim::Stage> stages0 = run.stages();
  const long s0 = run.steps();
  const auto t0 = clock::now();
  while (since(t0) < seconds || run.steps() - s0 < 4) run.step();
  const long steps = run.steps() - s0;
  const sim::StepTimes& t = run.times();
  r.level = s.cell.level;
  r.nodes = run.cell().mesh.size();
  r.n = run.units().n;
  r.steps = steps;
  const double k = 1e3 / static_cast<double>(steps);
  for (std::size_t i = 0; i < run.stages().size(); ++i)
    r.stages_ms.emplace_back(run.stages()[i].name, (run.stages()[i].seconds - stages0[i].seconds) * k);
  r.membrane_ms = (t.membrane - before.membrane) * k;
  r.spread_ms = (t.spread - before.spread) * k;
  r.interpolate_ms = (t.interpolate - before.interpolate) * k;
  r.move_ms = (t.move - before.move) * k;
  r.lattice_ms = (t.lattice - before.lattice) * k;
  r.step_ms = (t.step - before.step) * k;
  if (!r.overlapped) r.in_sequence_step_ms = r.step_ms;
  // The coupled step's lattice step by itself: the cell stays where it is (this run is only
  // measured from here on).
  {
    const long l0 = run.steps();
    const auto a = clock::now();
    while (since(a) < seconds * 0.5 || run.steps() - l0 < 4) run.step_lattice_alone();
    r.lattice_alone_ms = since(a) * 1e3 / static_cast<double>(run.steps() - l0);
  }
  const auto d0 = clock::now();
  sim::Diagnostics d = run.diagnostics();
  (void)d;
  r.diagnostics_ms = since(d0) * 1e3;

  // The same box with nothing but the fluid: walls, no force field.
  lattice::Params p;
  p.nx = p.ny = p.nz = r.n;
  p.tau = run.units().tau;
  p.collision = lattice::Collision::trt;
  p.wall_speed = s.shear ? run.units().wall_speed : 0.0;
  lattice::Lattice<double> bare(p);
  bare.init_shear();
  bare.run(2);
  long bs = 0;
  const auto b0 = clock::now();
  while (since(b0) < seconds * 0.5 || bs < 4) {
    bare.run(2);
    bs += 2;
  }
  r.bare_lattice_ms = since(b0) * 1e3 / static_cast<double>(bs);
  r.non_lattice_fraction = (r.step_ms - r.lattice_alone_ms) / r.step_ms;
  r.membrane_share = r.membrane_ms / r.bare_lattice_ms;
  return r;
}

}  // namespace rbcx::perf
