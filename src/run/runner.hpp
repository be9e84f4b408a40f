#pragma once
// The run loop, written once: the cadence of steps, outputs and snapshots, the watchdog and the
// regime, for `rbcx run`, the solver thread of `rbcx play` and anything else that runs a scene.
// It knows no files and no GL: what happens at an output (a results file, a checkpoint, a
// progress line, a frame) is an Observer's business.
//
// Cadence: outputs fall at multiples of run.output_every (snapshots at those of snapshot_every)
// on the cell's own clock, from t* = 0; the output for time T is taken after the first step
// whose t* reaches T. Steps, not the summed t*, decide it (t* adds gammadot per step and can end a
// rounding short of T after the very step that reaches it); a live change of the shear rate
// starts a new segment counted from the step it applies at.
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "sim/regime.hpp"
#include "sim/simulation.hpp"
#include "sim/watchdog.hpp"

namespace rbcx::run {

// One row per output, what the regime classifier reads.
struct Series {
  std::vector<double> t, theta, marker, D;
  std::vector<double> axis;  // Diagnostics::axis_deg: what the regime is classified on
};

// How a run (or one cell of a session, before a restart) ended.
enum class End { running, done, until, stopped, failed };
struct Outcome {
  End end = End::running;
  std::string reason;  // failed: the watchdog's message; stopped: what stopped it
};

class Runner;

// Told what the run does; called on the thread that runs it.
class Observer {
 public:
  virtual ~Observer() = default;
  // A cell begins (also after a restart), before its first output.
  virtual void begin(const Runner&) {}
  // An output row at its time, and a snapshot when `snapshot`; the watchdog passed this state.
  // The runner's counts already include this output.
  virtual void output(const Runner&, const sim::Diagnostics&, bool /*snapshot*/) {}
  // The run, or this cell before a restart, ends.
  virtual void end(const Runner&, const Outcome&) {}
};

class Runner {
 public:
  // Builds the cell and the fluid of the scene. `threads`: OpenMP threads of the lattice (0: all).
  explicit Runner(const scene::Scene& sc, int threads = 0);

  // Continues from a checkpoint: its state, output counts, and the series so far (the regime is
  // classified over the whole run). Throws std::invalid_argument if the state does not fit.
  void resume(const sim::SavedState& s, long samples, long snapshots, Series so_far);
  // Observers are told in the order they were added; they must outlive the runner's use of them.
  void observe(Observer& o) { observers_.push_back(&o); }

  // Tells the observers the cell begins and, unless resumed, takes the output at t* = 0.
  void begin();
  // One step, then the outputs falling due. A blow-up, or a watchdog check failed at an output,
  // returns the alarm (nothing is output then).
  std::optional<sim::Alarm> step();
  // Steps until `stop_steps` or until `stop` reads non-zero (checked every step). Stopping between
  // outputs runs the watchdog there too. Ends: done (t_end reached), until (stop_steps short of
  // it), stopped (the flag; reason empty, the caller names it), failed (the alarm's message).
  Outcome run_until(long stop_steps, const std::atomic<int>* stop = nullptr);
  // Tells the observers the run ended.
  void end(const Outcome& o);

  // Live changes. retune: what the solver can change in place (G, Re, bending, law, elasticity);
  // throws std::invalid_argument (a restart is needed) or std::runtime_error (refused) and then
  // leaves everything as it was. restart: a fresh cell and fluid from the scene, its clock and
  // outputs from zero; the observers see the old cell end and the new one begin.
  void retune(const scene::Scene& sc);
  void restart(const scene::Scene& sc);

  // Steps at which the cell's t* reaches t (in the current shear-rate segment).
  long steps_at(double t_star) const;
  long end_steps() const { return steps_at(scene_->t_end); }

  const sim::Simulation& simulation() const { return *sim_; }
  void lend_threads(int k) { sim_->lend_threads(k); }  // sim::Simulation::lend_threads
  const scene::Scene& scene() const { return *scene_; }
  // The scene in force, shared with frames that show it (replaced, never changed, on a change).
  std::shared_ptr<const scene::Scene> scene_ptr() const { return scene_; }
  long samples() const { return next_output_; }
  long snapshots() const { return next_snapshot_; }
  const Series& series() const { return series_; }
  // The motion since the last live change of the dynamics (a new G, modulus or membrane term;
  // sim::same_dynamics), or since t* = 0: a cell's regime is a property of one G.
  sim::Regime regime() const;
  double regime_since() const { return regime_since_; }

 private:
  void output(bool snapshot);
  void start_segment();

  std::shared_ptr<const scene::Scene> scene_;
  int threads_ = 0;
  std::unique_ptr<sim::Simulation> sim_;
  std::vector<Observer*> observers_;
  Series series_;
  double regime_since_ = 0;  // t* of the last change of the dynamics
  // The disc's normal, followed output by output (sim/orientation.hpp); a sphere has none and
  // its regime is read from the section's axis.
  bool follow_normal_ = true;
  Eigen::Vector3d normal_ = Eigen::Vector3d::Zero();
  bool resumed_ = false;
  // Outputs taken so far (the next one's index) and snapshots likewise.
  long next_output_ = 0, next_snapshot_ = 0;
  // The current shear-rate segment: its first step and t*.
  long segment_steps_ = 0;
  double segment_t_ = 0;
};

}  // namespace rbcx::run
