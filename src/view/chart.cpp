#include "view/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rbcx::view {

namespace {
const Rgba ink{0.1f, 0.1f, 0.12f, 1}, grid{0.88f, 0.88f, 0.9f, 1}, front{0.84f, 0.15f, 0.16f, 1},
    other{0.12f, 0.47f, 0.71f, 1}, white{1, 1, 1, 1};

// A tick label: plain for 1e-3 .. 1e4, powers of ten beyond.
std::string tick_label(double v) {
  char b[32];
  if (v >= 1e-3 && v < 1e4)
    std::snprintf(b, sizeof b, "%g", v);
  else
    std::snprintf(b, sizeof b, "1e%d", static_cast<int>(std::lround(std::log10(v))));
  return b;
}

// The range in log10 that holds [lo, hi] with a margin, at least one decade wide.
void log_range(double lo, double hi, double& a, double& b) {
  a = std::log10(lo), b = std::log10(hi);
  if (b - a < 1.0) {
    const double m = 0.5 * (a + b);
    a = m - 0.5, b = m + 0.5;
  }
  const double pad = 0.08 * (b - a);
  a -= pad, b += pad;
}
}  // namespace

std::vector<double> log_ticks(double a, double b) {
  std::vector<double> t;
  if (!(b > a) || !std::isfinite(a) || !std::isfinite(b)) return t;
  const bool fine = b - a < 2.5;
  for (int e = static_cast<int>(std::floor(a)); e <= static_cast<int>(std::ceil(b)); ++e)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = std::log10(m) + e;
      if (v >= a - 1e-9 && v <= b + 1e-9) t.push_back(v);
    }
  return t;
}

Frame view_loglog_chart(const std::vector<ChartPoint>& pts, const ChartOptions& o, Axes* axes_out) {
  Frame f;
  f.width = o.width;
  f.height = o.height;
  Panel p;
  p.max = Eigen::Vector2f(float(o.width), float(o.height));
  const float size = std::max(13.0f, static_cast<float>(o.height) / 36.0f);
  Layer2& l = p.overlay;

  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  for (const ChartPoint& c : pts)
    if (c.x > 0 && c.y > 0 && std::isfinite(c.x) && std::isfinite(c.y))
      xlo = std::min(xlo, c.x), xhi = std::max(xhi, c.x), ylo = std::min(ylo, c.y), yhi = std::max(yhi, c.y);
  if (o.x_line > 0) xlo = std::min(xlo, o.x_line), xhi = std::max(xhi, o.x_line);
  if (!std::isfinite(xlo)) xlo = 1, xhi = 10;
  if (!std::isfinite(ylo)) ylo = 1e-3, yhi = 1;
  double x0, x1, y0, y1;
  log_range(xlo, xhi, x0, x1);
  log_range(ylo, yhi, y0, y1);

  const float left = 5.5f * size, right = o.width - 2.0f * size, top = (o.title.empty() ? 2.0f : 3.2f) * size,
              bottom = o.height - 3.0f * size;
  const Axes a{Eigen::Vector2f(left, top), Eigen::Vector2f(right, bottom), x0, x1, y0, y1};
  if (axes_out) *axes_out = a;
  if (!o.title.empty()) l.texts.push_back({Eigen::Vector2f(0.5f * o.width, 0.5f * size), o.title, ink, 1.1f * size, Align::centre});

  // Grid and ticks at the decades (2 and 5 between on short spans).
  for (double t : log_ticks(x0, x1)) {
    const Eigen::Vector2f q = a.to_pixel(t, y0);
    l.lines.push_back({{q, Eigen::Vector2f(q.x(), a.min.y())}, grid, 1.0f});
    l.texts.push_back({q + Eigen::Vector2f(0, 0.25f * size), tick_label(std::pow(10.0, t)), ink, 0.85f * size, Align::centre});
  }
  for (double t : log_ticks(y0, y1)) {
    const Eigen::Vector2f q = a.to_pixel(x0, t);
    l.lines.push_back({{q, Eigen::Vector2f(a.max.x(), q.y())}, grid, 1.0f});
    l.texts.push_back({q - Eigen::Vector2f(0.3f * size, 0.45f * size), tick_label(std::pow(10.0, t)), ink, 0.85f * size, Align::right});
  }
  l.rects.push_back({a.min, a.max, ink, false});
  l.texts.push_back({Eigen::Vector2f(0.5f * (left + right), bottom + 1.4f * size), o.xlabel, ink, size, Align::centre});
  l.texts.push_back({Eigen::Vector2f(left - 0.3f * size, top - 1.4f * size), o.ylabel, ink, size, Align::left});

  // The reference run's cost: a dashed vertical line.
  if (o.x_line > 0) {
    const double lx = std::log10(o.x_line);
    const int dashes = 40;
    for (int k = 0; k < dashes; k += 2) {
      const double ya = y0 + (y1 - y0) * k / dashes, yb = y0 + (y1 - y0) * (k + 1) / dashes;
      l.lines.push_back({{a.to_pixel(lx, ya), a.to_pixel(lx, yb)}, ink, 1.2f});
    }
    l.texts.push_back({a.to_pixel(lx, y1) + Eigen::Vector2f(-0.3f * size, 0.3f * size), o.x_line_label, ink, 0.8f * size, Align::right});
  }

  // The front, joined cheapest first; then every point, labelled.
  std::vector<const ChartPoint*> on;
  for (const ChartPoint& c : pts)
    if (c.on_front && c.x > 0 && c.y > 0) on.push_back(&c);
  std::sort(on.begin(), on.end(), [](const ChartPoint* u, const ChartPoint* v) { return u->x < v->x; });
  if (on.size() >= 2) {
    Polyline2 line{{}, front, 2.0f, false};
    for (const ChartPoint* c : on) line.point.push_back(a.to_pixel(std::log10(c->x), std::log10(c->y)));
    l.lines.push_back(line);
  }
  for (const ChartPoint& c : pts) {
    if (!(c.x > 0 && c.y > 0)) continue;
    const Eigen::Vector2f q = a.to_pixel(std::log10(c.x), std::log10(c.y));
    l.discs.push_back({q, 0.38f * size, c.on_front ? front : other});
    if (!c.on_front) l.discs.push_back({q, 0.22f * size, white});
    // Labels to the right of their point, or to the left where they would leave the axes (a
    // character is about 0.55 of the font size wide).
    const float text_w = 0.55f * 0.75f * size * static_cast<float>(c.label.size());
    if (q.x() + 0.55f * size + text_w < a.max.x())
      l.texts.push_back({q + Eigen::Vector2f(0.55f * size, -0.5f * size), c.label, ink, 0.75f * size, Align::left});
    else
      l.texts.push_back({q + Eigen::Vector2f(-0.55f * size, -0.5f * size), c.label, ink, 0.75f * size, Align::right});
  }
  // Legend, bottom left (cheap and accurate is the corner no run reaches).
  const Eigen::Vector2f at(a.min.x() + 0.8f * size, a.max.y() - 2.6f * size);
  l.discs.push_back({at + Eigen::Vector2f(0, 0.45f * size), 0.38f * size, front});
  l.texts.push_back({at + Eigen::Vector2f(0.8f * size, 0), "Pareto front", ink, 0.8f * size, Align::left});
  l.discs.push_back({at + Eigen::Vector2f(0, 1.55f * size), 0.38f * size, other});
  l.discs.push_back({at + Eigen::Vector2f(0, 1.55f * size), 0.22f * size, white});
  l.texts.push_back({at + Eigen::Vector2f(0.8f * size, 1.1f * size), "dominated", ink, 0.8f * size, Align::left});
  f.panels.push_back(std::move(p));
  return f;
}

}  // namespace rbcx::view
