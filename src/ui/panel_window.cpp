#include "ui/panel_window.hpp"

#include <imgui.h>

#include <algorithm>

namespace rbcx::ui {

std::array<float, 4> begin_panel_window(const char* title, float width_fraction, int W, int H) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.Fonts->Fonts.Size > 1) ImGui::PushFont(io.Fonts->Fonts[H >= 900 ? 2 : 1]);
  const float w = std::max(260.0f, width_fraction * W);
  ImGui::SetNextWindowPos(ImVec2(W - w - 8, 8), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(w, H - 16.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.88f);
  ImGui::Begin(title, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushItemWidth(-0.42f * w);
  return {W - w - 8, 8.0f, W - 8.0f, H - 8.0f};
}

float panel_column_width(float width_fraction, int W) { return std::max(260.0f, width_fraction * W) + 16; }

view::Frame view_in_frame(const view::Snapshot& s, view::ViewOptions o, const std::string& view, int view_width, int W,
                          int H) {
  o.width = view_width;
  o.height = H;
  view::Frame f = view == "profile" ? view::view_profile(s, o) : view::view_3d(s, o);
  f.width = W;
  f.height = H;
  return f;
}

void end_panel_window() {
  ImGui::PopItemWidth();
  ImGui::End();
  if (ImGui::GetIO().Fonts->Fonts.Size > 1) ImGui::PopFont();
}

void place(WidgetRects& rects, std::string label, bool frame_only) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const float x1 = frame_only ? lo.x + ImGui::CalcItemWidth() : hi.x;
  rects.push_back({std::move(label), {lo.x, lo.y, x1, hi.y}});
}

void notice_text(const std::string& text) {
  if (text.empty()) return;
  ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(170, 60, 0, 255));
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

}  // namespace rbcx::ui
