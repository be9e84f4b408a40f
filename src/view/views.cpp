#include "view/views.hpp"

#include <tuple>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "view/section.hpp"
#include "view/streamlines.hpp"

namespace rbcx::view {

Flow parse_flow(const std::string& n) {
  if (const auto f = find_name(flow_names, n)) return *f;
  throw std::invalid_argument("unknown streamline mode '" + n + "': allowed are " + name_list(flow_names, false));
}

Axes profile_axes(const ViewOptions& o, Eigen::Vector2f min, Eigen::Vector2f max, float size);

namespace {

const Rgba ink{0.1f, 0.1f, 0.12f, 1}, grey{0.55f, 0.55f, 0.6f, 1}, membrane_red{0.82f, 0.25f, 0.22f, 1};
const Rgba flow_blue{0.2f, 0.4f, 0.75f, 0.8f}, marker_bright{1.0f, 0.82f, 0.1f, 1}, marker_dark{0.05f, 0.15f, 0.7f, 1}, marker_on_map{0.95f, 0.1f, 0.75f, 1};

std::string format(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

float text_size(int height) { return std::max(13.0f, static_cast<float>(height) / 36.0f); }

// The caption the seed's figures carry: G, t*, D_xy, theta.
Text2 caption(const Snapshot& s, Eigen::Vector2f at, float size) {
  char b[160];
  std::snprintf(b, sizeof b, "G = %.4g    t* = %.2f    D_xy = %.3f    theta = %.1f deg", s.G, s.t_star, s.D_xy,
                s.theta_deg);
  return {at, b, ink, size, Align::left};
}

// Area-weighted vertex normals, so the shading is smooth across the flat elements.
std::vector<Eigen::Vector3f> normals(const Eigen::Matrix3Xd& x, const std::vector<std::array<int, 3>>& tri) {
  std::vector<Eigen::Vector3d> n(static_cast<std::size_t>(x.cols()), Eigen::Vector3d::Zero());
  for (const auto& t : tri) {
    const Eigen::Vector3d c = (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0]));
    for (int k : t) n[static_cast<std::size_t>(k)] += c;
  }
  std::vector<Eigen::Vector3f> out(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) out[i] = n[i].normalized().cast<float>();
  return out;
}

struct Legend {
  double lo = 0, hi = 0;
  bool diverging = false;
};

Mesh3 membrane(const Snapshot& s, const ViewOptions& o, Legend& legend) {
  Mesh3 m;
  const int n = static_cast<int>(s.positions.cols());
  m.position.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) m.position[static_cast<std::size_t>(i)] = s.positions.col(i).cast<float>();
  m.normal = normals(s.positions, s.triangles);
  m.colour.assign(static_cast<std::size_t>(n), membrane_red);
  if (o.colour != NodeScalar::none) {
    const std::vector<double> v = node_scalar(s, o.colour);
    // Strains and heights change sign: a diverging map centred on zero; tension: sequential.
    legend.diverging = o.colour != NodeScalar::tension;
    const bool fixed = std::isfinite(o.colour_lo) && std::isfinite(o.colour_hi);
    const auto [lo, hi] = fixed ? std::pair<double, double>{o.colour_lo, o.colour_hi} : colour_range({&s}, o.colour);
    legend.lo = lo;
    legend.hi = hi;
    const double span = std::max(hi - lo, 1e-12);
    for (int i = 0; i < n; ++i) {
      const double t = std::clamp((v[static_cast<std::size_t>(i)] - lo) / span, 0.0, 1.0);
      m.colour[static_cast<std::size_t>(i)] = legend.diverging ? diverging(2 * t - 1) : viridis(t);
    }
  }
  for (const auto& t : s.triangles)
    for (int k : t) m.index.push_back(static_cast<unsigned>(k));
  m.wireframe = o.wireframe;
  m.closed = true;
  return m;
}

}  // namespace

std::pair<double, double> colour_range(const std::vector<const Snapshot*>& shots, NodeScalar what) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Snapshot* s : shots) {
    const std::vector<double> v = node_scalar(*s, what);
    for (double x : v)
      if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  }
  if (!(lo <= hi)) lo = hi = 0;
  if (what != NodeScalar::tension) {
    const double span = std::max({std::abs(lo), std::abs(hi), 1e-12});
    return {-span, span};
  }
  return {lo, std::max(hi, lo + 1e-12)};
}

namespace {

// A UV sphere for the marker.
Mesh3 sphere(const Eigen::Vector3f& c, float r, Rgba colour) {
  Mesh3 m;
  const int rings = 12, sectors = 24;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= sectors; ++j) {
      const float th = 3.14159265f * i / rings, ph = 2 * 3.14159265f * j / sectors;
      const Eigen::Vector3f nrm(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      m.position.push_back(c + r * nrm);
      m.normal.push_back(nrm);
      m.colour.push_back(colour);
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const unsigned a = static_cast<unsigned>(i * (sectors + 1) + j), b = a + sectors + 1;
      for (unsigned k : {a, b, a + 1, a + 1, b, b + 1}) m.index.push_back(k);
    }
  return m;
}

// Streamlines of the snapshot's slice inside |x|, |y| < half.
std::vector<Streamline> flow_lines(const Snapshot& s, const ViewOptions& o, double half_x, double half_y) {
  if (o.flow == Flow::off || s.flow.empty()) return {};
  // Crop the field to the window first: seeds and lines outside it would never be seen.
  PlaneField f;
  const int i0 = std::max(0, static_cast<int>(std::floor((-half_x - s.flow.x0) / s.flow.h)));
  const int i1 = std::min(s.flow.nx - 1, static_cast<int>(std::ceil((half_x - s.flow.x0) / s.flow.h)));
  const int j0 = std::max(0, static_cast<int>(std::floor((-half_y - s.flow.y0) / s.flow.h)));
  const int j1 = std::min(s.flow.ny - 1, static_cast<int>(std::ceil((half_y - s.flow.y0) / s.flow.h)));
  if (i1 <= i0 || j1 <= j0) return {};
  f.nx = i1 - i0 + 1;
  f.ny = j1 - j0 + 1;
  f.h = s.flow.h;
  f.x0 = s.flow.x0 + i0 * f.h;
  f.y0 = s.flow.y0 + j0 * f.h;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      for (int c = 0; c < 2; ++c)
        f.u.push_back(s.flow.u[2 * (static_cast<std::size_t>(i) + static_cast<std::size_t>(s.flow.nx) * j) + c]);
  StreamlineOptions so;
  so.separation = o.streamline_separation;
  so.step = 0.2 * o.streamline_separation;
  so.disturbance = o.flow == Flow::disturbance;
  return streamlines(f, so);
}

void colour_bar(Layer2& l, const Legend& g, NodeScalar what, Eigen::Vector2f at, float size, const std::string& scale = "") {
  const int steps = 32;
  const float w = 12 * size, h = 0.8f * size;
  for (int k = 0; k < steps; ++k) {
    const double t = (k + 0.5) / steps;
    const Rgba c = g.diverging ? diverging(2 * t - 1) : viridis(t);
    l.rects.push_back({at + Eigen::Vector2f(w * k / steps, 0), at + Eigen::Vector2f(w * (k + 1) / steps, h), c, true});
  }
  l.rects.push_back({at, at + Eigen::Vector2f(w, h), ink, false});
  l.texts.push_back({at + Eigen::Vector2f(0, h + 2), format("%.3g", g.lo), ink, 0.8f * size, Align::left});
  l.texts.push_back({at + Eigen::Vector2f(w, h + 2), format("%.3g", g.hi), ink, 0.8f * size, Align::right});
  const std::string title = scale.empty() ? std::string(legend(what)) : std::string(legend(what)) + " (scale " + scale + ")";
  l.texts.push_back({at + Eigen::Vector2f(0.5f * w, -1.1f * size), title, ink, 0.8f * size, Align::centre});
}

// An arrow along x in the plane z = 0, for the direction of the imposed shear.
void arrow(Lines3& l, Eigen::Vector3f from, float length) {
  const Eigen::Vector3f to = from + Eigen::Vector3f(length, 0, 0);
  const float head = 0.25f * std::abs(length), sgn = length > 0 ? 1.0f : -1.0f;
  for (const Eigen::Vector3f& p : {from, to, to, Eigen::Vector3f(to - Eigen::Vector3f(sgn * head, -0.5f * head, 0)), to,
                                   Eigen::Vector3f(to - Eigen::Vector3f(sgn * head, 0.5f * head, 0))})
    l.point.push_back(p);
}

Panel panel_3d(const Snapshot& s, const ViewOptions& o, Eigen::Vector2f min, Eigen::Vector2f max, float size) {
  Panel p;
  p.min = min;
  p.max = max;
  p.has_scene = true;
  const float aspect = (max.x() - min.x()) / (max.y() - min.y());
  // Narrow panels (montages) step back so the cell still fits across.
  Orbit orbit = o.orbit;
  if (aspect < 1.4f) orbit.distance *= 1.4f / aspect;
  p.scene.camera = orbit_camera(orbit, aspect);
  Legend legend;
  p.scene.meshes.push_back(membrane(s, o, legend));
  if (s.marker >= 0 && s.marker < s.positions.cols()) {
    p.scene.meshes.push_back(sphere(s.positions.col(s.marker).cast<float>(), 0.1f,
                                    o.colour == NodeScalar::none ? marker_bright : marker_on_map));
    p.scene.meshes.back().see_through = true;
  }
  // Streamlines in the shear plane around the cell.
  Lines3 flow{{}, flow_blue, 1.4f};
  for (const Streamline& l : flow_lines(s, o, 2.5, 2.0))
    for (std::size_t k = 0; k + 1 < l.point.size(); ++k)
      for (const Eigen::Vector2d& q : {l.point[k], l.point[k + 1]}) flow.point.push_back(Eigen::Vector3f(float(q.x()), float(q.y()), 0));
  if (!flow.point.empty()) p.scene.lines.push_back(std::move(flow));
  // The box (the walls are its top and bottom faces) and the shear direction near each wall.
  Lines3 box{{}, grey, 1.2f};
  const float h = static_cast<float>(0.5 * s.box);
  for (int a = 0; a < 3; ++a)
    for (int u : {-1, 1})
      for (int v : {-1, 1}) {
        Eigen::Vector3f p0, p1;
        p0[a] = -h;
        p1[a] = h;
        p0[(a + 1) % 3] = p1[(a + 1) % 3] = u * h;
        p0[(a + 2) % 3] = p1[(a + 2) % 3] = v * h;
        box.point.push_back(p0);
        box.point.push_back(p1);
      }
  p.scene.lines.push_back(std::move(box));
  Lines3 shear{{}, ink, 2.5f};
  arrow(shear, Eigen::Vector3f(-0.6f, 1.7f, 0), 1.2f);
  arrow(shear, Eigen::Vector3f(0.6f, -1.7f, 0), -1.2f);
  p.scene.lines.push_back(std::move(shear));
  if (o.caption) {
    // A light band behind the caption keeps it readable over streamlines.
    p.overlay.rects.push_back({min, Eigen::Vector2f(max.x(), min.y() + 2.0f * size), Rgba{1, 1, 1, 0.85f}, true});
    p.overlay.texts.push_back(caption(s, min + Eigen::Vector2f(0.6f * size, 0.5f * size), size));
  }
  if (o.colour != NodeScalar::none)
    colour_bar(p.overlay, legend, o.colour, Eigen::Vector2f(max.x() - 13 * size, max.y() - 2.6f * size), size,
               o.colour_scale);
  return p;
}

// Joins section segments that share end points into polylines.
std::vector<std::vector<Eigen::Vector2d>> chain(const std::vector<Segment>& segs) {
  auto key = [](const Eigen::Vector2d& p) {
    return std::pair<long, long>(std::lround(p.x() * 1e7), std::lround(p.y() * 1e7));
  };
  std::multimap<std::pair<long, long>, std::size_t> ends;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    ends.insert({key(segs[i].a), i});
    ends.insert({key(segs[i].b), i});
  }
  std::vector<bool> used(segs.size(), false);
  std::vector<std::vector<Eigen::Vector2d>> out;
  for (std::size_t s0 = 0; s0 < segs.size(); ++s0) {
    if (used[s0]) continue;
    used[s0] = true;
    std::vector<Eigen::Vector2d> line{segs[s0].a, segs[s0].b};
    for (bool grown = true; grown;) {
      grown = false;
      auto range = ends.equal_range(key(line.back()));
      for (auto it = range.first; it != range.second; ++it) {
        if (used[it->second]) continue;
        used[it->second] = true;
        const Segment& g = segs[it->second];
        line.push_back(key(g.a) == key(line.back()) ? g.b : g.a);
        grown = true;
        break;
      }
    }
    out.push_back(std::move(line));
  }
  return out;
}

void draw_axes(Layer2& l, const Axes& a, const std::string& xlabel, const std::string& ylabel, float size) {
  l.rects.push_back({a.min, a.max, ink, false});
  for (double t : nice_ticks(a.x0, a.x1, 6)) {
    const Eigen::Vector2f p = a.to_pixel(t, a.y0);
    l.lines.push_back({{p, p - Eigen::Vector2f(0, 0.4f * size)}, ink, 1.2f});
    l.texts.push_back({p + Eigen::Vector2f(0, 0.25f * size), format("%g", std::abs(t) < 1e-12 ? 0.0 : t), ink,
                       0.85f * size, Align::centre});
  }
  for (double t : nice_ticks(a.y0, a.y1, 5)) {
    const Eigen::Vector2f p = a.to_pixel(a.x0, t);
    l.lines.push_back({{p, p + Eigen::Vector2f(0.4f * size, 0)}, ink, 1.2f});
    l.texts.push_back({p - Eigen::Vector2f(0.3f * size, 0.45f * size), format("%g", std::abs(t) < 1e-12 ? 0.0 : t), ink,
                       0.85f * size, Align::right});
  }
  l.texts.push_back({Eigen::Vector2f(0.5f * (a.min.x() + a.max.x()), a.max.y() + 1.3f * size), xlabel, ink, size, Align::centre});
  l.texts.push_back({Eigen::Vector2f(a.min.x() - 0.3f * size, a.min.y() - 1.3f * size), ylabel, ink, size, Align::left});
}

Panel panel_profile(const Snapshot& s, const ViewOptions& o, Eigen::Vector2f min, Eigen::Vector2f max, float size,
                    const std::string& title = "") {
  Panel p;
  p.min = min;
  p.max = max;
  const Axes a = profile_axes(o, min, max, size);
  const double half_x = 0.5 * (a.x1 - a.x0);
  // Streamlines, cut where they leave the axes.
  for (const Streamline& l : flow_lines(s, o, half_x, o.half_window)) {
    Polyline2 pl{{}, flow_blue, 1.2f, false};
    for (const Eigen::Vector2d& q : l.point) {
      if (std::abs(q.x()) <= half_x && std::abs(q.y()) <= o.half_window) {
        pl.point.push_back(a.to_pixel(q.x(), q.y()));
        continue;
      }
      if (pl.point.size() >= 2) p.overlay.lines.push_back(pl);
      pl.point.clear();
    }
    pl.closed = l.closed && pl.point.size() == l.point.size();
    if (pl.point.size() >= 2) p.overlay.lines.push_back(std::move(pl));
  }
  const double zc = s.positions.row(2).mean();
  for (const auto& line : chain(section(s.positions, s.triangles, zc))) {
    Polyline2 pl{{}, membrane_red, std::max(2.0f, 0.15f * size), false};
    for (const Eigen::Vector2d& q : line) pl.point.push_back(a.to_pixel(q.x(), q.y()));
    pl.closed = line.size() > 2 && (line.front() - line.back()).norm() < 1e-9;
    if (pl.closed) pl.point.pop_back();
    p.overlay.lines.push_back(std::move(pl));
  }
  if (s.marker >= 0 && s.marker < s.positions.cols())
    p.overlay.discs.push_back({a.to_pixel(s.positions(0, s.marker), s.positions(1, s.marker)), std::max(4.0f, 0.35f * size), marker_dark});
  draw_axes(p.overlay, a, "x / R", "y / R", size);
  if (o.caption) p.overlay.texts.push_back(caption(s, min + Eigen::Vector2f(0.6f * size, 0.4f * size), 0.9f * size));
  if (!title.empty())
    p.overlay.texts.push_back({Eigen::Vector2f(0.5f * (a.min.x() + a.max.x()), a.min.y() - 1.3f * size), title, ink, size, Align::centre});
  return p;
}

}  // namespace

// Equal scales in x and y (a circle stays a circle): y spans [-w, w], x as much as the panel's
// shape allows (up to 1.6 times as wide), with room for the axes.
Axes profile_axes(const ViewOptions& o, Eigen::Vector2f min, Eigen::Vector2f max, float size) {
  const float margin = 3.2f * size;
  const float avail_w = max.x() - min.x() - 2 * margin, avail_h = max.y() - min.y() - 2 * margin - size;
  const float side_y = std::min(avail_h, avail_w);
  const float side_x = std::min(avail_w, 1.6f * side_y);
  const double half_x = o.half_window * side_x / side_y;
  const Eigen::Vector2f c = 0.5f * (min + max) + Eigen::Vector2f(0.3f * size, 0.5f * size);
  return {c - Eigen::Vector2f(0.5f * side_x, 0.5f * side_y), c + Eigen::Vector2f(0.5f * side_x, 0.5f * side_y),
          -half_x, half_x, -o.half_window, o.half_window};
}

Axes profile_axes(const ViewOptions& o) {
  return profile_axes(o, {0, 0}, Eigen::Vector2f(float(o.width), float(o.height)), text_size(o.height));
}

Eigen::Vector2f Axes::to_pixel(double x, double y) const {
  return {static_cast<float>(min.x() + (x - x0) / (x1 - x0) * (max.x() - min.x())),
          static_cast<float>(max.y() - (y - y0) / (y1 - y0) * (max.y() - min.y()))};
}

std::vector<double> nice_ticks(double a, double b, int target) {
  std::vector<double> t;
  if (!(b > a) || !std::isfinite(a) || !std::isfinite(b)) return t;
  target = std::max(target, 1);
  // The round step (1, 2 or 5 times a power of ten) whose tick count inside [a, b] comes
  // closest to target, at least three where one can, the larger step on a tie: the first
  // round step at least (b - a) / target could leave two ticks (a range just over ten times
  // it, at five times it).
  const double raw = (b - a) / target, p = std::pow(10.0, std::floor(std::log10(raw)));
  const auto miss = [&](double step) {
    const double n = std::floor(b / step + 1e-9) - std::ceil(a / step - 1e-9) + 1.0;
    return std::abs(n - target) + (n < 3 ? 1e3 : 0.0);
  };
  double step = 10.0 * p;
  for (double m : {5.0, 2.0, 1.0})
    if (miss(m * p) < miss(step)) step = m * p;
  for (double v = std::ceil(a / step - 1e-9) * step; v <= b + 1e-9 * step; v += step) t.push_back(v);
  return t;
}

Rgba series_colour(int k) {
  static const Rgba palette[] = {{0.12f, 0.47f, 0.71f, 1}, {0.84f, 0.15f, 0.16f, 1}, {0.17f, 0.63f, 0.17f, 1},
                                 {0.58f, 0.40f, 0.74f, 1}, {1.00f, 0.50f, 0.05f, 1}, {0.55f, 0.34f, 0.29f, 1}};
  return palette[k % 6];
}

Frame view_3d(const Snapshot& s, const ViewOptions& o) {
  Frame f;
  f.width = o.width;
  f.height = o.height;
  f.panels.push_back(panel_3d(s, o, {0, 0}, Eigen::Vector2f(float(o.width), float(o.height)), text_size(o.height)));
  return f;
}

Frame view_profile(const Snapshot& s, const ViewOptions& o) {
  Frame f;
  f.width = o.width;
  f.height = o.height;
  f.panels.push_back(panel_profile(s, o, {0, 0}, Eigen::Vector2f(float(o.width), float(o.height)), text_size(o.height)));
  return f;
}

Frame view_montage(const std::vector<Snapshot>& shots, const ViewOptions& o, bool three_d) {
  Frame f;
  f.width = o.width;
  f.height = o.height;
  // The grid that gives each (square) panel the most room.
  const int n = std::max(static_cast<int>(shots.size()), 1);
  int cols = 1;
  for (int c = 1; c <= n; ++c) {
    const int r = (n + c - 1) / c, rb = (n + cols - 1) / cols;
    if (std::min(float(o.width) / c, float(o.height) / r) > std::min(float(o.width) / cols, float(o.height) / rb)) cols = c;
  }
  const int rows = (n + cols - 1) / cols;
  const float w = float(o.width) / cols, h = float(o.height) / rows;
  const float size = std::min(text_size(o.height), 0.05f * std::min(w, h));
  // One colour scale for every panel, so that colours compare across t* (a scale per panel
  // showed round-off at t* = 0 as the full range).
  ViewOptions shared = o;
  if (o.colour != NodeScalar::none && !(std::isfinite(o.colour_lo) && std::isfinite(o.colour_hi))) {
    std::vector<const Snapshot*> all;
    for (const Snapshot& s : shots) all.push_back(&s);
    std::tie(shared.colour_lo, shared.colour_hi) = colour_range(all, o.colour);
    if (shared.colour_scale.empty()) shared.colour_scale = "shared by all panels";
  }
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2f min(w * (k % cols), h * (k / cols)), max = min + Eigen::Vector2f(w, h);
    ViewOptions ok = shared;
    ok.caption = false;
    const std::string title = format("t* = %.2f", shots[k].t_star);
    Panel p = three_d ? panel_3d(shots[k], ok, min, max, size) : panel_profile(shots[k], ok, min, max, size, title);
    if (three_d) {
      p.overlay.texts.push_back({min + Eigen::Vector2f(0.5f * w, 0.3f * size), title, ink, size, Align::centre});
      if (k % cols) p.overlay.lines.push_back({{min, Eigen::Vector2f(min.x(), max.y())}, grey, 1.0f, false});
    }
    f.panels.push_back(std::move(p));
  }
  return f;
}

namespace {
// The labelled series' legend, in the corner of the axes that the curves drawn so far (lines
// and discs from first_line, first_disc on) cross least, counted in points every half text
// size: top right unless data lie there, then top left, bottom right, bottom left. Its size is
// estimated from the labels' lengths (about half the text size per character).
void draw_legend(const Layer2& l, Layer2& out, const Axes& a, const std::vector<Series>& series, float size,
                 std::size_t first_line, std::size_t first_disc) {
  std::vector<const Series*> shown;
  std::size_t chars = 0;
  for (const Series& s : series)
    if (!s.label.empty()) shown.push_back(&s), chars = std::max(chars, s.label.size());
  if (shown.empty()) return;
  const float w = 3.2f * size + 0.47f * size * static_cast<float>(chars), h = 1.1f * size * shown.size() + 0.4f * size;
  const float mx = 0.5f * size, my = 0.4f * size;  // from the axes' edges
  const Eigen::Vector2f corners[4] = {{a.max.x() - mx - w, a.min.y() + my},
                                      {a.min.x() + mx, a.min.y() + my},
                                      {a.max.x() - mx - w, a.max.y() - my - h},
                                      {a.min.x() + mx, a.max.y() - my - h}};
  int best = 0;
  std::size_t best_count = std::numeric_limits<std::size_t>::max();
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2f lo = corners[c], hi = lo + Eigen::Vector2f(w, h);
    auto inside = [&](const Eigen::Vector2f& q) { return q.x() >= lo.x() && q.x() <= hi.x() && q.y() >= lo.y() && q.y() <= hi.y(); };
    // Along each segment every half text size: a jump of theta from -90 to 90 deg is one
    // segment across the whole panel.
    std::size_t count = 0;
    for (std::size_t i = first_line; i < l.lines.size(); ++i) {
      const std::vector<Eigen::Vector2f>& pts = l.lines[i].point;
      for (std::size_t j = 0; j < pts.size(); ++j) {
        count += inside(pts[j]);
        if (j == 0) continue;
        const int n = static_cast<int>((pts[j] - pts[j - 1]).norm() / (0.5f * size));
        for (int m = 1; m < n; ++m) count += inside(pts[j - 1] + (pts[j] - pts[j - 1]) * (float(m) / float(n)));
      }
    }
    for (std::size_t i = first_disc; i < l.discs.size(); ++i) count += inside(l.discs[i].centre);
    if (count < best_count) best = c, best_count = count;
  }
  // On a white box that veils what it covers (out is drawn after the curves), each entry a
  // stroke of the series' colour at the right and its label right-aligned before it.
  out.rects.push_back({corners[best] - Eigen::Vector2f(0, 0.2f * size), corners[best] + Eigen::Vector2f(w, h - 0.2f * size),
                       Rgba{1, 1, 1, 0.8f}, true});
  Eigen::Vector2f at(corners[best].x() + w, corners[best].y());
  for (const Series* s : shown) {
    out.lines.push_back({{at - Eigen::Vector2f(2.2f * size, -0.5f * size), at - Eigen::Vector2f(0.4f * size, -0.5f * size)},
                         s->colour, 2.2f, false});
    out.texts.push_back({at - Eigen::Vector2f(2.7f * size, 0), s->label, ink, 0.85f * size, Align::right});
    at.y() += 1.1f * size;
  }
}
}  // namespace

Frame view_plot(const std::vector<Series>& d, const std::vector<Series>& th, const PlotOptions& o, std::vector<Axes>* out) {
  Frame f;
  f.width = o.width;
  f.height = o.height;
  Panel p;
  p.max = Eigen::Vector2f(float(o.width), float(o.height));
  const float size = text_size(o.height);
  const std::vector<Series>* sets[2] = {&d, &th};
  const char* ylabels[2] = {"D_xy", "theta (deg)"};
  // The legends: a second layer over the same rectangle, drawn after the curves.
  Panel legends;
  legends.max = p.max;
  // Shared t* range over every series.
  double x0 = o.x_min, x1 = o.x_max;
  if (std::isnan(x0) || std::isnan(x1)) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto* set : sets)
      for (const Series& s : *set)
        for (double x : s.x) lo = std::min(lo, x), hi = std::max(hi, x);
    if (std::isnan(x0)) x0 = std::isfinite(lo) ? lo : 0.0;
    if (std::isnan(x1)) x1 = std::isfinite(hi) && hi > x0 ? hi : x0 + 1.0;
  }
  const float left = 5.0f * size, right = o.width - 1.5f * size;
  const float top = (o.title.empty() ? 1.8f : 3.0f) * size, gap = 3.2f * size, bottom = o.height - 2.8f * size;
  const float panel_h = 0.5f * (bottom - top - gap);
  if (!o.title.empty()) p.overlay.texts.push_back({Eigen::Vector2f(0.5f * o.width, 0.5f * size), o.title, ink, 1.1f * size, Align::centre});
  for (int k = 0; k < 2; ++k) {
    double y0 = o.y_min[k], y1 = o.y_max[k];
    if (std::isnan(y0) || std::isnan(y1)) {
      double lo = INFINITY, hi = -INFINITY;
      for (const Series& s : *sets[k])
        for (std::size_t i = 0; i < s.y.size(); ++i)
          if (i < s.x.size() && s.x[i] >= x0 && s.x[i] <= x1 && std::isfinite(s.y[i])) lo = std::min(lo, s.y[i]), hi = std::max(hi, s.y[i]);
      if (!std::isfinite(lo)) lo = 0, hi = 1;
      const double pad = 0.06 * std::max(hi - lo, 1e-3 * std::max(std::abs(hi), 1.0));
      if (std::isnan(y0)) y0 = lo - pad;
      if (std::isnan(y1)) y1 = hi + pad;
    }
    const float ty = top + k * (panel_h + gap);
    Axes a{Eigen::Vector2f(left, ty), Eigen::Vector2f(right, ty + panel_h), x0, x1, y0, y1};
    if (out) out->push_back(a);
    draw_axes(p.overlay, a, k == 1 ? "t* = gammadot t" : "", ylabels[k], size);
    const std::size_t first_line = p.overlay.lines.size(), first_disc = p.overlay.discs.size();
    for (const Series& s : *sets[k]) {
      // Clip to the axes by splitting the curve where it leaves them.
      Polyline2 pl{{}, s.colour, s.reference ? 1.6f : 2.2f, false};
      auto flush = [&] {
        if (pl.point.size() >= 2) p.overlay.lines.push_back(pl);
        pl.point.clear();
      };
      // A curve that crosses the window's left or right edge (a t* window shorter than the run)
      // starts or ends on it, at the value interpolated there, not at the last sample inside.
      auto at_edge = [&](std::size_t i, double xe) {
        const double w = (xe - s.x[i - 1]) / (s.x[i] - s.x[i - 1]), y = s.y[i - 1] + w * (s.y[i] - s.y[i - 1]);
        if (std::isfinite(y) && y >= y0 && y <= y1) pl.point.push_back(a.to_pixel(xe, y));
      };
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
        const bool in = s.x[i] >= x0 && s.x[i] <= x1 && s.y[i] >= y0 && s.y[i] <= y1 && std::isfinite(s.y[i]);
        if (!in) {
          if (!pl.point.empty() && s.x[i] > x1 && s.x[i - 1] <= x1) at_edge(i, x1);
          flush();
          continue;
        }
        if (pl.point.empty() && i > 0 && s.x[i - 1] < x0 && s.x[i] > x0) at_edge(i, x0);
        pl.point.push_back(a.to_pixel(s.x[i], s.y[i]));
      }
      flush();
      if (s.reference)
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
          if (s.x[i] >= x0 && s.x[i] <= x1 && s.y[i] >= y0 && s.y[i] <= y1)
            p.overlay.discs.push_back({a.to_pixel(s.x[i], s.y[i]), 0.18f * size, s.colour});
    }
    draw_legend(p.overlay, legends.overlay, a, *sets[k], size, first_line, first_disc);
  }
  f.panels.push_back(std::move(p));
  f.panels.push_back(std::move(legends));
  return f;
}

std::vector<std::string> overlay_labels(const std::vector<std::vector<Trait>>& runs) {
  std::vector<std::string> out(runs.size());
  if (runs.empty()) return out;
  const std::vector<Trait>& first = runs.front();
  for (std::size_t t = 0; t < first.size(); ++t) {
    bool differs = false;
    for (const std::vector<Trait>& r : runs) differs = differs || t >= r.size() || r[t].second != first[t].second;
    if (t > 0 && !differs) continue;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      if (t >= runs[k].size()) continue;
      const Trait& tr = runs[k][t];
      if (!out[k].empty()) out[k] += ", ";
      out[k] += tr.first.empty() ? tr.second : tr.first + " " + tr.second;
    }
  }
  return out;
}

}  // namespace rbcx::view
