#pragma once
// The coupled IB-LBM-FEM step (seed section 2.4) on a Model and a State, in lattice units.
//
// Step order (reference notes 6.6, after Krueger's recommendation):
//   1. membrane forces F(X) from the current node positions          (FEM, seed eq. 6-7)
//   2. spread F to the lattice force density                          (seed eq. 8)
//   3. interpolate the velocity at the nodes from the current populations with the new force
//      (the Guo velocity u = (sum c f + F/2)/rho, the same the collision uses)  (eq. 11)
//   4. move the nodes, X += U dt                                      (explicit Euler, eq. 12)
//   5. collide and stream with the force                              (seed eq. 1)
// Carried out as 1, 2, 5, 3, 4: the sweep of step 5 keeps the velocity each forced cell's
// collision computes, which is step 3's velocity exactly (the state before the collision, with
// the force of step 2), and the nodes are interpolated from it afterwards; step 5 does not read
// the node positions, so moving them after it changes nothing.
// With two or more threads, 1 and 2 can run beside the first part of 5 (step_overlapped): the
// rows that the force leaves at zero (most of the box) need no force, so the other threads
// relax them while one thread computes the forces and spreads them; then all relax the forced
// rows (issue 19: at level 3 the membrane and spreading on one thread left the other core idle
// for a sixth of the step). Bit for bit the same as in sequence (the rows are independent).
#include <stdexcept>
#include <variant>
#include <vector>

#include "coupling/ib.hpp"
#include "sim/model.hpp"
#include "sim/state.hpp"

namespace rbcx::sim {

// Thrown by a step when a node velocity is not finite or above one lattice spacing per step:
// the coupling has blown up, and going on would spread garbage (or nothing) into the fluid.
// The node positions are left as they were before the node update.
struct Instability : std::runtime_error {
  Instability(long step, int node, double speed);
  long step;
  int node;
  double speed;
};

// The step's working storage, neither what the run is (Model) nor where it is (State), and not
// saved: the spreader with its plan of the forced rows, the nodal forces, the stages' timers.
struct Workspace {
  explicit Workspace(const Model& m);
  std::variant<coupling::Spreader<double>, coupling::Spreader<float>> spreader;  // the fluid's precision
  membrane::Points F;                  // nodal forces; zero while no membrane term is on
  std::vector<double> stage_seconds;   // wall clock per Model::stages entry, summed
};

// One step, the stages one after the other, each timed.
void step_in_sequence(const Model& m, State& s, Workspace& w);
// The same step, bit for bit, with the force stages on thread 0 beside the other threads'
// unforced rows (the lattice's own threads; needs two or more to be of use). The lattice
// stage's time is the wall clock from the step's start to the end of its sweep, the force
// stages' their own thread's.
void step_overlapped(const Model& m, State& s, Workspace& w);
// The same step, bit for bit, with the whole coupled chain on thread 0 (the forces, spreading,
// the forced rows, interpolation and the move) beside the other threads' unforced rows, and no
// barrier: thread 0 joins the unforced rows when its chain is done. Of use where the chain is a
// small part of the step (few threads; on many, the forced rows on one thread would lead).
void step_pipelined(const Model& m, State& s, Workspace& w);

// A live change (G, Re, bending, law, C, the effect "elasticity"; see restart_needed): the
// Model re-derived for `next`, the wall speed of the State's fluid set from it, the timers of the
// stages that stay kept. Throws std::invalid_argument, changing nothing, when it needs a restart.
void retune(Model& m, State& s, Workspace& w, const RunSetup& next);

}  // namespace rbcx::sim
