#include "sim/step.hpp"

#include <omp.h>

#include <chrono>
#include <exception>
#include <string>
#include <type_traits>

namespace rbcx::sim {

Instability::Instability(long s, int n, double v)
    : std::runtime_error("node " + std::to_string(n) + " moved " + std::to_string(v) + " lattice spacings in step " +
                         std::to_string(s) + " (numerical instability)"),
      step(s), node(n), speed(v) {}

namespace {
using FluidSpreader = decltype(Workspace::spreader);

FluidSpreader make_spreader(const RunSetup& s) {
  if (s.single) return FluidSpreader(std::in_place_type<coupling::Spreader<float>>, s.kernel);
  return FluidSpreader(std::in_place_type<coupling::Spreader<double>>, s.kernel);
}

// f(lattice, its spreader) in the fluid's precision.
template <class F>
void visit_coupling(State& s, Workspace& w, F&& f) {
  std::visit(
      [&](auto& lat) {
        using T = typename std::decay_t<decltype(lat)>::value_type;
        f(lat, std::get<coupling::Spreader<T>>(w.spreader));
      },
      s.fluid);
}

// One stage of the step. The membrane's stages work on the nodes as quads: the first converts
// them, the last writes the forces (membrane.hpp), so the staged forces are those of
// Membrane::forces bit for bit.
void run_stage(const Model& m, State& s, Workspace& w, StageKind k) {
  switch (k) {
    case StageKind::triangle_terms:
      m.membrane.begin_forces(s.X);
      m.membrane.add_triangle_terms();
      if (m.last_force_stage == k) m.membrane.finish_forces(w.F);
      break;
    case StageKind::bending:
      if (!m.first_force_stage_triangles) m.membrane.begin_forces(s.X);
      m.membrane.add_bending();
      m.membrane.finish_forces(w.F);
      break;
    case StageKind::spread:
      visit_coupling(s, w, [&](auto& lat, auto& spreader) { spreader.spread(s.X, w.F, lat); });
      break;
    case StageKind::lattice:
      // The lattice step keeps the velocity its collisions used in the force's rows: the Guo
      // velocity of the state before the step, with the force just spread (reference notes
      // 6.6, step 3). Interpolating it after the step moves the nodes exactly as interpolating
      // before would, without reading the populations of the membrane's cells a second time.
      std::visit([](auto& l) { l.step(); }, s.fluid);
      s.t_star += m.units.gammadot;
      break;
    case StageKind::interpolate: {
      visit_coupling(s, w, [&](const auto& lat, const auto& spreader) { coupling::interpolate_kept(lat, spreader, s.U); });
      // A node faster than a lattice spacing per step (or not finite) means the explicit
      // coupling has blown up; stop before the nodes move.
      Eigen::Index worst = 0;
      const double umax = s.U.cols() ? s.U.colwise().lpNorm<Eigen::Infinity>().maxCoeff(&worst) : 0.0;
      if (!(umax <= 1.0)) throw Instability(s.steps() - 1, static_cast<int>(worst), umax);  // the step just run
      break;
    }
    case StageKind::move: s.X += s.U; break;
  }
}

using clock = std::chrono::steady_clock;

// Stages [from, to) one after the other, each timed from `t0` (one clock reading per stage
// boundary: each stage ends where the next starts).
void run_timed(const Model& m, State& s, Workspace& w, std::size_t from, std::size_t to, clock::time_point t0) {
  for (std::size_t i = from; i < to; ++i) {
    run_stage(m, s, w, m.stages[i].kind);
    const auto t1 = clock::now();
    w.stage_seconds[i] += std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  }
}

// Where the lattice stage sits in the model's stage list: the force stages come before it.
std::size_t lattice_stage_of(const Model& m) {
  std::size_t k = 0;
  while (m.stages[k].kind != StageKind::lattice) ++k;
  return k;
}

// The force stages and the planned spreading (the stages before the lattice), each timed, as
// thread 0 runs them beside the other threads' unforced rows in both shared schedules.
template <class Lattice, class Spreader>
void force_stages_planned(const Model& m, State& s, Workspace& w, std::size_t lattice_stage, Lattice& lat,
                          Spreader& spreader) {
  auto a = clock::now();
  for (std::size_t i = 0; i < lattice_stage; ++i) {
    if (m.stages[i].kind == StageKind::spread) spreader.spread_planned(s.X, w.F, lat);
    else run_stage(m, s, w, m.stages[i].kind);
    const auto b = clock::now();
    w.stage_seconds[i] += std::chrono::duration<double>(b - a).count();
    a = b;
  }
}
}  // namespace

Workspace::Workspace(const Model& m)
    : spreader(make_spreader(m.setup)), F(membrane::Points::Zero(3, m.cell.mesh.nodes.cols())),
      stage_seconds(m.stages.size(), 0.0) {}

void step_in_sequence(const Model& m, State& s, Workspace& w) { run_timed(m, s, w, 0, m.stages.size(), clock::now()); }

// The force stages and spreading on thread 0, beside the other threads' unforced rows; after a
// barrier (the force field is complete) every thread takes forced rows. Which rows are forced
// is known before the forces: plan_rows takes it from the node positions. The stages after the
// lattice run as in sequence.
void step_overlapped(const Model& m, State& s, Workspace& w) {
  const auto t0 = clock::now();
  const std::size_t lattice_stage = lattice_stage_of(m);
  std::exception_ptr failed;
  visit_coupling(s, w, [&](auto& lat, auto& spreader) {
    typename std::decay_t<decltype(lat)>::SharedStep shared;
    spreader.plan_rows(s.X, lat);
    lat.begin_shared_step(shared, lat.threads());
#pragma omp parallel num_threads(lat.threads())
    {
      const int me = omp_get_thread_num();
      if (me == 0) {
        // An exception may not leave the region: kept, and thrown after it.
        try {
          force_stages_planned(m, s, w, lattice_stage, lat, spreader);
        } catch (...) {
          failed = std::current_exception();
        }
      }
      lat.sweep_part(shared, lattice::RowPart::unforced, me);
#pragma omp barrier
      lat.sweep_part(shared, lattice::RowPart::forced, me);
    }
    lat.end_shared_step(shared);
  });
  if (failed) std::rethrow_exception(failed);
  s.t_star += m.units.gammadot;
  const auto t1 = clock::now();
  w.stage_seconds[lattice_stage] += std::chrono::duration<double>(t1 - t0).count();
  run_timed(m, s, w, lattice_stage + 1, m.stages.size(), t1);
}

// The whole coupled chain on thread 0 (forces, spreading, the forced rows, interpolation, the
// move) beside the other threads' unforced rows, with no barrier: nothing in the chain waits
// for an unforced row, and thread 0 takes unforced rows too once its chain is done. The lattice
// stage's time is the wall clock of the region, less the interpolation and the move, which are
// timed on their own.
void step_pipelined(const Model& m, State& s, Workspace& w) {
  const auto t0 = clock::now();
  const std::size_t lattice_stage = lattice_stage_of(m);
  std::exception_ptr failed;
  double after_seconds = 0;
  bool swept = false;
  visit_coupling(s, w, [&](auto& lat, auto& spreader) {
    typename std::decay_t<decltype(lat)>::SharedStep shared;
    spreader.plan_rows(s.X, lat);
    lat.begin_shared_step(shared, lat.threads());
#pragma omp parallel num_threads(lat.threads())
    {
      const int me = omp_get_thread_num();
      if (me == 0) {
        try {
          force_stages_planned(m, s, w, lattice_stage, lat, spreader);
          lat.sweep_part(shared, lattice::RowPart::forced, 0);
          // The forced rows are done: the kept velocity can be read (the other threads sweep
          // from their own copy of the step's arguments, which this does not touch).
          lat.end_shared_step(shared);
          swept = true;
          const auto b = clock::now();
          run_timed(m, s, w, lattice_stage + 1, m.stages.size(), b);
          after_seconds = std::chrono::duration<double>(clock::now() - b).count();
        } catch (...) {
          failed = std::current_exception();
        }
      }
      lat.sweep_part(shared, lattice::RowPart::unforced, me);
    }
  });
  // As in sequence: a step whose sweep ran has advanced t*, also when its interpolation found
  // the coupling blown up.
  if (swept) s.t_star += m.units.gammadot;
  if (failed) std::rethrow_exception(failed);
  w.stage_seconds[lattice_stage] += std::chrono::duration<double>(clock::now() - t0).count() - after_seconds;
}

void retune(Model& m, State& s, Workspace& w, const RunSetup& next) {
  if (const std::string why = restart_needed(m.setup, next); !why.empty()) throw std::invalid_argument(why);
  // The wall speed first: it validates the Mach number, and nothing has changed if it throws.
  const LatticeUnits u = derive(next.flow);
  std::visit([&](auto& l) { l.set_wall_speed(next.shear ? u.wall_speed : 0.0); }, s.fluid);
  const std::vector<Stage> before = m.stages;
  recompile(m, next);
  // A stage kept across the change keeps its time.
  std::vector<double> seconds(m.stages.size(), 0.0);
  for (std::size_t i = 0; i < m.stages.size(); ++i)
    for (std::size_t j = 0; j < before.size(); ++j)
      if (before[j].name == m.stages[i].name) seconds[i] = w.stage_seconds[j];
  w.stage_seconds = std::move(seconds);
  if (m.last_force_stage == StageKind::spread) w.F.setZero(3, s.X.cols());  // no term: no force
}

}  // namespace rbcx::sim
