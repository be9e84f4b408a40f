#pragma once
// One cell in simple shear: the coupled IB-LBM-FEM time loop (seed section 2.4), in lattice units.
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
// With two or more threads, 1 and 2 run beside the first part of 5: the rows that the force
// leaves at zero (most of the box) need no force, so the other threads relax them while one
// thread computes the forces and spreads them; then all relax the forced rows (issue 19: at
// level 3 the membrane and spreading on one thread left the other core idle for a sixth of
// the step). Bit for bit the same as in sequence (the rows are independent).
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "coupling/ib.hpp"
#include "lattice/lattice.hpp"
#include "membrane/membrane.hpp"
#include "membrane/shapes.hpp"
#include "sim/diagnostics.hpp"
#include "sim/pipeline.hpp"
#include "sim/units.hpp"

namespace rbcx::sim {

// Thrown by Simulation::step when a node velocity is not finite or above one lattice spacing
// per step: the coupling has blown up, and going on would spread garbage (or nothing) into the
// fluid. The state is left as it was before the node update.
struct Instability : std::runtime_error {
  Instability(long step, int node, double speed);
  long step;
  int node;
  double speed;
};

struct RunSetup {
  Dimensionless flow;
  membrane::CellSpec cell;  // radius is ignored: flow.radius sets it (in lattice spacings)
  std::string law = "skalak";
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

struct Diagnostics {
  double t_star = 0;
  Section section;                 // D_xy, theta in the shear plane
  Ellipsoid ellipsoid;             // the same from the volume's inertia ellipsoid (RP98's measure)
  double marker_angle_deg = 0;     // marker about the section centroid
  // The disc's long axis in the shear plane, its normal followed through time (sim/orientation.hpp):
  // set by the run loop, which keeps that history; the section's theta for a sphere, whose
  // normal is not defined.
  double axis_deg = 0;
  double volume_rel = 1, area_rel = 1;
  membrane::EnergyBudget energy;   // lattice units
  double min_angle_deg = 0;        // smallest triangle angle of the deformed mesh
  double lattice_mass = 0;         // sum of rho over the box
};

// Everything a run needs to continue bit for bit: the lattice's raw populations and step count,
// the node positions and the integrated t*. The rest (cell, moduli, units) follows from the
// setup. The force field is not kept: each step spreads it afresh.
struct State {
  long steps = 0;
  double t_star = 0;
  membrane::Points X;
  std::vector<double> populations;
  int population_layout = lattice::Lattice<double>::state_layout;  // see Lattice::restore_state
};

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
};

class Simulation {
 public:
  explicit Simulation(const RunSetup& setup);

  void step();
  void run(long n) {
    for (long k = 0; k < n; ++k) step();
  }
  // How a step is scheduled: the forces beside the lattice's unforced rows (two or more
  // threads), or the stages one after the other. Both give the same bits; which is faster
  // depends on the machine and on how heavy the forces are (issue 19, measured on 2 cores: at
  // level 3 without bending the overlap was 5% slower, at level 4 with bending 4% faster), so
  // by default (measure) steps 16 to 79 after the setup or a retune alternate the two in
  // batches of 8 and the faster one is kept.
  enum class Schedule { measure, overlapped, in_sequence };
  void set_schedule(Schedule s);
  bool overlapped() const;  // how the next step runs
  // One lattice step by itself, with the force field, forced rows and kept velocity the last
  // step left: what the fluid costs in a coupled step, for `rbcx bench step`. The cell does not
  // move, so the run is no longer one of the scene's after this.
  void step_lattice_alone() {
    std::visit([](auto& l) { l.step(); }, lat_);
  }
  // Steps until t* >= t (rounding the number of steps up).
  void run_to(double t_star);

  // Changes what can change without restarting the cell: G and Re (so the shear rate and the
  // membrane moduli), bending, the law and C, the effect "elasticity". Everything else (cell,
  // mesh, box, resolution, tau, kernel, collision) must equal the current setup, or this throws
  // std::invalid_argument saying a restart is needed. Applies from the next step on.
  void retune(const RunSetup& s);

  long steps() const {
    return std::visit([](const auto& l) { return l.steps(); }, lat_);
  }
  // t* = integral of gammadot dt: the sum over steps, since a retune may change gammadot.
  double t_star() const { return t_star_; }
  const RunSetup& setup() const { return setup_; }
  State state() const;
  // Throws std::invalid_argument if the state does not fit this setup (other mesh or lattice).
  void restore(const State& s);
  const LatticeUnits& units() const { return units_; }
  const membrane::Cell& cell() const { return cell_; }
  const membrane::Points& positions() const { return X_; }  // lattice coordinates
  const membrane::Points& velocities() const { return U_; }  // of the last step, lattice units
  // The fluid, in the precision of the setup: f is called with a const Lattice<double>& or
  // Lattice<float>& (a generic lambda), and its result returned.
  template <class F>
  decltype(auto) visit_lattice(F&& f) const {
    return std::visit(std::forward<F>(f), lat_);
  }
  double wall_speed() const {
    return visit_lattice([](const auto& l) { return l.wall_speed(); });
  }
  Diagnostics diagnostics() const;
  StepTimes times() const;
  // The step's stages, compiled from the setup's effects, with their times (pipeline.hpp).
  const std::vector<Stage>& stages() const { return stages_; }
  // The physics effects this setup computes: what the stages were compiled from.
  EffectSet effects() const;

 private:
  // f(lattice, its spreader) in the setup's precision (defined in simulation.cpp, its only user).
  template <class F>
  void visit_coupling(F&& f);
  void run_stage(StageKind k);
  void step_in_sequence();
  void step_overlapped();
  void compile();

  RunSetup setup_;
  LatticeUnits units_;
  membrane::Cell cell_;     // reference shape, centred at the origin
  membrane::Membrane membrane_;
  // Populations and force field in double or single precision; the membrane, the coupling's
  // sums and the node positions stay double.
  std::variant<lattice::Lattice<double>, lattice::Lattice<float>> lat_;
  std::variant<coupling::Spreader<double>, coupling::Spreader<float>> spreader_;
  membrane::Points X_, F_, U_;
  double V0_ = 0, A0_ = 0;
  double t_star_ = 0;
  std::vector<Stage> stages_;
  bool can_overlap_ = false;  // two or more threads
  Schedule schedule_ = Schedule::measure;
  bool measuring_ = false;    // schedule_ was measure: a retune measures again
  long trial_step_ = 0;       // steps since the measurement began
  double trial_seconds_[2] = {0, 0};  // in sequence, overlapped
  double step_seconds_ = 0;  // wall clock of whole steps
  bool first_force_stage_triangles_ = false;  // which stage converts the nodes for the forces
  StageKind last_force_stage_ = StageKind::spread;  // which one writes F_
};

}  // namespace rbcx::sim
