// `rbcx bench render`: frames per second of the renderer, PNG encoding time.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/bench_commands.hpp"
#include "app/commands.hpp"
#include "bench/render_bench.hpp"

namespace rbcx::app {

namespace {

const char* render_usage =
    "usage: rbcx bench render [--sizes 1280x720,1920x1080] [--seconds S] [--msaa N] [--json]\n"
    "Frames per second of the 3-D view of a level-4 cell (2562 nodes) with shear-plane streamlines,\n"
    "split into building the draw lists and drawing + read-back, next to an empty frame (clear and\n"
    "read-back only) and the goal of 10 frames/s; and the PNG encoding time of one frame at the\n"
    "fast setting (no filter search, light deflate; used for frame sequences) and the default one.\n"
    "--msaa N: samples per pixel (default 4, as `rbcx render`; `rbcx serve` draws its live frames with 1).\n";

}  // namespace

int bench_render_cmd(int argc, char** argv) {
  std::vector<std::string> sizes{"1280x720", "1920x1080"};
  double seconds = 1.0;
  bool json = false;
  int msaa = 4;
  BenchArgs args(argc, argv, "render", render_usage);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "--json") {
      json = true;
    } else if (arg == "--sizes") {
      sizes = split(args.value());
    } else if (arg == "--seconds") {
      seconds = seconds_arg(args.value());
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
  std::vector<perf::RenderBenchResult> rs;
  for (const std::string& s : sizes) {
    int w = 0, h = 0;
    if (std::sscanf(s.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
      throw UsageError{"bench", "--sizes takes WIDTHxHEIGHT items (16 to 8192), got '" + s + "'"};
    rs.push_back(perf::bench_render(w, h, seconds, msaa));
  }
  if (json) {
    std::printf("[\n");
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const auto& r = rs[k];
      std::printf("  {\"width\": %d, \"height\": %d, \"msaa\": %d, \"nodes\": %d, \"frames\": %d, \"view_ms\": %.3f, "
                  "\"draw_ms\": %.3f, \"empty_frame_ms\": %.3f, \"fps\": %.2f, \"goal_ratio\": %.3f, "
                  "\"empty_ratio\": %.3f, \"png_fast_ms\": %.2f, \"png_default_ms\": %.2f}%s\n",
                  r.width, r.height, r.msaa, r.nodes, r.frames, r.view_ms, r.draw_ms, r.empty_ms, r.fps, r.goal_ratio,
                  r.empty_ratio, r.png_fast_ms, r.png_default_ms, k + 1 < rs.size() ? "," : "");
    }
    std::printf("]\n");
    return 0;
  }
  std::printf("%10s %6s %8s %8s %9s %7s %9s %10s %11s %13s\n", "size", "nodes", "view ms", "draw ms", "empty ms",
              "fps", "fps/goal", "vs empty", "png fast ms", "png default ms");
  for (const auto& r : rs)
    std::printf("%4dx%-5d %6d %8.2f %8.2f %9.2f %7.1f %8.2fx %9.2fx %11.1f %13.1f\n", r.width, r.height, r.nodes,
                r.view_ms, r.draw_ms, r.empty_ms, r.fps, r.goal_ratio, r.empty_ratio, r.png_fast_ms, r.png_default_ms);
  return 0;
}

}  // namespace rbcx::app
