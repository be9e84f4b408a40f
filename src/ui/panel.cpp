#include "ui/panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "coupling/delta.hpp"
#include "sim/effects.hpp"
#include "ui/panel_window.hpp"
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
// A plot of the frame's history as ImGui's getter sees it: every stride-th point of the first
// size (and the last one), so a long run draws at most plot_points values.
constexpr std::size_t plot_points = 2048;
struct HistorySamples {
  const run::HistoryView* h;
  bool D;  // D_xy, else theta
  std::size_t stride() const { return h->size > plot_points ? (h->size + plot_points - 1) / plot_points : 1; }
  int count() const { return h->empty() ? 0 : static_cast<int>((h->size - 1 + stride() - 1) / stride() + 1); }
  static float get(void* data, int i) {
    const HistorySamples& s = *static_cast<const HistorySamples*>(data);
    const std::size_t k = std::min(static_cast<std::size_t>(i) * s.stride(), s.h->size - 1);
    const run::PlotHistory::Point& p = (*s.h->points)[k];
    return s.D ? p.D : p.theta_deg;
  }
};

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

void place(PanelActions& a, std::string label, bool frame_only = false) { ui::place(a.widgets, std::move(label), frame_only); }

// G as a double slider: a typed 0.3 reaches the solver as the double 0.3, not as 0.3f.
bool held_slider(const char* label, double scene_value, double& held, bool& active, double lo, double hi, const char* fmt,
                 ImGuiSliderFlags flags) {
  if (!active) held = scene_value;
  const bool changed = ImGui::SliderScalar(label, ImGuiDataType_Double, &held, &lo, &hi, fmt, flags);
  active = ImGui::IsItemActive();
  return changed;
}

// A slider whose value is the scene's except while the person holds it.
bool held_slider(const char* label, float scene_value, float& held, bool& active, float lo, float hi, const char* fmt,
                 ImGuiSliderFlags flags) {
  if (!active) held = scene_value;
  const bool changed = ImGui::SliderFloat(label, &held, lo, hi, fmt, flags);
  active = ImGui::IsItemActive();
  return changed;
}
}  // namespace

PanelActions draw_panel(const run::Frame& f, const PanelView& v, int W, int H, PanelEdits* edits) {
  const scene::Scene& sc = *f.scene;
  PanelActions a;
  PanelEdits local;
  PanelEdits& e = edits ? *edits : local;
  a.window = begin_panel_window("rbcx", v.width_fraction, W, H);
  const float w = a.window[2] - a.window[0];
  // Controls, at the values in force. G and bending change the running cell as they move;
  // theta0 restarts the cell, so it applies when the slider is let go.
  if (held_slider("G", sc.G, e.G, e.G_active, 1e-4, 10.0, "%.4g", ImGuiSliderFlags_Logarithmic))
    a.G = e.G;
  place(a, "G", true);
  held_slider("theta0 (deg)", static_cast<float>(sc.theta0_deg), e.theta0, e.theta0_active, -90, 90, "%.0f", 0);
  if (ImGui::IsItemDeactivatedAfterEdit()) a.theta0_deg = e.theta0;
  place(a, "theta0", true);
  int level = std::clamp(sc.mesh_level, 0, 5);
  if (ImGui::Combo("mesh", &level, mesh_items, 6)) a.mesh_level = level;
  place(a, "mesh", true);
  bool re_auto = sc.Re_auto;
  if (ImGui::Checkbox("Re auto", &re_auto)) a.re_auto = re_auto;
  place(a, "Re auto");
  ImGui::SameLine();
  ImGui::Text("Re = %.3g", sc.Re);
  // A fixed Re: its own slider (logarithmic), applied when let go.
  if (v.interactive && !sc.Re_auto) {
    held_slider("Re", sc.Re, e.Re, e.Re_active, 1e-3, 10.0, "%.4g", ImGuiSliderFlags_Logarithmic);
    if (ImGui::IsItemDeactivatedAfterEdit()) a.Re = e.Re;
    place(a, "Re", true);
  }
  if (held_slider("bending", static_cast<float>(sc.bending), e.bending, e.bending_active, 0.0f, 0.1f, "%.4f", 0))
    a.bending = e.bending;
  place(a, "bending", true);
  int kernel = index_of(coupling::kernel_names, sc.kernel);
  if (ImGui::Combo("kernel", &kernel, kernel_items.data(), static_cast<int>(kernel_items.size())))
    a.kernel = coupling::kernel_names[kernel].name;
  place(a, "kernel", true);
  ImGui::TextUnformatted("effects");
  // Two per row, in the order of the effect table; the second column starts past the widest
  // left-hand label (half the panel cut "volume_constraint" short).
  const ImGuiStyle& style = ImGui::GetStyle();
  float widest = 0.0f;
  int column = 0;
  for (const sim::EffectInfo& ef : sim::effect_table)
    if (column++ % 2 == 0) widest = std::max(widest, ImGui::CalcTextSize(ef.name).x);
  const float second = std::max(0.5f * w, style.WindowPadding.x + ImGui::GetFrameHeight() +
                                               2.0f * style.ItemInnerSpacing.x + widest + style.ItemSpacing.x);
  column = 0;
  for (const sim::EffectInfo& ef : sim::effect_table) {
    bool on = sim::has(sc.effects, ef.effect);
    if (column++ % 2) ImGui::SameLine(second);
    if (ImGui::Checkbox(ef.name, &on)) a.effects.push_back({ef.name, on});
    place(a, std::string("effect:") + ef.name);
  }
  int view = index_of(view_items, 2, v.view), colour = index_of(view::node_scalar_names, v.colour);
  if (ImGui::Combo("view", &view, view_items, 2)) a.view = view_items[view];
  place(a, "view", true);
  if (ImGui::Combo("colour map", &colour, colour_items.data(), static_cast<int>(colour_items.size())))
    a.colour = view::node_scalar_names[colour].name;
  place(a, "colour map", true);
  if (ImGui::Button(v.paused ? "Play" : "Pause")) a.toggle_pause = true;
  place(a, "play");
  ImGui::SameLine();
  if (v.interactive) {
    if (ImGui::Button("Step")) a.step = true;
    place(a, "step");
    ImGui::SameLine();
  }
  if (ImGui::Button("Reset")) a.reset = true;
  place(a, "reset");
  if (v.interactive) {
    // 0 on the slider means no limit: the solver runs as fast as it can.
    if (held_slider("speed (t*/s)", static_cast<float>(v.speed), e.speed, e.speed_active, 0.0f, 20.0f,
                    v.speed > 0 ? "%.2g" : "max", 0))
      a.speed = e.speed;
    place(a, "speed", true);
    if (v.recording) ImGui::PushStyleColor(ImGuiCol_Button, IM_COL32(220, 70, 60, 255));
    if (ImGui::Button(v.recording ? "Stop recording" : "Record")) a.toggle_record = true;
    if (v.recording) ImGui::PopStyleColor();
    place(a, "record");
  }
  ImGui::Separator();

  // Read-outs.
  ImGui::Text("t* = %.3f   steps = %ld", f.t_star, f.steps);
  if (v.deterministic)
    ImGui::Text("speed (cost model): %.0f steps/s", f.model_seconds_per_step > 0 ? 1.0 / f.model_seconds_per_step : 0.0);
  else {
    // Live: what this machine does now beside what the cost model predicts for it.
    const double steps_per_tstar = f.model_seconds_per_step > 0 ? f.model_seconds_per_tstar / f.model_seconds_per_step : 0;
    const double measured = f.measured_steps_per_second > 0 ? steps_per_tstar / f.measured_steps_per_second : NAN;
    ImGui::Text("speed: %.0f steps/s, %s per t* (model %s)", f.measured_steps_per_second, duration_text(measured).c_str(),
                duration_text(f.model_seconds_per_tstar).c_str());
  }
  const float plot_h = std::max(40.0f, 0.11f * H);
  char label[64];
  // The frame's share of the session's history, every stride-th point: at most plot_points.
  HistorySamples d{&f.history, true}, theta{&f.history, false};
  std::snprintf(label, sizeof label, "D_xy %.3f", f.history.empty() ? 0.0f : f.history.back().D);
  ImGui::PlotLines("##dxy", &HistorySamples::get, &d, d.count(), 0, label, FLT_MAX, FLT_MAX,
                   ImVec2(ImGui::GetContentRegionAvail().x, plot_h));
  std::snprintf(label, sizeof label, "theta %.1f deg", f.history.empty() ? 0.0f : f.history.back().theta_deg);
  ImGui::PlotLines("##theta", &HistorySamples::get, &theta, theta.count(), 0, label, FLT_MAX, FLT_MAX,
                   ImVec2(ImGui::GetContentRegionAvail().x, plot_h));
  ImGui::TextWrapped("regime: %s", sim::describe(f.regime).c_str());
  if (const std::string c = sim::describe_cycles(f.regime); !c.empty()) ImGui::TextWrapped("%s", c.c_str());
  ImGui::Text("volume %+.3f%%   area %+.3f%%", 100 * (f.volume_rel - 1), 100 * (f.area_rel - 1));
  // What the chosen resolution costs, from the measured cost model (sim/cost.hpp).
  const double left = std::max(0.0, f.t_end - f.t_star) * f.model_seconds_per_tstar;
  ImGui::Text("cost: %s per t*, %s to t* = %g", duration_text(f.model_seconds_per_tstar).c_str(), duration_text(left).c_str(),
              f.t_end);
  if (!v.message.empty()) ImGui::TextWrapped("%s", v.message.c_str());
  notice_text(f.notice);
  a.popup_open = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  end_panel_window();
  return a;
}

}  // namespace rbcx::ui
