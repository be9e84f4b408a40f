// `rbcx bench render`: frames per second of the renderer, PNG encoding time.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/bench_commands.hpp"
#include "app/commands.hpp"
#include "app/serve_shared.hpp"
#include "bench/render_bench.hpp"
#include "render/context.hpp"
#include "run/session.hpp"
#include "ui/panel.hpp"
#include "ui/panel_window.hpp"
#include "view/views.hpp"

namespace rbcx::app {

namespace {

const char* render_usage =
    "usage: rbcx bench render [--sizes 1280x720,1920x1080] [--seconds S] [--msaa N] [--json]\n"
    "Frames per second of the 3-D view of a level-4 cell (2562 nodes) with shear-plane streamlines,\n"
    "split into building the draw lists and drawing + read-back, next to an empty frame (clear and\n"
    "read-back only) and the goal of 10 frames/s; and the PNG encoding time of one frame at the\n"
    "fast setting (no filter search, light deflate; used for frame sequences) and the default one.\n"
    "--msaa N: samples per pixel (default 4, as `rbcx render`; `rbcx serve` draws its live frames with 1).\n"
    "--live: what `rbcx serve` draws instead: its default level-3 cell (642 nodes) at t* = 0 with\n"
    "streamlines and the live panel, one sample per pixel (unless --msaa), and the JPEG it sends;\n"
    "cpu ms is the CPU time of all threads per frame, what a frame takes from a solver beside it;\n"
    "kept ms and kept cpu ms the same for a frame whose panel is pasted, not drawn (4 of 5 frames in\n"
    "`rbcx serve` while the solver runs: the panel is redrawn 5 times a second, or on a change).\n";

// The first frame of `rbcx serve`'s default session (paused at t* = 0), drawn as serve draws it:
// the 3-D view left of the live panel.
struct LiveScene {
  run::Frame first;
  ui::PanelView pv;
  ui::PanelEdits edits;
  perf::BenchScene scene;
  LiveScene() {
    std::vector<std::string> overrides;
    const std::string path = default_live_scene(overrides);
    run::SessionOptions so;
    so.start_paused = true;
    so.open_ended = true;
    so.lossless = false;
    run::Session session(path, overrides, so);
    session.start();
    if (!session.next(first)) throw std::runtime_error("bench render --live: the live session gave no frame");
    session.stop();
    pv.interactive = true;
    pv.deterministic = false;
    scene.nodes = static_cast<int>(first.snapshot.positions.cols());
    scene.frame = [this](int w, int h) {
      return ui::view_in_frame(first.snapshot, {}, pv.view, w - static_cast<int>(ui::panel_column_width(pv.width_fraction, w)),
                               w, h);
    };
  }
  void widgets_for(int w, int h) {
    scene.widgets = [this, w, h] { ui::draw_panel(first, pv, w, h, &edits); };
  }
};

}  // namespace

int bench_render_cmd(int argc, char** argv) {
  std::vector<std::string> sizes{"1280x720", "1920x1080"};
  double seconds = 1.0;
  bool json = false;
  int msaa = 0;  // 0: the mode's own (4, or 1 with --live)
  bool live = false;
  BenchArgs args(argc, argv, "render", render_usage);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "--json") {
      json = true;
    } else if (arg == "--sizes") {
      sizes = split(args.value());
    } else if (arg == "--seconds") {
      seconds = seconds_arg(args.value());
    } else if (arg == "--live") {
      live = true;
    } else if (arg == "--msaa") {
      const std::string v = args.value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end || n < 1 || n > 16)
        throw UsageError{"bench", "--msaa takes a whole number of samples per pixel, 1 to 16, got '" + v + "'"};
      msaa = static_cast<int>(n);
    } else {
      args.unknown();
    }
  }
  if (args.help()) return 0;
  if (msaa == 0) msaa = live ? 1 : 4;
  std::unique_ptr<LiveScene> ls;
  if (live) render::draw_on_one_thread();  // as serve draws
  if (live) ls = std::make_unique<LiveScene>();
  std::vector<perf::RenderBenchResult> rs;
  for (const std::string& s : sizes) {
    int w = 0, h = 0;
    if (std::sscanf(s.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
      throw UsageError{"bench", "--sizes takes WIDTHxHEIGHT items (16 to 8192), got '" + s + "'"};
    if (ls) ls->widgets_for(w, h);
    rs.push_back(perf::bench_render(w, h, seconds, msaa, ls ? &ls->scene : nullptr));
  }
  if (json) {
    std::printf("[\n");
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const auto& r = rs[k];
      std::printf("  {\"width\": %d, \"height\": %d, \"msaa\": %d, \"live\": %s, \"nodes\": %d, \"frames\": %d, "
                  "\"view_ms\": %.3f, \"draw_ms\": %.3f, \"cpu_ms\": %.3f, \"empty_frame_ms\": %.3f, \"fps\": %.2f, "
                  "\"goal_ratio\": %.3f, \"empty_ratio\": %.3f, \"png_fast_ms\": %.2f, \"png_default_ms\": %.2f, "
                  "\"jpeg_ms\": %.2f, \"kept_panel_draw_ms\": %.3f, \"kept_panel_cpu_ms\": %.3f}%s\n",
                  r.width, r.height, r.msaa, r.live ? "true" : "false", r.nodes, r.frames, r.view_ms, r.draw_ms, r.cpu_ms,
                  r.empty_ms, r.fps, r.goal_ratio, r.empty_ratio, r.png_fast_ms, r.png_default_ms, r.jpeg_ms,
                  r.kept_draw_ms, r.kept_cpu_ms, k + 1 < rs.size() ? "," : "");
    }
    std::printf("]\n");
    return 0;
  }
  std::printf("%10s %6s %8s %8s %7s %9s %7s %9s %10s %11s %13s %8s", "size", "nodes", "view ms", "draw ms", "cpu ms",
              "empty ms", "fps", "fps/goal", "vs empty", "png fast ms", "png default ms", "jpeg ms");
  std::printf(live ? " %8s %12s\n" : "\n", "kept ms", "kept cpu ms");
  for (const auto& r : rs) {
    std::printf("%4dx%-5d %6d %8.2f %8.2f %7.2f %9.2f %7.1f %8.2fx %9.2fx %11.1f %13.1f %8.2f", r.width, r.height,
                r.nodes, r.view_ms, r.draw_ms, r.cpu_ms, r.empty_ms, r.fps, r.goal_ratio, r.empty_ratio, r.png_fast_ms,
                r.png_default_ms, r.jpeg_ms);
    if (live) std::printf(" %8.2f %12.2f", r.kept_draw_ms, r.kept_cpu_ms);
    std::printf("\n");
  }
  return 0;
}

}  // namespace rbcx::app
