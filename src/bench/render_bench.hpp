#pragma once
// Frames per second of the renderer for a level-4 cell with streamlines, split into building the
// draw lists (view layer), drawing + read-back (GL), and PNG encoding at the fast and the default
// zlib level; against an empty frame (clear and read-back only) measured in the same run, and
// against the goal of 10 frames per second.
#include "view/snapshot.hpp"

namespace rbcx::perf {

struct RenderBenchResult {
  int width = 0, height = 0, nodes = 0, frames = 0, msaa = 4;
  double view_ms = 0, draw_ms = 0, empty_ms = 0;       // per frame
  double png_fast_ms = 0, png_default_ms = 0;          // per frame, one encoding thread
  double fps = 0;                                      // 1000 / (view_ms + draw_ms): PNGs go off-thread
  double goal_ratio = 0;                               // fps / 10
  double empty_ratio = 0;                              // (view_ms + draw_ms) / empty_ms
};

// msaa: samples per pixel of the renderer (4: `rbcx render`'s default; 1: `rbcx serve`'s live frames).
RenderBenchResult bench_render(int width, int height, double seconds, int msaa = 4);

// The benchmark's frame content: a level-4 biconcave cell at 30 deg with a vortex-like flow slice
// (also what warms the renderer up before `rbcx bench play` starts its clock).
view::Snapshot bench_snapshot();

}  // namespace rbcx::perf
