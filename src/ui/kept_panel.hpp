#pragma once
// Live frames (rbcx serve) redraw the panel's widgets only when something about them changed, or
// at most every `interval` seconds for the read-outs that move with the solver (t*, steps, the
// plots); between, the panel's pixels kept from the last frame that drew it are pasted into a
// frame drawn without it. Drawing the panel is a third of a live frame's CPU time in llvmpipe
// (about 3-4 ms of 10 at 1280x720), and each ms a frame takes is taken from the solver beside it.
// The panel window sits apart from the 3-D view, over the frame's clear colour, so a pasted panel
// is the same pixels as a drawn one when nothing in it changed (tested).
#include <array>
#include <chrono>

#include "render/image.hpp"

namespace rbcx::ui {

class KeptPanel {
 public:
  using clock = std::chrono::steady_clock;
  explicit KeptPanel(double interval_seconds = 0.2)
      : interval_(std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(interval_seconds))) {}
  // Whether this frame must draw the widgets: something the panel shows changed (input, the scene
  // in force, pause, a notice), nothing is kept for this frame size, or the kept pixels are stale.
  bool due(bool changed, int width, int height, clock::time_point now) const;
  // After a frame that drew the widgets: keep the panel window's pixels (x0, y0, x1, y1).
  void keep(const render::Image& frame, const std::array<float, 4>& window, clock::time_point now);
  // Into a frame of the same size drawn without the widgets.
  void paste(render::Image& frame) const;
  void forget() { kept_ = false; }

 private:
  clock::duration interval_;
  bool kept_ = false;
  clock::time_point at_{};
  int x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0;  // the kept rectangle, half-open
  render::Image pixels_;                   // the frame it was taken from (its storage is reused)
};

}  // namespace rbcx::ui
