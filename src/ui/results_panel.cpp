#include "ui/results_panel.hpp"

#include <imgui.h>

#include <algorithm>

#include "view/colour.hpp"

namespace rbcx::ui {

namespace {
void place(ResultsPanelActions& a, std::string label, bool frame_only = false) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const float x1 = frame_only ? lo.x + ImGui::CalcItemWidth() : hi.x;
  a.widgets.push_back({std::move(label), {lo.x, lo.y, x1, hi.y}});
}
const char* view_items[] = {"3d", "profile"};
}  // namespace

ResultsPanelActions draw_results_panel(const ResultsPanelView& v, int W, int H) {
  ResultsPanelActions a;
  ImGuiIO& io = ImGui::GetIO();
  if (io.Fonts->Fonts.Size > 1) ImGui::PushFont(io.Fonts->Fonts[H >= 900 ? 2 : 1]);
  const float w = std::max(260.0f, v.width_fraction * W);
  ImGui::SetNextWindowPos(ImVec2(W - w - 8, 8), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(w, H - 16.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.88f);
  ImGui::Begin("rbcx results", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                            ImGuiWindowFlags_NoSavedSettings);
  a.window = {W - w - 8, 8.0f, W - 8.0f, H - 8.0f};
  ImGui::PushItemWidth(-0.42f * w);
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
  if (!v.message.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(170, 60, 0, 255));
    ImGui::TextWrapped("%s", v.message.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::PopItemWidth();
  ImGui::End();
  if (io.Fonts->Fonts.Size > 1) ImGui::PopFont();
  return a;
}

}  // namespace rbcx::ui
