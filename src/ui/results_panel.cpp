#include "ui/results_panel.hpp"

#include <imgui.h>

#include <algorithm>

#include "ui/panel_window.hpp"
#include "view/colour.hpp"

namespace rbcx::ui {

namespace {
const char* view_items[] = {"3d", "profile"};
void place(ResultsPanelActions& a, std::string label, bool frame_only = false) { ui::place(a.widgets, std::move(label), frame_only); }
}  // namespace

ResultsPanelActions draw_results_panel(const ResultsPanelView& v, int W, int H) {
  ResultsPanelActions a;
  a.window = begin_panel_window("rbcx results", v.width_fraction, W, H);
  ImGui::TextWrapped("%s", v.file.c_str());
  ImGui::Text("G = %.4g   mesh level %d", v.G, v.mesh_level);
  ImGui::Separator();
  // The timeline: one stop per snapshot the run saved.
  int k = v.snapshot;
  if (ImGui::SliderInt("snapshot", &k, 0, std::max(0, v.snapshots - 1), "%d")) a.snapshot = k;
  place(a, "snapshot", true);
  if (ImGui::Button(v.playing ? "Pause" : "Play")) a.toggle_play = true;
  place(a, "play");
  ImGui::SameLine();
  ImGui::Text("t* = %.3f  (%d of %d)", v.t_star, v.snapshot + 1, v.snapshots);
  int view = v.view == "profile" ? 1 : 0;
  if (ImGui::Combo("view", &view, view_items, 2)) a.view = view_items[view];
  place(a, "view", true);
  std::vector<const char*> colours;
  int colour = 0;
  for (std::size_t i = 0; i < std::size(view::node_scalar_names); ++i) {
    colours.push_back(view::node_scalar_names[i].label);
    if (v.colour == view::node_scalar_names[i].name) colour = static_cast<int>(i);
  }
  if (ImGui::Combo("colour map", &colour, colours.data(), static_cast<int>(colours.size())))
    a.colour = view::node_scalar_names[colour].name;
  place(a, "colour map", true);
  if (ImGui::Button("Export PNG")) a.export_png = true;
  place(a, "export png");
  ImGui::SameLine();
  if (ImGui::Button("Export movie")) a.export_movie = true;
  place(a, "export movie");
  ImGui::Separator();
  ImGui::Text("D_xy = %.4f   theta = %.2f deg", v.D_xy, v.theta_deg);
  ImGui::TextWrapped("regime: %s", v.regime.empty() ? "(not in this file)" : v.regime.c_str());
  ImGui::TextWrapped("Drag outside the panel to orbit, wheel to zoom. Exports show the view without this panel.");
  notice_text(v.message);
  end_panel_window();
  return a;
}

}  // namespace rbcx::ui
