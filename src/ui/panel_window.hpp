#pragma once
// What the live panel and the results viewer's panel share: the window down the right of the
// frame (font, place, size), where each widget went, and the notice in the warning colour.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "view/frame.hpp"
#include "view/snapshot.hpp"
#include "view/views.hpp"

namespace rbcx::ui {

using WidgetRects = std::vector<std::pair<std::string, std::array<float, 4>>>;

// Opens the panel window `title` at the right of a W x H frame, width_fraction of it wide (at
// least 260 px); returns its rectangle (x0, y0, x1, y1). Close with end_panel_window().
std::array<float, 4> begin_panel_window(const char* title, float width_fraction, int W, int H);
void end_panel_window();
// The width that window takes at the frame's right, its margins included: a view beside the panel
// gets the rest of the frame.
float panel_column_width(float width_fraction, int W);
// The view `view` ("profile", else the 3-D view) of s in a W x H frame, drawn in the frame's
// view_width leftmost columns (beside the panel: W - panel_column_width). o's size is set here.
view::Frame view_in_frame(const view::Snapshot& s, view::ViewOptions o, const std::string& view, int view_width, int W,
                          int H);
// Records where the last widget went under `label`: for a slider or combo its frame (where a
// click lands on the value), without the label beside it.
void place(WidgetRects& rects, std::string label, bool frame_only = false);
// Text in the warning colour, wrapped (nothing when empty).
void notice_text(const std::string& text);

}  // namespace rbcx::ui
