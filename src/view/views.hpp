#pragma once
// The views: a snapshot (or several, or time series) in, a Frame of draw lists out. No GL.
//   3d       the shaded membrane with marker, shear-plane streamlines, box and shear arrows
//   profile  the cross-section with z = 0 as a curve, with the marker (seed Figs. 11 and 14)
//   montage  profiles or 3-D views at several t* side by side (seed Figs. 12 and 16)
//   plot     D_xy(t*) and theta(t*), several runs and reference curves overlaid (Figs. 6-15)
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "view/camera.hpp"
#include "view/colour.hpp"
#include "view/frame.hpp"
#include "view/snapshot.hpp"

#include "common/names.hpp"

namespace rbcx::view {

enum class Flow { off, lab, disturbance };
inline constexpr Name<Flow> flow_names[] = {
    {Flow::off, "off", "off", "no streamlines"},
    {Flow::lab, "lab", "lab", "streamlines of the flow in the lab frame"},
    {Flow::disturbance, "disturbance", "disturbance", "streamlines of u minus the imposed shear"},
};
Flow parse_flow(const std::string& name);  // throws std::invalid_argument naming the allowed

struct ViewOptions {
  int width = 1280, height = 720;
  Orbit orbit;
  NodeScalar colour = NodeScalar::none;
  // A fixed colour scale (both finite): several panels, or the frames of a live view, then
  // share one scale, and the colour bar says which (`colour_scale`, e.g. "over the run").
  double colour_lo = NAN, colour_hi = NAN;
  std::string colour_scale;
  bool wireframe = false;
  Flow flow = Flow::lab;
  double streamline_separation = 0.25;  // in R
  bool caption = true;
  double half_window = 2.2;             // profile view: shows [-w, w] in x/R (y follows the aspect)
};

// The range of a colour map's quantity over snapshots (for a shared scale), as the colour bar
// would show it: symmetric about 0 for the signed quantities.
std::pair<double, double> colour_range(const std::vector<const Snapshot*>& s, NodeScalar what);

Frame view_3d(const Snapshot& s, const ViewOptions& o);
Frame view_profile(const Snapshot& s, const ViewOptions& o);
// Panels side by side (up to four per row), each a profile or 3-D view.
Frame view_montage(const std::vector<Snapshot>& s, const ViewOptions& o, bool three_d);

struct Series {
  std::string label;
  std::vector<double> x, y;
  Rgba colour;
  bool reference = false;  // drawn dashed, as published data
};
struct PlotOptions {
  int width = 1280, height = 720;
  std::string title;
  // Axis ranges; NaN means "fit the data".
  double x_min = NAN, x_max = NAN, y_min[2] = {NAN, NAN}, y_max[2] = {NAN, NAN};
};
// Where a plot put its axes: the inner rectangle (pixels) and the data range it spans.
struct Axes {
  Eigen::Vector2f min, max;
  double x0, x1, y0, y1;
  Eigen::Vector2f to_pixel(double x, double y) const;
};
// The axes of the single-panel profile view (for tests and for tools that mark points on it).
Axes profile_axes(const ViewOptions& o);

// Two stacked panels: D_xy (top) and theta in degrees (bottom), against t*. `axes` (if given)
// receives the two panels' axes.
Frame view_plot(const std::vector<Series>& d_xy, const std::vector<Series>& theta, const PlotOptions& o,
                std::vector<Axes>* axes = nullptr);

// Tick positions for [a, b]: 1, 2 or 5 times a power of ten, about `target` of them.
std::vector<double> nice_ticks(double a, double b, int target);
// The colour of run k in overlays (a qualitative palette).
Rgba series_colour(int k);

// Legend labels of overlaid runs. Each run lists its traits as (name, value text), in the same
// order for every run; a label names the first trait always (the run's G) and every other trait
// whose value is not the same in all runs, so two runs at one G but different meshes read apart
// ("G = 0.0025, level 3" beside "G = 0.0025, level 4") and traits shared by all are left out.
using Trait = std::pair<std::string, std::string>;
std::vector<std::string> overlay_labels(const std::vector<std::vector<Trait>>& runs);

}  // namespace rbcx::view
