#include "sim/regime.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rbcx::sim {

const char* name(Motion m) {
  switch (m) {
    case Motion::tumbling: return "tumbling";
    case Motion::swinging: return "swinging";
    case Motion::tank_treading: return "tank-treading";
    default: return "undetermined";
  }
}

std::vector<double> unwrap(const std::vector<double>& a, double period) {
  std::vector<double> u(a.size());
  double shift = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i > 0) {
      const double d = a[i] + shift - u[i - 1];
      shift -= period * std::round(d / period);
    }
    u[i] = a[i] + shift;
  }
  return u;
}

namespace {
using Series = std::vector<double>;

// The latest time at which y reaches `level` (linear between samples), or -1 if it never does.
double last_crossing(const Series& t, const Series& y, double level) {
  for (std::size_t i = y.size() - 1; i >= 1; --i)
    if ((y[i - 1] - level) * (y[i] - level) <= 0 && y[i] != y[i - 1])
      return t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]);
  return -1;
}

// Time-weighted mean (trapezoids) and half the peak-to-peak range of y over t in [a, b].
struct Stats {
  double mean = 0, half_range = 0;
  double rms = 0;  // time-weighted standard deviation
};
Stats over(const Series& t, const Series& y, double a, double b) {
  double sum = 0, sum2 = 0, span = 0, lo = 1e300, hi = -1e300;
  if (y.size() != t.size()) return {};
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < a || t[i] > b) continue;
    lo = std::min(lo, y[i]);
    hi = std::max(hi, y[i]);
    if (i > 0 && t[i - 1] >= a) {
      const double dt = t[i] - t[i - 1];
      sum += 0.5 * (y[i] + y[i - 1]) * dt;
      sum2 += 0.5 * (y[i] * y[i] + y[i - 1] * y[i - 1]) * dt;
      span += dt;
    }
  }
  Stats s;
  if (span > 0) {
    s.mean = sum / span;
    s.rms = std::sqrt(std::max(0.0, sum2 / span - s.mean * s.mean));
  }
  if (hi >= lo) s.half_range = 0.5 * (hi - lo);
  return s;
}

// Upward crossings of `level` in [a, b] with hysteresis: a crossing counts only after y has been
// below level - h since the last one, so noise about the level is not taken for oscillations.
Series upward_crossings(const Series& t, const Series& y, double level, double h, double a) {
  Series up;
  bool armed = false;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < a) continue;
    if (y[i - 1] < level - h) armed = true;
    if (armed && y[i - 1] < level && y[i] >= level) {
      up.push_back(t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]));
      armed = false;
    }
  }
  return up;
}

// An axis angle in (-90, 90].
double in_half_turn(double deg) {
  const double a = deg - 180.0 * std::round(deg / 180.0);
  return a <= -90.0 ? a + 180.0 : a;
}

// Whole turns of an unwrapped angle that falls (clockwise) by 360 degrees a turn, counted back
// from the end: the times it last reached its final value plus 360 k, k = 1, 2, ..., while they
// go back in time; returned oldest first, the end included.
Series turn_ends(const Series& t, const Series& a) {
  Series ends{t.back()};
  for (int k = 1;; ++k) {
    const double c = last_crossing(t, a, a.back() + 360.0 * k);
    if (c < t.front() || c >= ends.back()) break;
    ends.push_back(c);
  }
  std::reverse(ends.begin(), ends.end());
  return ends;
}

// The cycles between consecutive times of `edges`, with D's and the inclination's statistics.
std::vector<Cycle> cycles_between(const Series& t, const Series& th, const Series& D, const Series& edges,
                                  bool inclination) {
  std::vector<Cycle> out;
  for (std::size_t k = 1; k < edges.size(); ++k) {
    Cycle c;
    c.t_start = edges[k - 1];
    c.period = edges[k] - edges[k - 1];
    const Stats d = over(t, D, edges[k - 1], edges[k]);
    c.D_mean = d.mean;
    c.D_amplitude = d.half_range;
    if (inclination) c.inclination_amplitude_deg = over(t, th, edges[k - 1], edges[k]).half_range;
    out.push_back(c);
  }
  return out;
}

Regime undetermined(double needs, const char* fmt, double value) {
  Regime r;
  r.needs_t = needs;
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, value);
  r.why = buf;
  return r;
}
}  // namespace

Regime classify(const Series& t, const Series& theta, const Series& marker, const Series& D) {
  if (t.size() < 8 || !(t.back() > t.front())) return undetermined(-1, "%.0f samples are too few", static_cast<double>(t.size()));
  const Series th = unwrap(theta, 180.0), mk = unwrap(marker, 360.0);
  const double span = t.back() - t.front(), end = t.back();
  // Shear u = gammadot y turns cells clockwise: turns are counted positive that way.
  const double axis = th.front() - th.back(), round = mk.front() - mk.back();
  // Without the marker (effects.disable = ["marker"]) only a tumble can be told.
  if (std::isnan(round) && axis < 180.0)
    return undetermined(-1, "the marker is off (effects.disable), so only a tumble could be seen; the axis turned %.0f deg", axis);

  // A tumble at the start that stopped (near the transition a cell flips once from its initial
  // angle, then tank-treads): over the second half the axis turns less than a quarter turn while
  // the marker goes once round the membrane. A tumbling cell cannot do that (its marker turns with
  // its axis), so the run is judged as tank-treading on that second half.
  const double mid = t.front() + 0.5 * span;
  const std::size_t h = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), mid) - t.begin());
  const bool settled = h < t.size() && std::abs(th[h] - th.back()) < 90.0 && mk[h] - mk.back() >= 360.0;
  // Tumbling: the period is the last 360 degree turn if one is seen, else twice the last half
  // turn (the two half turns of a Jeffery orbit are alike by the body's symmetry).
  if (axis >= 180.0 && !settled) {
    if (round < 0.5 * axis) return undetermined(-1, "the axis turned %.0f deg but the marker did not follow it", axis);
    Regime r;
    r.motion = Motion::tumbling;
    const double full = last_crossing(t, th, th.back() + 360.0), half = last_crossing(t, th, th.back() + 180.0);
    r.period = full >= 0 ? end - full : 2.0 * (end - half);
    const Stats d = over(t, D, full >= 0 ? full : half, end);
    r.D_mean = d.mean;
    r.D_amplitude = d.half_range;
    r.cycles = cycles_between(t, th, D, turn_ends(t, th), false);
    return r;
  }
  // A turn under way: enough time for a whole turn at the mean rate so far (a Jeffery orbit's
  // slow flow-aligned part may be still to come).
  if (std::abs(axis) >= 90.0 && !settled)
    return undetermined(span * (360.0 - std::abs(axis)) / std::abs(axis),
                        "the axis has turned %.0f of the 180 deg a tumble needs", std::abs(axis));
  // The marker's turn under way: time at the mean rate so far for a turn and a quarter (a
  // stick-slip marker's rate varies through its turn).
  if (round < 360.0)
    return undetermined(round > 0 ? span * (450.0 - round) / round : -1,
                        "the marker has gone %.0f of the 360 deg round the membrane", round);

  // Tank-treading: the marker once round the membrane, its last full turn.
  const double tt = end - last_crossing(t, mk, mk.back() + 360.0);
  // The inclination over the last tank-treading period or the second half, whichever is longer.
  const double from = end - std::max(tt, 0.5 * span);
  const Stats w = over(t, th, from, end);
  Regime r;
  r.tank_treading_period = tt;
  // The oscillation's size from its standard deviation (a sine's amplitude is sqrt 2 times it),
  // which one outlying sample does not set as it sets the range.
  const double size = std::sqrt(2.0) * w.rms;
  if (size < steady_amplitude_deg) {
    r.motion = Motion::tank_treading;
    r.mean_deg = in_half_turn(w.mean);
    const Stats d = over(t, D, from, end);
    r.D_mean = d.mean;
    r.D_amplitude = d.half_range;
    r.cycles = cycles_between(t, th, D, turn_ends(t, mk), true);
    return r;
  }
  // Swinging: whole oscillations between upward crossings of the mean.
  const Series up = upward_crossings(t, th, w.mean, 0.5 * size, from);
  if (up.size() < 2) {
    Regime u = undetermined(0.5 * tt, "the inclination varies by +-%.1f deg but no whole swing is seen", size);
    u.tank_treading_period = tt;
    return u;
  }
  r.motion = Motion::swinging;
  r.period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  double amplitude = 0;
  for (std::size_t k = 1; k < up.size(); ++k) amplitude += over(t, th, up[k - 1], up[k]).half_range;
  r.amplitude_deg = amplitude / static_cast<double>(up.size() - 1);
  r.mean_deg = in_half_turn(over(t, th, up.front(), up.back()).mean);
  const Stats d = over(t, D, up.front(), up.back());
  r.D_mean = d.mean;
  r.D_amplitude = d.half_range;
  r.cycles = cycles_between(t, th, D, up, true);
  return r;
}

CycleSpread spread(const std::vector<Cycle>& cycles) {
  const double nan = std::nan("");
  CycleSpread c{cycles.size(), nan, nan, nan, nan, nan, nan, nan, nan};
  if (cycles.empty()) return c;
  double ps = 0, pq = 0, as = 0, aq = 0;
  c.period_min = c.D_amplitude_min = 1e300;
  c.period_max = c.D_amplitude_max = -1e300;
  for (const Cycle& k : cycles) {
    c.period_min = std::min(c.period_min, k.period);
    c.period_max = std::max(c.period_max, k.period);
    c.D_amplitude_min = std::min(c.D_amplitude_min, k.D_amplitude);
    c.D_amplitude_max = std::max(c.D_amplitude_max, k.D_amplitude);
    ps += k.period, pq += k.period * k.period, as += k.D_amplitude, aq += k.D_amplitude * k.D_amplitude;
  }
  const double m = static_cast<double>(cycles.size());
  c.period_mean = ps / m;
  c.D_amplitude_mean = as / m;
  if (cycles.size() > 1) {
    c.period_sd = std::sqrt(std::max(0.0, (pq - m * c.period_mean * c.period_mean) / (m - 1)));
    c.D_amplitude_sd = std::sqrt(std::max(0.0, (aq - m * c.D_amplitude_mean * c.D_amplitude_mean) / (m - 1)));
  }
  return c;
}

std::string describe_cycles(const Regime& r) {
  if (r.cycles.empty()) return {};
  const CycleSpread c = spread(r.cycles);
  char buf[240];
  if (c.count == 1)
    std::snprintf(buf, sizeof buf, "1 cycle: period %.4g t*, D amplitude %.3g", c.period_mean, c.D_amplitude_mean);
  else
    std::snprintf(buf, sizeof buf, "%zu cycles: period %.4g-%.4g t* (mean %.4g), D amplitude %.3g-%.3g (mean %.3g)",
                  c.count, c.period_min, c.period_max, c.period_mean, c.D_amplitude_min, c.D_amplitude_max,
                  c.D_amplitude_mean);
  return buf;
}

std::string describe(const Regime& r) {
  char buf[320];
  switch (r.motion) {
    case Motion::tumbling:
      std::snprintf(buf, sizeof buf, "tumbling, period %.3g t* (a 360 deg turn), D %.3f +- %.3f", r.period, r.D_mean,
                    r.D_amplitude);
      break;
    case Motion::swinging:
      std::snprintf(buf, sizeof buf,
                    "swinging, period %.3g t*, inclination %.1f +- %.1f deg; tank-treading period %.3g t* (ratio %.2f)",
                    r.period, r.mean_deg, r.amplitude_deg, r.tank_treading_period, r.period / r.tank_treading_period);
      break;
    case Motion::tank_treading:
      std::snprintf(buf, sizeof buf, "tank-treading, period %.3g t*, inclination %.1f deg", r.tank_treading_period,
                    r.mean_deg);
      break;
    default:
      if (r.needs_t > 0)
        std::snprintf(buf, sizeof buf, "undetermined: %s; about %.3g t* more needed", r.why.c_str(), r.needs_t);
      else
        std::snprintf(buf, sizeof buf, "undetermined: %s", r.why.c_str());
  }
  std::string out = buf;
  if (r.since_t > 0) {
    std::snprintf(buf, sizeof buf, " (since the live change at t* = %.3g)", r.since_t);
    out += buf;
  }
  return out;
}

}  // namespace rbcx::sim
