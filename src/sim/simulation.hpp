#pragma once
// One cell in simple shear, as one object: its Model (what the run is, sim/model.hpp), its State
// (where it is, sim/state.hpp) and the step's Workspace (sim/step.hpp, which says how a step
// goes), with the choice of schedule for the step. The run loop, the session, the benchmarks
// and the tests drive this; the step itself is the free functions of sim/step.hpp.
#include <array>
#include <stdexcept>
#include <vector>

#include "sim/measure.hpp"
#include "sim/model.hpp"
#include "sim/state.hpp"
#include "sim/step.hpp"

namespace rbcx::sim {

// Wall-clock seconds spent in each part of the step, summed since construction: the stages
// (stages()) gathered by kind, membrane = triangle terms + bending.
// When the forces overlap the lattice (Simulation::overlapped), the membrane's and spreading's
// times are their own thread's, spent beside the lattice, and the lattice's is the wall clock
// from the step's start to the end of its sweep: the stages then add up to more than the step
// (step, the wall clock of whole steps).
struct StepTimes {
  double membrane = 0, spread = 0, interpolate = 0, move = 0, lattice = 0;
  double step = 0;
  double total() const { return membrane + spread + interpolate + move + lattice; }
  // Differences and sums of part-by-part times: what a batch of steps spent, and their total.
  StepTimes operator-(const StepTimes& o) const {
    return {membrane - o.membrane, spread - o.spread, interpolate - o.interpolate, move - o.move, lattice - o.lattice,
            step - o.step};
  }
  StepTimes& operator+=(const StepTimes& o) {
    membrane += o.membrane, spread += o.spread, interpolate += o.interpolate, move += o.move, lattice += o.lattice;
    step += o.step;
    return *this;
  }
};

class Simulation {
 public:
  explicit Simulation(const RunSetup& setup);

  void step();
  void run(long n) {
    for (long k = 0; k < n; ++k) step();
  }
  // How a step is scheduled (sim/step.hpp): the stages one after the other; the forces beside
  // the lattice's unforced rows, then a barrier and the forced rows on every thread
  // (overlapped); or the whole coupled chain, forced rows and interpolation included, on one
  // thread beside the others' unforced rows (pipelined). The last two need two or more
  // threads. All three give the same bits; which is fastest depends on the machine, the thread
  // count and how heavy the forces are (issue 19), so by default (measure) steps 16 to 135
  // after the setup or a retune take the three in turn in batches of 8, five batches each, and
  // the one with the fastest median batch is kept.
  enum class Schedule { measure, overlapped, in_sequence, pipelined };
  static constexpr int trial_rounds = 5;  // batches of each schedule in the trial
  void set_schedule(Schedule s);
  Schedule next_schedule() const;  // how the next step runs: in_sequence, overlapped or pipelined
  // The schedule the steps keep: measure while the trial runs (with one thread, in_sequence).
  Schedule kept_schedule() const { return can_overlap_ ? schedule_ : Schedule::in_sequence; }
  static const char* name(Schedule s) {
    return s == Schedule::measure ? "measuring" : s == Schedule::overlapped ? "overlapped"
           : s == Schedule::pipelined ? "pipelined" : "in_sequence";
  }
  bool overlapped() const { return next_schedule() != Schedule::in_sequence; }  // forces beside the lattice
  // Threads the next steps leave to other work of the process (the live renderer, issue 17):
  // they run in sequence on max(1, threads - k) threads, and are no trial of the schedules.
  // Beside a thread that takes a core for milliseconds, the step's threads would otherwise wait
  // for each other at every barrier. The bits are the same with any number of threads.
  void lend_threads(int k) { lent_ = k > 0 ? k : 0; }
  // One lattice step by itself, with the force field, forced rows and kept velocity the last
  // step left: what the fluid costs in a coupled step, for `rbcx bench step`. The cell does not
  // move, so the run is no longer one of the scene's after this.
  void step_lattice_alone() {
    std::visit([](auto& l) { l.step(); }, state_.fluid);
  }
  // Steps until t* >= t (rounding the number of steps up).
  void run_to(double t_star);

  // Changes what can change without restarting the cell: G and Re (so the shear rate and the
  // membrane moduli), bending, the law and C, the effect "elasticity". Everything else (cell,
  // mesh, box, resolution, tau, kernel, collision) must equal the current setup, or this throws
  // std::invalid_argument saying a restart is needed. Applies from the next step on.
  void retune(const RunSetup& s);

  const Model& model() const { return model_; }
  const State& state() const { return state_; }
  long steps() const { return state_.steps(); }
  // t* = integral of gammadot dt: the sum over steps, since a retune may change gammadot.
  double t_star() const { return state_.t_star; }
  const RunSetup& setup() const { return model_.setup; }
  // The state as a checkpoint keeps it, and back; restore throws std::invalid_argument if the
  // saved state does not fit this setup (other mesh or lattice).
  SavedState save() const { return sim::save(state_); }
  void restore(const SavedState& s) { sim::restore(model_, state_, s); }
  const LatticeUnits& units() const { return model_.units; }
  const membrane::Cell& cell() const { return model_.cell; }
  const membrane::Points& positions() const { return state_.X; }   // lattice coordinates
  const membrane::Points& velocities() const { return state_.U; }  // of the last step, lattice units
  // The fluid, in the precision of the setup: f is called with a const Lattice<double>& or
  // Lattice<float>& (a generic lambda), and its result returned.
  template <class F>
  decltype(auto) visit_lattice(F&& f) const {
    return std::visit(std::forward<F>(f), state_.fluid);
  }
  double wall_speed() const {
    return visit_lattice([](const auto& l) { return l.wall_speed(); });
  }
  Diagnostics diagnostics() const { return sim::diagnostics(model_, state_); }
  Diagnostics frame_diagnostics() const { return sim::frame_diagnostics(model_, state_); }
  StepTimes times() const;
  // The step's stages, compiled from the setup's effects (pipeline.hpp), and the wall clock
  // spent in each since construction (the same order).
  const std::vector<Stage>& stages() const { return model_.stages; }
  const std::vector<double>& stage_seconds() const { return work_.stage_seconds; }
  // The physics effects this setup computes: what the stages were compiled from.
  EffectSet effects() const { return model_.effects; }

 private:
  Model model_;
  State state_;
  Workspace work_;
  bool can_overlap_ = false;  // two or more threads
  int threads_ = 1;           // the lattice's own
  int lent_ = 0;              // of them, lent away (lend_threads)
  Schedule schedule_ = Schedule::measure;
  bool measuring_ = false;    // schedule_ was measure: a retune measures again
  long trial_step_ = 0;       // steps since the measurement began
  std::array<std::array<double, trial_rounds>, 3> trial_seconds_{};  // in sequence, overlapped, pipelined
  double step_seconds_ = 0;  // wall clock of whole steps
};

}  // namespace rbcx::sim
