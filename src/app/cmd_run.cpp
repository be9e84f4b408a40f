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
#include <string>

#include "app/commands.hpp"
#include "app/run_output.hpp"
#include "scene/scene.hpp"
#include "sim/regime.hpp"
#include "sim/simulation.hpp"

namespace rbcx::app {

scene::Scene scene_from_args(const char* command, int argc, char** argv, int& a);

namespace {

const char* run_usage =
    "usage: rbcx run SCENE [--set section.key=value]... [--out DIR]\n"
    "Simulates the scene and writes DIR/results.h5 (time series, mesh, snapshots) and\n"
    "DIR/results.xdmf (opens in ParaView). DIR defaults to rbcx-out. Ctrl-C or SIGTERM stop the\n"
    "run cleanly with the data so far intact.\n";

std::atomic<int> stop_signal{0};
extern "C" void on_signal(int sig) { stop_signal = sig; }

std::string clock_text(double s) {
  char b[32];
  const long t = static_cast<long>(s + 0.5);
  std::snprintf(b, sizeof b, "%02ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

}  // namespace

int cmd_run(int argc, char** argv) {
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::fputs(run_usage, stdout);
    return 0;
  }
  int a = 1;
  scene::Scene sc;
  try {
    sc = scene_from_args("run", argc, argv, a);
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "rbcx run: %s\n", e.what());
    return 1;
  }
  std::string out = "rbcx-out";
  for (; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--out" && a + 1 < argc) {
      out = argv[++a];
    } else {
      throw UsageError{"run", "unknown option '" + arg + "'"};
    }
  }
  for (const std::string& w : sc.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());

  const sim::RunSetup setup = scene::run_setup(sc);
  sim::Simulation run(setup);
  const sim::LatticeUnits& u = run.units();
  std::filesystem::create_directories(out);
  const std::string h5 = out + "/results.h5";
  RunOutput results(h5, sc, run);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const bool tty = isatty(STDOUT_FILENO);
  const long total_steps = static_cast<long>(std::ceil(sc.t_end * u.steps_per_tstar - 1e-9));
  std::printf("rbcx run %s: %d^3 lattice, %d nodes, %ld steps to t* = %g -> %s\n", sc.source.c_str(), u.n,
              run.cell().mesh.size(), total_steps, sc.t_end, h5.c_str());
  std::fflush(stdout);

  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  results.sample(run, sc.snapshot_every > 0);
  long next_output = 1, next_snapshot = 1;
  int last_decile = 0;
  std::string stopped;
  while (run.t_star() < sc.t_end - 1e-12) {
    const double t_out = std::min(sc.t_end, next_output * sc.output_every);
    // Step to the next output time, watching for a signal and for a blow-up.
    const long target = static_cast<long>(std::ceil(t_out * u.steps_per_tstar - 1e-9));
    while (run.steps() < target && !stop_signal) run.step();
    if (stop_signal) {
      stopped = stop_signal == SIGINT ? "interrupted (Ctrl-C)" : "terminated (SIGTERM)";
      break;
    }
    if (!run.positions().allFinite()) {
      stopped = "stopped: a membrane node position became non-finite at step " + std::to_string(run.steps()) +
                " (numerical instability); lower flow.Re or use flow.Re = \"auto\" (see rbcx check)";
      break;
    }
    const bool snap = sc.snapshot_every > 0 && run.t_star() >= next_snapshot * sc.snapshot_every - 1e-9;
    results.sample(run, snap);
    if (snap) ++next_snapshot;
    ++next_output;
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    results.progress(run);
    const double rate = run.steps() / std::max(wall, 1e-9);
    const double left = (total_steps - run.steps()) / std::max(rate, 1e-9);
    if (tty) {
      const int bar = static_cast<int>(30.0 * run.steps() / total_steps);
      std::printf("\r  t* %7.3f / %g [%-30s] %6.0f steps/s, %s left ", run.t_star(), sc.t_end,
                  std::string(static_cast<std::size_t>(bar), '#').c_str(), rate, clock_text(left).c_str());
      std::fflush(stdout);
    } else {
      const int decile = static_cast<int>(10.0 * run.steps() / total_steps);
      if (decile > last_decile) {
        last_decile = decile;
        std::printf("  t* %.3f (%d%%), %.0f steps/s, %s left\n", run.t_star(), 10 * decile, rate, clock_text(left).c_str());
        std::fflush(stdout);
      }
    }
  }
  const double wall = std::chrono::duration<double>(clock::now() - t0).count();
  results.progress(run);
  const sim::Regime regime = results.finish();
  if (tty) std::printf("\n");
  if (!stopped.empty()) {
    std::fprintf(stderr, "rbcx run: %s at t* = %.4g; results so far are in %s\n", stopped.c_str(), run.t_star(), h5.c_str());
    return stop_signal ? 128 + stop_signal : 3;
  }
  std::printf("done: t* = %g in %s (%ld steps, %.0f steps/s); %ld samples, %ld snapshots\n", run.t_star(),
              clock_text(wall).c_str(), run.steps(), run.steps() / std::max(wall, 1e-9), results.samples(),
              results.snapshots());
  if (regime.motion == sim::Motion::tumbling)
    std::printf("regime: tumbling, half-turn period %.3g t*\n", regime.period);
  else if (regime.motion == sim::Motion::swinging)
    std::printf("regime: swinging, period %.3g t*, inclination %.1f +- %.1f deg\n", regime.period, regime.mean_deg,
                regime.amplitude_deg);
  else
    std::printf("regime: undetermined (two periods not yet seen)\n");
  return 0;
}

}  // namespace rbcx::app
