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
// Wall-clock seconds of `steps` calls of f.
template <class F>
double timed(int steps, F&& f) {
  const auto t0 = clock::now();
  for (int k = 0; k < steps; ++k) f();
  return since(t0);
}
}  // namespace

StepBenchResult bench_setup(const sim::RunSetup& s, double seconds) {
  sim::Simulation run(s);
  run.run(2);
  StepBenchResult r;
  r.level = s.cell.level;
  r.nodes = run.cell().mesh.size();
  r.n = run.units().n;
  using Schedule = sim::Simulation::Schedule;
  run.set_schedule(Schedule::overlapped);
  const bool can_overlap = run.overlapped();
  // Four kinds of step in turn, batch by batch, so all four see the same memory bandwidth
  // (on a shared machine it drifts by 10-20% from minute to minute, and "others" is a small
  // difference of two of them): the step with the forces beside the lattice (two or more
  // threads), the step with its stages in sequence, and its lattice step alone (the cell left
  // where it is: this run is only measured). Batches of an even number of steps: the AA
  // pattern's two parities differ in speed.
  constexpr int batch = 16;
  struct Kind {
    std::vector<double> stage_s;
    sim::StepTimes parts;
    double wall = 0;
    long steps = 0;
  } kinds[3];  // in sequence, overlapped, pipelined
  const Schedule order[3] = {Schedule::in_sequence, Schedule::overlapped, Schedule::pipelined};
  double alone_s = 0;
  long alone_steps = 0, rounds = 0;
  for (Kind& kd : kinds) kd.stage_s.assign(run.stages().size(), 0.0);
  const auto t0 = clock::now();
  while (since(t0) < 3.0 * seconds || rounds < 2) {
    for (int o = can_overlap ? 2 : 0; o >= 0; --o) {
      Kind& kd = kinds[o];
      run.set_schedule(order[o]);
      const sim::StepTimes b = run.times();
      const std::vector<double> st = run.stage_seconds();
      kd.wall += timed(batch, [&] { run.step(); });
      for (std::size_t i = 0; i < kd.stage_s.size(); ++i) kd.stage_s[i] += run.stage_seconds()[i] - st[i];
      kd.parts += run.times() - b;
      kd.steps += batch;
    }
    alone_s += timed(batch, [&] { run.step_lattice_alone(); });
    alone_steps += batch;
    ++rounds;
  }
  // The run's step is the faster schedule (Schedule::measure keeps it); its parts are reported.
  const auto ms = [](const Kind& kd) { return kd.wall * 1e3 / static_cast<double>(kd.steps); };
  int best = 0;
  for (int o = 1; can_overlap && o < 3; ++o)
    if (ms(kinds[o]) < ms(kinds[best])) best = o;
  r.overlapped = best != 0;
  r.schedule = best == 0 ? "in_sequence" : best == 1 ? "overlapped" : "pipelined";
  const Kind& kd = kinds[best];
  r.steps = kd.steps;
  const double k = 1e3 / static_cast<double>(kd.steps);
  for (std::size_t i = 0; i < kd.stage_s.size(); ++i) r.stages_ms.emplace_back(run.stages()[i].name, kd.stage_s[i] * k);
  r.membrane_ms = kd.parts.membrane * k;
  r.spread_ms = kd.parts.spread * k;
  r.interpolate_ms = kd.parts.interpolate * k;
  r.move_ms = kd.parts.move * k;
  r.lattice_ms = kd.parts.lattice * k;
  r.step_ms = ms(kd);
  r.in_sequence_step_ms = ms(kinds[0]);
  r.overlapped_step_ms = can_overlap ? ms(kinds[1]) : 0.0;
  r.pipelined_step_ms = can_overlap ? ms(kinds[2]) : 0.0;
  r.lattice_alone_ms = alone_s * 1e3 / static_cast<double>(alone_steps);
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
