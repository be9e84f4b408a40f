// `rbcx bench play`: what rendering while recording costs the solver.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/bench_commands.hpp"
#include "app/commands.hpp"
#include "bench/render_bench.hpp"
#include "render/movie.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "ui/panel.hpp"
#include "run/session.hpp"
#include "view/views.hpp"

namespace rbcx::app {

namespace {

const char* play_usage =
    "usage: rbcx bench play [--scene FILE] [--t-end T] [--every T] [--repeats N] [--set k=v]...\n"
    "What rendering while recording costs the solver: the same session (default: the validation\n"
    "scene at its default level 4, a frame every 0.1 t*) run twice on its solver thread, once with\n"
    "frames taken and discarded and once rendered at 1280x720 with the panel, PNG-encoded (on the\n"
    "writer thread) and piped to ffmpeg, alternately, N times each (default 2); reports solver\n"
    "steps/s of both and their ratio.\n";

// Seconds of one session; `render` draws, encodes and pipes every frame. The frames are taken on
// a thread of their own which, when rendering, yields to the solver as `rbcx play` does, so
// the priority of this (the calling) thread never changes between runs.
double play_once(const std::string& scene, const std::vector<std::string>& sets, double t_end, double every, bool render,
                 long& steps) {
  run::SessionOptions o;
  o.frame_every = every;
  o.t_end = t_end;
  run::Session s(scene, sets, o);
  const std::string dir = (std::filesystem::temp_directory_path() / "rbcx_bench_play").string();
  std::string error;
  // What a long recording pays per frame is the question, so the one-off start-up (llvmpipe
  // compiling its shaders and pipeline variants on the first draws, ffmpeg and x264 starting) is
  // done before the clock starts (a recording pays it once, at its start).
  std::unique_ptr<render::Renderer> r;
  std::unique_ptr<render::AsyncPngWriter> png;
  std::unique_ptr<render::MovieWriter> movie;
  auto draw = [&](const run::Frame& f) {
    view::ViewOptions vo;
    vo.width = 1280 - 362;
    vo.height = 720;
    view::Frame fr = view::view_3d(f.snapshot, vo);
    fr.width = 1280;
    ui::PanelView pv;
    return r->render(fr, [&] { ui::draw_panel(f, pv, 1280, 720); });
  };
  std::promise<void> ready;
  std::thread consumer([&] {
    try {
      if (render) {
        // As `rbcx play` does: the thread that draws yields to the solver, and what it starts
        // (llvmpipe's threads, the PNG writer, ffmpeg) inherits that.
        yield_to_solver();
        std::filesystem::create_directories(dir);
        r = std::make_unique<render::Renderer>();
        png = std::make_unique<render::AsyncPngWriter>();
        movie = std::make_unique<render::MovieWriter>(dir + "/movie.mp4", 1280, 720, 10.0);
        run::Frame warm;
        warm.snapshot = perf::bench_snapshot();
        for (int k = 0; k < 2; ++k) movie->add(draw(warm));
        png->write(dir + "/warm.png", draw(warm));
        png->flush();
      }
      ready.set_value();
      run::Frame f;
      long k = 0;
      while (s.next(f)) {
        if (!f.error.empty()) throw std::runtime_error(f.error);
        steps = f.steps;
        if (!render) continue;
        render::Image img = draw(f);
        movie->add(img);
        png->write(dir + "/frame_" + std::to_string(k++) + ".png", std::move(img));
      }
      if (render) {
        png->flush();
        movie->finish();
      }
    } catch (const std::exception& e) {
      error = e.what();
      try {
        ready.set_value();
      } catch (...) {
      }
    }
  });
  ready.get_future().wait();
  const auto t0 = std::chrono::steady_clock::now();
  s.start();
  consumer.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::filesystem::remove_all(dir);
  if (!error.empty()) throw std::runtime_error(error);
  return seconds;
}

}  // namespace

int bench_play_cmd(int argc, char** argv) {
  std::string scene = std::string(RBCX_SOURCE_DIR) + "/assets/scenes/validation_G0.2.toml";
  std::vector<std::string> sets;
  double t_end = 0.3, every = 0.1;
  int repeats = 2;
  BenchArgs args(argc, argv, "play", play_usage);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "--scene") {
      scene = args.value();
    } else if (arg == "--set") {
      sets.push_back(args.value());
    } else if (arg == "--t-end") {
      t_end = seconds_arg(args.value());
    } else if (arg == "--every") {
      every = seconds_arg(args.value());
    } else if (arg == "--repeats") {
      repeats = int_list("--repeats", args.value(), 1, 20).front();
    } else {
      args.unknown();
    }
  }
  if (args.help()) return 0;
  // Alternating runs (bare, rendered, bare, rendered): this machine's speed drifts by several
  // percent from minute to minute, and alternating spreads the drift over both.
  double rate[2] = {0, 0}, lo[2] = {1e300, 1e300}, hi[2] = {0, 0};
  long steps = 0;
  for (int rep = 0; rep < 2 * repeats; ++rep) {
    const int drawn = rep % 2;
    long n = 0;
    const double sec = play_once(scene, sets, t_end, every, drawn == 1, n);
    const double r = n / sec;
    steps = n;
    rate[drawn] += r / repeats;
    lo[drawn] = std::min(lo[drawn], r);
    hi[drawn] = std::max(hi[drawn], r);
  }
  const double frames = std::floor(t_end / every + 1e-9) + 1;
  std::printf("session to t* = %g, a frame every %g t* (%.0f frames), %ld steps, %d runs of each\n", t_end, every, frames,
              steps, repeats);
  std::printf("  frames discarded:          %8.1f steps/s (%.1f-%.1f)\n", rate[0], lo[0], hi[0]);
  std::printf("  rendered + PNG + movie:    %8.1f steps/s (%.1f-%.1f)\n", rate[1], lo[1], hi[1]);
  std::printf("  solver speed kept:         %7.1f%%  (goal >= 90%%)\n", 100.0 * rate[1] / rate[0]);
  return 0;
}

}  // namespace rbcx::app
