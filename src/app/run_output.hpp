#pragma once
// What a run writes: results.h5 (time series, snapshots with their velocity slices, the regime
// at the end) and results.xdmf. Shared by `rbcx run` and `rbcx play`; the solver knows nothing
// of it.
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/results.hpp"
#include "run/runner.hpp"
#include "scene/scene.hpp"
#include "sim/regime.hpp"
#include "sim/simulation.hpp"

namespace rbcx::app {

class RunOutput {
 public:
  // Creates PATH.partial (see io::ResultsWriter). Throws std::runtime_error.
  RunOutput(const std::string& h5_path, const scene::Scene& sc, const sim::Simulation& run);
  // Continues the results of an interrupted run (rbcx run --resume) from the checkpoint's counts.
  RunOutput(const std::string& h5_path, const scene::Scene& sc, const sim::Simulation& run, long samples, long snapshots);
  // One output row of these diagnostics, and a snapshot when asked (with the velocity slice if
  // the effect is on).
  void sample(const sim::Simulation& run, const sim::Diagnostics& d, bool snapshot);
  void progress(const sim::Simulation& run);
  // How the run ended (root attributes `status`: "done", "until", "stopped" or "failed", and
  // `status_reason`: the watchdog's message or what stopped it), for sweeps and scripts.
  void status(const run::Outcome& o);
  // Writes the regime, finishes the file and writes the XDMF index beside it (once).
  void finish(const sim::Regime& regime);
  long samples() const { return writer_->samples(); }
  long snapshots() const { return writer_->snapshots(); }
  long slices() const { return slices_written_; }  // velocity slices computed for snapshots
  // Wall clock from the start; `deterministic` outputs store 0 instead (recordings must give
  // identical files on any machine).
  void set_deterministic(bool d) { deterministic_ = d; }

 private:
  double wall() const;
  void describe(const scene::Scene& sc, const sim::Simulation& run);
  std::string h5_, xdmf_;
  scene::Scene scene_;
  int nodes_ = 0, triangles_ = 0;
  bool slices_ = false, deterministic_ = false, finished_ = false;
  long slices_written_ = 0;
  std::unique_ptr<io::ResultsWriter> writer_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

// The rows an interrupted run wrote, for the regime over the whole run when it resumes: the
// first `samples` of them (PATH.partial if the run did not finish, else PATH).
run::Series series_so_far(const std::string& h5_path, long samples);

// A results file per cell of a run: `name(k)` gives the path of the k-th (0 for the run's own,
// 1, 2, ... after restarts). Each output is a row; the end writes the regime and finishes it.
class ResultsObserver : public run::Observer {
 public:
  ResultsObserver(std::function<std::string(int)> name, bool deterministic)
      : name_(std::move(name)), deterministic_(deterministic) {}
  // Continues the file of an interrupted run instead of starting one.
  void resume(std::unique_ptr<RunOutput> out) { out_ = std::move(out), cells_ = 1; }
  void begin(const run::Runner& r) override;
  void output(const run::Runner& r, const sim::Diagnostics& d, bool snapshot) override;
  void end(const run::Runner& r, const run::Outcome& o) override;
  long slices() const { return slices_ + (out_ ? out_->slices() : 0); }  // over every cell's file

 private:
  long slices_ = 0;
  std::function<std::string(int)> name_;
  bool deterministic_ = false;
  int cells_ = 0;
  std::unique_ptr<RunOutput> out_;
};

// The checkpoint: at the first output after run.checkpoint_every wall-clock minutes (it holds
// the whole lattice: 200 MB at level 4; 0 means only at the stop), and always at the end; after a
// failed check, the last state the watchdog passed at a snapshot (a copy of the lattice kept in
// memory, renewed at each snapshot).
class Checkpointer : public run::Observer {
 public:
  Checkpointer(std::string path, const scene::Scene& sc, bool resumed)
      : path_(std::move(path)), every_seconds_(60.0 * sc.checkpoint_every), resumed_(resumed) {}
  void begin(const run::Runner& r) override {
    if (resumed_ && r.snapshots() > 0) keep(r);
  }
  void output(const run::Runner& r, const sim::Diagnostics&, bool snapshot) override {
    // Snapshots are states worth keeping, and so is a fresh run's first.
    if (snapshot || r.samples() == 1) keep(r);
    if (every_seconds_ > 0 && std::chrono::duration<double>(clock::now() - last_).count() > every_seconds_) {
      write(r, r.simulation().save(), r.samples(), r.snapshots());
      last_ = clock::now();
    }
  }
  void end(const run::Runner& r, const run::Outcome& o) override {
    if (o.end != run::End::failed)
      write(r, r.simulation().save(), r.samples(), r.snapshots());
    else if (good_.populations.size())
      write(r, good_, good_samples_, good_snapshots_);
  }

  // What the last checkpoint cost: its size and the seconds it took to write (the README's
  // checkpoint cost per level comes from this line of `rbcx run`).
  double last_mb() const { return last_mb_; }
  double last_seconds() const { return last_seconds_; }
  int written() const { return written_; }

 private:
  using clock = std::chrono::steady_clock;
  void keep(const run::Runner& r) {
    good_ = r.simulation().save();
    good_samples_ = r.samples();
    good_snapshots_ = r.snapshots();
  }
  // The scene in force (a live session's changes included) goes with the state.
  void write(const run::Runner& r, const sim::SavedState& st, long samples, long snapshots);
  std::string path_;
  double last_mb_ = 0, last_seconds_ = 0;
  int written_ = 0;
  double every_seconds_;
  bool resumed_;
  clock::time_point last_ = clock::now();
  sim::SavedState good_;
  long good_samples_ = 0, good_snapshots_ = 0;
};


}  // namespace rbcx::app
