#pragma once
// The exploration panel: Dear ImGui widgets drawn into the frames, a function of the state only
// (immediate mode). It shows the controls (G, theta0, mesh, Re, bending, kernel, effects, view,
// colour map, play/pause/reset) at their current values and the read-outs (t*, speed, live
// D_xy and theta plots, regime, volume and area drift, and what the resolution costs).
#include <string>

#include "run/session.hpp"

namespace rbcx::ui {

struct PanelView {
  std::string view = "3d", colour = "none", flow = "lab";
  bool paused = false;
  // Recordings are deterministic: the panel then shows the cost model's speed, never a
  // measured one (which differs from machine to machine).
  bool deterministic = true;
  float width_fraction = 0.27f;  // of the frame width
};

// Call inside an ImGui frame (Renderer::render's widgets callback).
void draw_panel(const run::Frame& f, const PanelView& v, int frame_width, int frame_height);

// "12 s", "3.4 min", "2.1 h": a duration for read-outs.
std::string duration_text(double seconds);

}  // namespace rbcx::ui
