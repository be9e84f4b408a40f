// The view layer without GL: sections, colour fields, ticks, plot layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "membrane/shapes.hpp"
#include "view/colour.hpp"
#include "view/section.hpp"
#include "view/views.hpp"

using namespace rbcx;
using namespace rbcx::view;

namespace {
Snapshot sphere_snapshot(int level) {
  membrane::CellSpec c;
  c.shape = membrane::Shape::sphere;
  c.level = level;
  c.radius = 1.0;
  const membrane::Cell cell = membrane::make_cell(c);
  Snapshot s;
  s.positions = cell.mesh.nodes;
  s.reference = cell.mesh.nodes;
  s.triangles = cell.mesh.triangles;
  s.marker = cell.marker;
  return s;
}
}  // namespace

// The section of a sphere through its centre lies on the unit circle and goes all the way round.
TEST(Section, OfASphereIsItsGreatCircle) {
  const Snapshot s = sphere_snapshot(3);
  const std::vector<Segment> seg = section(s.positions, s.triangles, 0.013);
  ASSERT_GT(seg.size(), 20u);
  double length = 0;
  for (const Segment& g : seg) {
    EXPECT_NEAR(g.a.norm(), std::sqrt(1 - 0.013 * 0.013), 0.01);
    length += (g.b - g.a).norm();
  }
  EXPECT_NEAR(length, 2 * M_PI, 0.05);
}

// Strain fields: zero on the reference, and the right numbers for a uniform stretch.
TEST(NodeScalar, AreaStrainAndTensionOfAUniformStretch) {
  Snapshot s = sphere_snapshot(2);
  s.C = 10;
  // An isotropic state is a double root of the stretch equation: rounding splits it by
  // sqrt(machine epsilon), hence 1e-7 for the tension.
  for (double v : node_scalar(s, NodeScalar::area)) EXPECT_NEAR(v, 0.0, 1e-12);
  for (double v : node_scalar(s, NodeScalar::tension)) EXPECT_NEAR(v, 0.0, 1e-7);
  // Isotropic stretch by l: A/A0 = l^2; Skalak T1 = 1/3 (l^2 - 1 + C (l^4 - 1) l^2) in units of Es.
  const double l = 1.05;
  s.positions *= l;
  for (double v : node_scalar(s, NodeScalar::area)) EXPECT_NEAR(v, l * l - 1, 1e-9);
  const double T = (l * l - 1 + s.C * (std::pow(l, 4) - 1) * l * l) / 3;
  for (double v : node_scalar(s, NodeScalar::tension)) EXPECT_NEAR(v, T, 1e-7);
  EXPECT_THROW(parse_node_scalar("pressure"), std::invalid_argument);
}

TEST(Plot, NiceTicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const std::vector<double> t = nice_ticks(0.013, 0.087, 4);
  ASSERT_FALSE(t.empty());
  EXPECT_NEAR(t.front(), 0.02, 1e-12);
  EXPECT_NEAR(t[1] - t[0], 0.02, 1e-12);
  EXPECT_TRUE(nice_ticks(1, 1, 5).empty());
  // Just over ten times a power of ten, at five ticks asked: 2, 4, .. 10, not the two of a
  // step of 5.
  EXPECT_EQ(nice_ticks(0.3, 10.35, 5), (std::vector<double>{2, 4, 6, 8, 10}));
  // Over ranges of every size and place, the count stays near what was asked.
  for (int target : {4, 5, 6})
    for (double a = -95; a < 100; a += 7.3)
      for (double w = 0.011; w < 400; w *= 1.37) {
        const std::size_t n = nice_ticks(a, a + w, target).size();
        EXPECT_GE(n, 3u) << a << " " << a + w << " target " << target;
        EXPECT_LE(n, static_cast<std::size_t>(2 * target)) << a << " " << a + w << " target " << target;
      }
}

namespace {
// A straight series y = 0.1 (t + 1) over t = 0..3, plotted over the t* window [x_min, x_max]
// with y from 0 to 0.5; the axes it used go to *axes.
Frame plot_ramp(double x_min, double x_max, std::vector<Axes>* axes) {
  const Series s{"run", {0, 1, 2, 3}, {0.1, 0.2, 0.3, 0.4}, series_colour(0), false};
  PlotOptions o;
  o.x_min = x_min;
  o.x_max = x_max;
  o.y_min[0] = 0;
  o.y_max[0] = 0.5;
  return view_plot({s}, {}, o, axes);
}

// The curve of a plot of one series: the overlay's line with the most points (axes and ticks
// have two).
const Polyline2* the_curve(const Frame& f) {
  const Polyline2* curve = nullptr;
  for (const Polyline2& l : f.panels[0].overlay.lines)
    if (l.point.size() > 2 && (!curve || l.point.size() > curve->point.size())) curve = &l;
  return curve;
}
}  // namespace

// Every vertex of a known series is drawn where the axes say it is.
TEST(Plot, SeriesPointsMapThroughTheAxes) {
  std::vector<Axes> axes;
  const Frame f = plot_ramp(0, 3, &axes);
  ASSERT_EQ(axes.size(), 2u);
  const Polyline2* curve = the_curve(f);
  ASSERT_NE(curve, nullptr);
  ASSERT_EQ(curve->point.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2f expect(axes[0].min.x() + (axes[0].max.x() - axes[0].min.x()) * k / 3.0f,
                                 axes[0].max.y() - (axes[0].max.y() - axes[0].min.y()) * (0.1f * (k + 1)) / 0.5f);
    EXPECT_LT((curve->point[static_cast<std::size_t>(k)] - expect).norm(), 1e-3);
  }
}

// A t* window shorter than the series: the curve runs to the window's edges, with the values
// interpolated there (not to the last sample inside, short of the edge).
TEST(Plot, ACurveCrossingTheWindowEndsOnItsEdges) {
  std::vector<Axes> axes;
  const Frame f = plot_ramp(0.5, 2.5, &axes);
  const Polyline2* curve = the_curve(f);
  ASSERT_NE(curve, nullptr);
  ASSERT_EQ(curve->point.size(), 4u);  // 0.5 (edge), 1, 2, 2.5 (edge)
  EXPECT_LT((curve->point.front() - axes[0].to_pixel(0.5, 0.15)).norm(), 1e-3);
  EXPECT_LT((curve->point.back() - axes[0].to_pixel(2.5, 0.35)).norm(), 1e-3);
}

// A montage shares one colour scale: the unstretched panel (tension only round-off) shows the
// same range as the stretched one, and the bar says the scale is shared (issue 17's finding).
TEST(Montage, PanelsShareOneColourScale) {
  Snapshot rest = sphere_snapshot(2), stretched = rest;
  rest.C = stretched.C = 10;
  stretched.positions *= 1.05;
  stretched.t_star = 1;
  ViewOptions o;
  o.colour = NodeScalar::tension;
  const Frame f = view_montage({rest, stretched}, o, true);
  ASSERT_EQ(f.panels.size(), 2u);
  auto bar_texts = [](const Panel& p) {
    std::vector<std::string> t;
    for (const Text2& x : p.overlay.texts) t.push_back(x.text);
    return t;
  };
  const auto a = bar_texts(f.panels[0]), b = bar_texts(f.panels[1]);
  const auto range = colour_range({&rest, &stretched}, NodeScalar::tension);
  EXPECT_GT(range.second, 0.1);
  bool shared_title = false, hi_shown = false;
  char hi[32];
  std::snprintf(hi, sizeof hi, "%.3g", range.second);
  for (const std::string& t : a) {
    shared_title = shared_title || t.find("shared by all panels") != std::string::npos;
    hi_shown = hi_shown || t == hi;
  }
  EXPECT_TRUE(shared_title);
  EXPECT_TRUE(hi_shown) << "the t* = 0 panel shows the stretched panel's maximum " << hi;
  // Both panels' bars carry the same texts except the panel title.
  EXPECT_EQ(std::count(a.begin(), a.end(), std::string(hi)), std::count(b.begin(), b.end(), std::string(hi)));
  // A fixed scale is kept as given.
  o.colour_lo = 0, o.colour_hi = 2;
  const Frame g = view_montage({rest, stretched}, o, true);
  bool two = false;
  for (const Text2& x : g.panels[0].overlay.texts) two = two || x.text == "2";
  EXPECT_TRUE(two);
}

// Overlaid runs' legend: G always, and whatever else tells them apart; what all share is left out.
TEST(OverlayLabels, NameGAndOnlyTheTraitsThatDiffer) {
  const std::vector<Trait> l3 = {{"G =", "0.0025"}, {"level", "3"}, {"", "4-point"}, {"theta0 =", "45"}};
  const std::vector<Trait> l4 = {{"G =", "0.0025"}, {"level", "4"}, {"", "4-point"}, {"theta0 =", "45"}};
  const std::vector<Trait> g = {{"G =", "0.005"}, {"level", "4"}, {"", "2-point"}, {"theta0 =", "45"}};
  EXPECT_EQ(overlay_labels({l3, l4}), (std::vector<std::string>{"G = 0.0025, level 3", "G = 0.0025, level 4"}));
  EXPECT_EQ(overlay_labels({l4, g}), (std::vector<std::string>{"G = 0.0025, 4-point", "G = 0.005, 2-point"}));
  EXPECT_EQ(overlay_labels({l3, l4, g}),
            (std::vector<std::string>{"G = 0.0025, level 3, 4-point", "G = 0.0025, level 4, 4-point",
                                      "G = 0.005, level 4, 2-point"}));
  // Identical runs still read as their G; one run gets its G too (the caller may drop it).
  EXPECT_EQ(overlay_labels({l3, l3}), (std::vector<std::string>{"G = 0.0025", "G = 0.0025"}));
  EXPECT_EQ(overlay_labels({g}), (std::vector<std::string>{"G = 0.005"}));
  EXPECT_TRUE(overlay_labels({}).empty());
  // A run that lacks a trait the others have (an older results file) differs in it.
  const std::vector<Trait> old = {{"G =", "0.0025"}, {"level", "3"}};
  EXPECT_EQ(overlay_labels({l3, old}), (std::vector<std::string>{"G = 0.0025, 4-point, theta0 = 45", "G = 0.0025"}));
}

// The legend goes to the corner the curves leave free: top right for a falling curve, another
// corner for a rising one, which runs through the top right.
TEST(Plot, TheLegendAvoidsTheCurves) {
  auto legend_of = [](bool rising) {
    Series s{"a run", {}, {}, series_colour(0), false};
    for (int i = 0; i <= 100; ++i) {
      s.x.push_back(0.1 * i);
      s.y.push_back(rising ? 0.01 * i : 1.0 - 0.01 * i);
    }
    std::vector<Axes> axes;
    const Frame f = view_plot({s}, {s}, PlotOptions{}, &axes);
    for (const Panel& p : f.panels)
      for (const Text2& t : p.overlay.texts)
        if (t.text == "a run") return std::pair{t.at, axes[0]};
    ADD_FAILURE() << "no legend entry";
    return std::pair{Eigen::Vector2f(0, 0), axes[0]};
  };
  const auto [fall, a] = legend_of(false);
  const float mid_x = 0.5f * (a.min.x() + a.max.x()), mid_y = 0.5f * (a.min.y() + a.max.y());
  EXPECT_GT(fall.x(), mid_x);  // top right, as every legend was before
  EXPECT_LT(fall.y(), mid_y);
  const auto [rise, b] = legend_of(true);
  EXPECT_LT(rise.x(), mid_x);  // the next free corner in order: top left
  EXPECT_LT(rise.y(), mid_y);
  // The legend is a layer of its own after the curves', on a filled box round its entries.
  Series s{"a run", {0, 1}, {0, 1}, series_colour(0), false};
  const Frame f = view_plot({s}, {}, PlotOptions{});
  ASSERT_EQ(f.panels.size(), 2u);
  const Layer2& top = f.panels[1].overlay;
  ASSERT_EQ(top.texts.size(), 1u);
  ASSERT_EQ(top.rects.size(), 1u);
  EXPECT_TRUE(top.rects[0].filled);
  const Eigen::Vector2f at = top.texts[0].at;
  EXPECT_TRUE(at.x() > top.rects[0].min.x() && at.x() < top.rects[0].max.x() && at.y() > top.rects[0].min.y() &&
              at.y() < top.rects[0].max.y());
}
