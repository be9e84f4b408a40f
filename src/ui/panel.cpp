#include "ui/panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "coupling/delta.hpp"
#include "sim/effects.hpp"
#include "view/colour.hpp"

namespace rbcx::ui {

std::string duration_text(double s) {
  char b[32];
  if (!std::isfinite(s)) return "-";
  if (s < 10)
    std::snprintf(b, sizeof b, "%.2g s", s);
  else if (s < 90)
    std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 5400)
    std::snprintf(b, sizeof b, "%.1f min", s / 60);
  else
    std::snprintf(b, sizeof b, "%.1f h", s / 3600);
  return b;
}

namespace {
// Mesh levels with their node counts, as the combo lists them.
const char* mesh_items[] = {"level 0 (12 nodes)",   "level 1 (42 nodes)",   "level 2 (162 nodes)",
                            "level 3 (642 nodes)",  "level 4 (2562 nodes)", "level 5 (10242 nodes)"};
// The combos' items are the name tables' labels (common/names.hpp), in table order.
template <class E, std::size_t N>
std::array<const char*, N> labels(const Name<E> (&t)[N]) {
  std::array<const char*, N> a{};
  for (std::size_t i = 0; i < N; ++i) a[i] = t[i].label;
  return a;
}
template <class E, std::size_t N>
int index_of(const Name<E> (&t)[N], const std::string& v) {
  for (std::size_t i = 0; i < N; ++i)
    if (v == t[i].name) return static_cast<int>(i);
  return 0;
}
const auto kernel_items = labels(coupling::kernel_names);
const auto colour_items = labels(view::node_scalar_names);
const char* view_items[] = {"3d", "profile"};

int index_of(const char* const* items, int n, const std::string& v) {
  for (int i = 0; i < n; ++i)
    if (v == items[i]) return i;
  return 0;
}
}  // namespace

void draw_panel(const run::Frame& f, const PanelView& v, int W, int H) {
  const scene::Scene& sc = *f.scene;
  ImGuiIO& io = ImGui::GetIO();
  if (io.Fonts->Fonts.Size > 1) ImGui::PushFont(io.Fonts->Fonts[H >= 900 ? 2 : 1]);
  const float w = std::max(260.0f, v.width_fraction * W);
  ImGui::SetNextWindowPos(ImVec2(W - w - 8, 8), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(w, H - 16.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.88f);
  ImGui::Begin("rbcx", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushItemWidth(-0.42f * w);
  // Controls, at the values in force.
  float G = static_cast<float>(sc.G);
  ImGui::SliderFloat("G", &G, 1e-4f, 10.0f, "%.4g", ImGuiSliderFlags_Logarithmic);
  float th0 = static_cast<float>(sc.theta0_deg);
  ImGui::SliderFloat("theta0 (deg)", &th0, -90, 90, "%.0f");
  int level = std::clamp(sc.mesh_level, 0, 5);
  ImGui::Combo("mesh", &level, mesh_items, 6);
  bool re_auto = sc.Re_auto;
  ImGui::Checkbox("Re auto", &re_auto);
  ImGui::SameLine();
  ImGui::Text("Re = %.3g", sc.Re);
  float bend = static_cast<float>(sc.bending);
  ImGui::SliderFloat("bending", &bend, 0.0f, 0.1f, "%.4f");
  int kernel = index_of(coupling::kernel_names, sc.kernel);
  ImGui::Combo("kernel", &kernel, kernel_items.data(), static_cast<int>(kernel_items.size()));
  ImGui::TextUnformatted("effects");
  // Two per row, in the order of the effect table; the second column starts past the widest
  // left-hand label (half the panel cut "volume_constraint" short).
  const ImGuiStyle& style = ImGui::GetStyle();
  float widest = 0.0f;
  int column = 0;
  for (const sim::EffectInfo& e : sim::effect_table)
    if (column++ % 2 == 0) widest = std::max(widest, ImGui::CalcTextSize(e.name).x);
  const float second = std::max(0.5f * w, style.WindowPadding.x + ImGui::GetFrameHeight() +
                                               2.0f * style.ItemInnerSpacing.x + widest + style.ItemSpacing.x);
  column = 0;
  for (const sim::EffectInfo& e : sim::effect_table) {
    bool on = sim::has(sc.effects, e.effect);
    if (column++ % 2) ImGui::SameLine(second);
    ImGui::Checkbox(e.name, &on);
  }
  int view = index_of(view_items, 2, v.view), colour = index_of(view::node_scalar_names, v.colour);
  ImGui::Combo("view", &view, view_items, 2);
  ImGui::Combo("colour map", &colour, colour_items.data(), static_cast<int>(colour_items.size()));
  ImGui::Button(v.paused ? "Play" : "Pause");
  ImGui::SameLine();
  ImGui::Button("Reset");
  ImGui::Separator();

  // Read-outs.
  ImGui::Text("t* = %.3f   steps = %ld", f.t_star, f.steps);
  if (v.deterministic)
    ImGui::Text("speed (cost model): %.0f steps/s", f.model_seconds_per_step > 0 ? 1.0 / f.model_seconds_per_step : 0.0);
  else
    ImGui::Text("speed: %.0f steps/s", f.measured_steps_per_second);
  const float plot_h = std::max(40.0f, 0.11f * H);
  char label[64];
  std::snprintf(label, sizeof label, "D_xy %.3f", f.d_history.empty() ? 0.0f : f.d_history.back());
  ImGui::PlotLines("##dxy", f.d_history.data(), static_cast<int>(f.d_history.size()), 0, label, FLT_MAX, FLT_MAX,
                   ImVec2(ImGui::GetContentRegionAvail().x, plot_h));
  std::snprintf(label, sizeof label, "theta %.1f deg", f.theta_history.empty() ? 0.0f : f.theta_history.back());
  ImGui::PlotLines("##theta", f.theta_history.data(), static_cast<int>(f.theta_history.size()), 0, label, FLT_MAX, FLT_MAX,
                   ImVec2(ImGui::GetContentRegionAvail().x, plot_h));
  ImGui::TextWrapped("regime: %s", sim::describe(f.regime).c_str());
  ImGui::Text("volume %+.3f%%   area %+.3f%%", 100 * (f.volume_rel - 1), 100 * (f.area_rel - 1));
  // What the chosen resolution costs, from the measured cost model (sim/cost.hpp).
  const double left = std::max(0.0, f.t_end - f.t_star) * f.model_seconds_per_tstar;
  ImGui::Text("cost: %s per t*, %s to t* = %g", duration_text(f.model_seconds_per_tstar).c_str(), duration_text(left).c_str(),
              f.t_end);
  if (!f.notice.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(170, 60, 0, 255));
    ImGui::TextWrapped("%s", f.notice.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::PopItemWidth();
  ImGui::End();
  if (io.Fonts->Fonts.Size > 1) ImGui::PopFont();
}

}  // namespace rbcx::ui
