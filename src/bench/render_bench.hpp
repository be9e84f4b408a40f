#pragma once
// Frames per second of the renderer for a level-4 cell with streamlines (or a caller's frame),
// split into building the draw lists (view layer), drawing + read-back (GL), the CPU time this
// takes on all threads, and PNG and JPEG encoding; against an empty frame (clear and read-back
// only) measured in the same run, and against the goal of 10 frames per second.
#include <functional>

#include "view/frame.hpp"
#include "view/snapshot.hpp"

namespace rbcx::perf {

struct RenderBenchResult {
  int width = 0, height = 0, nodes = 0, frames = 0, msaa = 4;
  double view_ms = 0, draw_ms = 0, empty_ms = 0;       // per frame
  double png_fast_ms = 0, png_default_ms = 0;          // per frame, one encoding thread
  double fps = 0;                                      // 1000 / (view_ms + draw_ms): PNGs go off-thread
  double goal_ratio = 0;                               // fps / 10
  double empty_ratio = 0;                              // (view_ms + draw_ms) / empty_ms
  // CPU time per frame of every thread of the process (the caller's and llvmpipe's) while
  // drawing: what a frame takes from a solver sharing the machine, where draw_ms is wall time.
  double cpu_ms = 0;
  double jpeg_ms = 0;  // JPEG (quality 80, as `rbcx serve` sends) of the last frame, one thread
  // With a scene's widgets: the same frame drawn without them (`rbcx serve` pastes its kept
  // panel into most live frames, ui/kept_panel.hpp), wall and CPU ms per frame; 0 otherwise.
  double kept_draw_ms = 0, kept_cpu_ms = 0;
  bool live = false;
};

// What is drawn: the frame for a size and the ImGui widgets drawn over it (none: the 3-D view
// alone). Without one, bench_snapshot()'s level-4 cell.
struct BenchScene {
  std::function<view::Frame(int width, int height)> frame;
  std::function<void()> widgets;
  int nodes = 0;
};

// msaa: samples per pixel of the renderer (4: `rbcx render`'s default; 1: `rbcx serve`'s live frames).
RenderBenchResult bench_render(int width, int height, double seconds, int msaa = 4, const BenchScene* scene = nullptr);

// The benchmark's frame content: a level-4 biconcave cell at 30 deg with a vortex-like flow slice
// (also what warms the renderer up before `rbcx bench play` starts its clock).
view::Snapshot bench_snapshot();

}  // namespace rbcx::perf
