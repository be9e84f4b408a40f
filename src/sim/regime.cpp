#include "sim/regime.hpp"

#include <algorithm>
#include <cmath>

namespace rbcx::sim {

const char* name(Motion m) {
  switch (m) {
    case Motion::tumbling: return "tumbling";
    case Motion::swinging: return "swinging";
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
// Time at which the unwrapped series first reaches `level` (linear between samples), or -1.
double crossing(const std::vector<double>& t, const std::vector<double>& y, double level, std::size_t from) {
  for (std::size_t i = std::max<std::size_t>(from, 1); i < y.size(); ++i)
    if ((y[i - 1] - level) * (y[i] - level) <= 0 && y[i] != y[i - 1])
      return t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]);
  return -1;
}
}  // namespace

Regime classify(const std::vector<double>& t, const std::vector<double>& theta, const std::vector<double>& marker) {
  Regime r;
  if (t.size() < 8) return r;
  const std::vector<double> th = unwrap(theta, 180.0), mk = unwrap(marker, 360.0);
  const double turned = th.front() - th.back();  // shear u = gammadot y turns cells clockwise
  const double marker_turned = mk.front() - mk.back();
  if (turned >= 360.0) {
    // Tumbling: two half turns seen; the period is the time of the last half turn.
    r.motion = Motion::tumbling;
    const double end = th.back();
    const double t1 = crossing(t, th, end + 180.0, 0), t0 = crossing(t, th, end + 360.0, 0);
    r.period = (t1 > 0 && t0 >= 0) ? t1 - t0 : 0;
    return r;
  }
  if (std::abs(turned) < 90.0 && marker_turned >= 720.0) {
    // Swinging: successive upward crossings of the mean inclination over the second half.
    const std::size_t half = t.size() / 2;
    double mean = 0;
    for (std::size_t i = half; i < t.size(); ++i) mean += th[i];
    mean /= static_cast<double>(t.size() - half);
    std::vector<double> up;
    for (std::size_t i = half + 1; i < t.size(); ++i)
      if (th[i - 1] < mean && th[i] >= mean)
        up.push_back(t[i - 1] + (mean - th[i - 1]) / (th[i] - th[i - 1]) * (t[i] - t[i - 1]));
    if (up.size() < 3) return r;  // two full oscillations needed
    r.motion = Motion::swinging;
    r.period = up.back() - up[up.size() - 2];
    double lo = 1e9, hi = -1e9, sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= up[up.size() - 2] && t[i] <= up.back()) {
        lo = std::min(lo, th[i]);
        hi = std::max(hi, th[i]);
        sum += th[i];
        ++n;
      }
    r.amplitude_deg = 0.5 * (hi - lo);
    r.mean_deg = n ? sum / n : mean;
    // Report the mean in (-90, 90].
    r.mean_deg -= 180.0 * std::round(r.mean_deg / 180.0);
  }
  return r;
}

}  // namespace rbcx::sim
