#pragma once
// The panel of `rbcx serve results.h5`: a viewer of a saved run. A timeline to scrub (the
// run's snapshots), play/pause through them, the view and colour map, and export of what is
// on screen as a PNG or a movie; read-outs of the run (G, mesh, regime, D_xy and theta).
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rbcx::ui {

struct ResultsPanelView {
  std::string file, regime, view = "3d", colour = "none", message;
  double G = 0, t_star = 0, D_xy = 0, theta_deg = 0;
  int mesh_level = 0, snapshot = 0, snapshots = 1;
  bool playing = false;
  float width_fraction = 0.27f;
};

struct ResultsPanelActions {
  std::optional<int> snapshot;
  std::optional<std::string> view, colour;
  bool toggle_play = false, export_png = false, export_movie = false;
  std::array<float, 4> window{};
  std::vector<std::pair<std::string, std::array<float, 4>>> widgets;
};

// Call inside an ImGui frame.
ResultsPanelActions draw_results_panel(const ResultsPanelView& v, int frame_width, int frame_height);

}  // namespace rbcx::ui
