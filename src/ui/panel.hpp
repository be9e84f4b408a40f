#pragma once
// The exploration panel: Dear ImGui widgets drawn into the frames, a function of the state only
// (immediate mode). It shows the controls (G, theta0, mesh, Re, bending, kernel, effects, view,
// colour map, play/pause/reset) at their current values and the read-outs (t*, speed, live
// D_xy and theta plots, regime, volume and area drift, and what the resolution costs).
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "run/session.hpp"

namespace rbcx::ui {

struct PanelView {
  std::string view = "3d", colour = "none", flow = "lab";
  bool paused = false;
  // Recordings are deterministic: the panel then shows the cost model's speed, never a
  // measured one (which differs from machine to machine).
  bool deterministic = true;
  float width_fraction = 0.27f;  // of the frame width
  // Live (rbcx serve): the panel also offers Step and the simulation speed.
  bool interactive = false;
  double speed = 0;  // t* per wall second the solver is held to; 0: as fast as it goes
  bool recording = false;  // a live recording is being made (the button then stops it)
  std::string message;     // the viewer's own notice (e.g. where a recording went)
};

// What a person did with the widgets in one ImGui frame (nothing, in a recording: its panel is
// drawn without input). The caller turns it into session commands and view changes.
struct PanelActions {
  std::optional<double> G, theta0_deg, bending, speed, Re;
  std::optional<bool> re_auto;  // switched: true = auto, false = fixed at the Re in force
  std::optional<int> mesh_level;
  std::optional<std::string> kernel, view, colour;
  std::vector<std::pair<std::string, bool>> effects;  // effect name, on
  bool toggle_pause = false, reset = false, step = false, toggle_record = false;
  // Where the panel and its widgets are on the frame (x0, y0, x1, y1 in pixels), by label: for
  // the status endpoint, so scripts and tests find a widget without knowing the layout.
  std::array<float, 4> window{};
  std::vector<std::pair<std::string, std::array<float, 4>>> widgets;
  bool popup_open = false;  // a combo's list is open (it reaches outside the window)
};

// Values a widget holds while it is being dragged or typed into: the solver has not applied
// them yet, so the frame's scene would pull the widget back. Kept by the caller across frames.
struct PanelEdits {
  double G = 0, Re = 0;
  float theta0 = 0, bending = 0, speed = 0;
  bool Re_active = false;
  bool G_active = false, theta0_active = false, bending_active = false, speed_active = false;
};

// Call inside an ImGui frame (Renderer::render's widgets callback).
PanelActions draw_panel(const run::Frame& f, const PanelView& v, int frame_width, int frame_height,
                        PanelEdits* edits = nullptr);

// "12 s", "3.4 min", "2.1 h": a duration for read-outs.
std::string duration_text(double seconds);

}  // namespace rbcx::ui
