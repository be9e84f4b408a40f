#pragma once
// A session: one cell simulated on its own solver thread, driven by a scene (file + overrides)
// and changed by commands. The solver thread owns the Runner (and so the cell, the cadence of
// outputs, the watchdog and the regime, as in `rbcx run`); at every frame time it
// publishes a Frame (a plain copy of what drawing and the panel need) through a Channel, and the
// renderer never touches solver state. Commands (from a UI, or a recording's timeline) are queued
// and applied between steps; timeline commands carry their t* and are applied by the solver
// itself at the first step boundary at or after it, so a recording is deterministic.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "run/channel.hpp"
#include "run/core_loan.hpp"
#include "run/plot_history.hpp"
#include "run/runner.hpp"
#include "scene/scene.hpp"
#include "sim/regime.hpp"
#include "sim/simulation.hpp"
#include "view/snapshot.hpp"

namespace rbcx::run {

// A change to the running cell. Live: G, Re (auto when `re_auto`), bending, an effect on/off.
// Restarting the cell: theta0, mesh level, kernel. Control: pause, resume, reset, stop; step
// (run to the next frame, then pause); set_speed (hold the solver to `value` t* per wall
// second, 0: no limit).
struct Command {
  enum class Kind {
    set_G, set_Re, set_bending, set_effect, set_theta0, set_mesh_level, set_kernel, pause, resume, reset, stop, step,
    set_speed
  };
  Kind kind;
  double value = 0;
  std::string text;  // effect name or kernel
  bool on = true;    // set_effect; set_Re: true = "auto"
  double at_t = -1;  // t* to apply at (timeline); < 0: as soon as possible
};

// What one frame shows, published by the solver thread.
struct Frame {
  long index = 0;
  double t_star = 0, t_end = 0;
  long steps = 0;
  view::Snapshot snapshot;
  double volume_rel = 1, area_rel = 1;
  // t*, D and theta at every frame time so far, for the panel's plots: shared with the
  // session, not copied (run/plot_history.hpp); the view draws at most a few thousand of them.
  HistoryView history;
  sim::Regime regime;             // classified over the outputs so far, as the results file will be
  std::shared_ptr<const scene::Scene> scene;  // the resolved scene now in force (shared, not copied)
  double model_seconds_per_step = 0, model_seconds_per_tstar = 0;
  double measured_steps_per_second = 0;
  std::string notice;             // the latest, e.g. "cell restarted: mesh level 3" (stays shown)
  std::vector<std::string> events;  // every notice since the previous frame
  std::string error;              // set when the run stopped on an error
  bool last = false;
  bool paused = false;            // the solver waits (a frame is still published after a change)
  double speed = 0;               // t* per wall second the solver is held to (0: no limit)
  std::vector<std::string> stages;  // the step's stages in force, by name (sim/pipeline.hpp)
  std::string schedule;  // how the steps run: "measuring" (the trial), "in_sequence", "overlapped" or "pipelined"
};


struct SessionOptions {
  double frame_every = 0.1;  // t* between frames
  double t_end = 0;          // 0: the scene's run.t_end
  bool lossless = true;
  int threads = 0;           // OpenMP threads of the lattice (0: all)
  // Whether frames carry the shear-plane velocity slice (for streamlines): only when a view
  // shows them, so a recording without streamline views computes none for its frames.
  bool frame_slices = true;
  std::vector<Command> timeline;
  // Live exploration (rbcx serve): start paused at t* = 0 (with one frame published), and keep
  // going past t_end instead of ending there.
  bool start_paused = false;
  bool open_ended = false;
  // Live: also a frame whenever this much wall time passed since the last (0: only at frame_every
  // t*), so a slow cell still moves on screen. Never in recordings: it depends on the machine.
  double frame_every_seconds = 0;
  // Told of every output on the solver thread (the app writes the results file from one); a
  // restarted cell ends for them and begins again.
  std::vector<Observer*> observers;
  std::function<void(const sim::Simulation&)> after_step;  // optional, every step (tests)
  // Optional: cores lent to the viewer while it draws or encodes a frame (run/core_loan.hpp);
  // each step runs on the threads it leaves. Must outlive the session.
  const CoreLoan* loan = nullptr;
};

class Session {
 public:
  Session(std::string scene_path, std::vector<std::string> overrides, SessionOptions o);
  ~Session();  // stops and joins the solver thread
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void start();
  void post(const Command& c);  // thread-safe; applied between steps
  // The next frame (waits); false when the run has ended and every frame was taken.
  bool next(Frame& f) { return frames_.take(f); }
  // The next frame if one is ready, without waiting; `ended` tells whether none will come.
  bool try_next(Frame& f, bool* ended = nullptr) { return frames_.try_take(f, ended); }
  void stop();
  long dropped_frames() const { return frames_.dropped(); }
  long frame_slices() const { return slices_; }  // velocity slices computed for frames so far
  const scene::Scene& initial_scene() const { return initial_; }
  // The changes the solver applied since the last call, each with the session t* it applied
  // at (at_t), in order: what a recording of the live session needs to replay it step for step.
  // Refused changes are not in it; resets are (the clock went back to 0).
  std::vector<Command> take_applied();

 private:
  void loop();
  void apply(const Command& c);
  void restart(const std::string& why, bool reset_clock);
  Frame make_frame(long index);

  SessionOptions opt_;
  scene::Scene initial_, scene_;
  std::unique_ptr<Runner> runner_;
  double t_offset_ = 0;  // t* of the current cell's start (restarts keep the clock running)
  double t_end_ = 0;
  std::shared_ptr<PlotHistory> history_ = std::make_shared<PlotHistory>();  // a reset starts a new one
  std::string notice_;
  std::vector<std::string> events_;
  void note(const std::string& n) {
    notice_ = n;
    events_.push_back(n);
  }
  bool paused_ = false;
  bool step_once_ = false;  // pause again after the next frame
  double speed_ = 0;
  std::mutex q_mutex_;
  std::condition_variable q_cv_;
  std::vector<Command> queue_;
  std::mutex applied_mutex_;
  std::vector<Command> applied_;
  void applied(Command c);
  std::atomic<bool> stop_{false};
  std::atomic<long> slices_{0};
  Channel<Frame> frames_;
  std::thread thread_;
};

}  // namespace rbcx::run
