// `rbcx run SCENE [--set key=value]... [--out DIR]`: simulate a scene and write
// DIR/results.h5 and DIR/results.xdmf.
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/folder_lock.hpp"
#include "app/run_output.hpp"
#include "app/results_view.hpp"
#include "io/checkpoint.hpp"
#include "io/results_reader.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "scene/validity.hpp"
#include "run/runner.hpp"
#include "sim/regime.hpp"
#include "sim/simulation.hpp"

namespace rbcx::app {

scene::Scene scene_from_args(const char* command, int argc, char** argv, int& a);

namespace {

const char* run_usage =
    "usage: rbcx run SCENE [--set section.key=value]... [--out DIR] [--until T]\n"
    "       rbcx run --resume DIR [--until T]\n"
    "Simulates the scene and writes DIR/results.h5 (time series, mesh, snapshots) and\n"
    "DIR/results.xdmf (opens in ParaView). DIR defaults to rbcx-out. Ctrl-C or SIGTERM stop the\n"
    "run cleanly with the data so far intact and DIR/checkpoint.h5 written; --until T stops the\n"
    "same way at t* = T. --resume DIR continues from DIR/checkpoint.h5 and gives the same time\n"
    "series as an uninterrupted run (bit for bit with the same thread count).\n";

std::atomic<int> stop_signal{0};
extern "C" void on_signal(int sig) { stop_signal = sig; }

std::string clock_text(double s) {
  char b[32];
  const long t = static_cast<long>(s + 0.5);
  std::snprintf(b, sizeof b, "%02ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

// The progress line: a bar on a terminal, a line per tenth of the run in a log.
class ProgressLine : public run::Observer {
 public:
  ProgressLine(double t_end, long total_steps) : t_end_(t_end), total_(total_steps), tty_(isatty(STDOUT_FILENO)) {}
  void begin(const run::Runner& r) override { steps0_ = r.simulation().steps(); }
  void output(const run::Runner& r, const sim::Diagnostics&, bool) override {
    const sim::Simulation& run = r.simulation();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double rate = (run.steps() - steps0_) / std::max(wall, 1e-9);
    const double left = (total_ - run.steps()) / std::max(rate, 1e-9);
    if (tty_) {
      const int bar = static_cast<int>(30.0 * run.steps() / total_);
      std::printf("\r  t* %7.3f / %g [%-30s] %6.0f steps/s, %s left ", run.t_star(), t_end_,
                  std::string(static_cast<std::size_t>(std::max(bar, 0)), '#').c_str(), rate, clock_text(left).c_str());
      std::fflush(stdout);
    } else {
      const int decile = static_cast<int>(10.0 * run.steps() / total_);
      if (decile > last_decile_) {
        last_decile_ = decile;
        std::printf("  t* %.3f (%d%%), %.0f steps/s, %s left\n", run.t_star(), 10 * decile, rate, clock_text(left).c_str());
        std::fflush(stdout);
      }
    }
  }
  void finish_line() const {
    if (tty_) std::printf("\n");
  }

  double t_end_;
  long total_;
  bool tty_;
  long steps0_ = 0;
  int last_decile_ = 0;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace

int cmd_run(int argc, char** argv) {
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::fputs(run_usage, stdout);
    return 0;
  }
  int a = 1;
  scene::Scene sc;
  std::string out = "rbcx-out";
  io::Checkpoint resume;
  bool resuming = false;
  double until = -1;
  if (argc >= 2 && !std::strcmp(argv[1], "--resume")) {
    if (argc < 3) throw UsageError{"run", "--resume needs the folder of the run to continue"};
    out = argv[2];
    a = 3;
    try {
      resume = io::read_checkpoint(out + "/checkpoint.h5");
      sc = scene::parse(resume.scene_toml, out + "/checkpoint.h5 (its scene)");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rbcx run: cannot resume: %s\n", e.what());
      return 1;
    }
    resuming = true;
  } else {
    try {
      sc = scene_from_args("run", argc, argv, a);
    } catch (const scene::SceneError& e) {
      std::fprintf(stderr, "rbcx run: %s\n", e.what());
      return 1;
    }
  }
  for (; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--out" && a + 1 < argc && !resuming) {
      out = argv[++a];
    } else if (arg == "--until" && a + 1 < argc) {
      char* end = nullptr;
      until = std::strtod(argv[++a], &end);
      if (*end || !(until > 0)) throw UsageError{"run", "--until takes a positive t*, got '" + std::string(argv[a]) + "'"};
    } else {
      throw UsageError{"run", "unknown option '" + arg + "'" + (resuming ? " (a resumed run keeps its scene and folder)" : "")};
    }
  }
  // The same warnings as `rbcx check` gives for this scene.
  for (const std::string& w : scene::warnings(sc)) std::fprintf(stderr, "warning: %s\n", w.c_str());

  run::Runner runner(sc);
  const sim::LatticeUnits& u = runner.simulation().units();
  const std::string h5 = out + "/results.h5";
  const FolderLock writer(out, resuming ? "run --resume" : "run");  // before anything there is opened for writing
  ResultsObserver results([&](int) { return h5; }, false);
  if (resuming) {
    sim::SavedState st;
    st.steps = resume.steps;
    st.t_star = resume.t_star;
    st.X = std::move(resume.positions);
    st.populations = std::move(resume.populations);
    st.population_layout = resume.population_layout;
    try {
      runner.resume(st, resume.samples, resume.snapshots, series_so_far(h5, resume.samples));
      results.resume(std::make_unique<RunOutput>(h5, sc, runner.simulation(), resume.samples, resume.snapshots));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rbcx run: cannot resume %s: %s\n", out.c_str(), e.what());
      return 1;
    }
  }
  Checkpointer checkpoints(out + "/checkpoint.h5", sc, resuming);
  ProgressLine progress(sc.t_end, runner.end_steps());
  runner.observe(results);
  runner.observe(checkpoints);
  runner.observe(progress);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const long total_steps = runner.end_steps();
  std::printf("rbcx run %s: %d^3 lattice, %d nodes, %ld steps to t* = %g -> %s\n", sc.source.c_str(), u.n,
              runner.simulation().cell().mesh.size(), total_steps, sc.t_end, h5.c_str());
  if (resuming)
    std::printf("resuming at t* = %.4g (step %ld, %ld samples, %ld snapshots)\n", runner.simulation().t_star(),
                runner.simulation().steps(), runner.samples(), runner.snapshots());
  std::fflush(stdout);

  runner.begin();
  const long steps0 = runner.simulation().steps();
  const auto t0 = std::chrono::steady_clock::now();
  run::Outcome outcome = runner.run_until(runner.steps_at(until > 0 ? std::min(until, sc.t_end) : sc.t_end), &stop_signal);
  if (outcome.end == run::End::stopped)
    outcome.reason = stop_signal == SIGINT ? "interrupted (Ctrl-C)" : "terminated (SIGTERM)";
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  runner.end(outcome);  // the checkpoint, the regime, the file finished
  const sim::Simulation& run = runner.simulation();
  if (outcome.end == run::End::failed) {
    // And a picture of the last good snapshot, to see what went wrong where.
    try {
      const io::ResultsReader r(h5);
      if (!r.snapshot_times().empty()) {
        FigureSpec f;
        render::Renderer renderer;
        render::write_png(out + "/last_good.png", renderer.render(figure_frame({&r}, f)), render::png_small);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rbcx run: no final frame (%s)\n", e.what());
    }
  }
  progress.finish_line();
  if (outcome.end == run::End::failed || outcome.end == run::End::stopped) {
    std::fprintf(stderr, "rbcx run: %s at t* = %.4g; results so far are in %s%s\n", outcome.reason.c_str(), run.t_star(),
                 h5.c_str(), stop_signal ? "; continue with rbcx run --resume " : "");
    if (stop_signal) std::fprintf(stderr, "%s\n", out.c_str());
    return stop_signal ? 128 + stop_signal : 3;
  }
  if (outcome.end == run::End::until) {
    std::printf("stopped at t* = %.4g as asked (--until); continue with rbcx run --resume %s\n", run.t_star(), out.c_str());
    return 0;
  }
  std::printf("done: t* = %g in %s (%ld steps, %.0f steps/s); %ld samples, %ld snapshots\n", run.t_star(),
              clock_text(wall).c_str(), run.steps(), (run.steps() - steps0) / std::max(wall, 1e-9), runner.samples(),
              runner.snapshots());
  std::printf("regime: %s\n", sim::describe(runner.regime()).c_str());
  if (const std::string c = sim::describe_cycles(runner.regime()); !c.empty()) std::printf("        %s\n", c.c_str());
  std::printf("checkpoint: %d written, the last %.0f MB in %.2f s (run.checkpoint_every = %g min)\n", checkpoints.written(),
              checkpoints.last_mb(), checkpoints.last_seconds(), sc.checkpoint_every);
  return 0;
}

}  // namespace rbcx::app
