#include "view/streamlines.hpp"

#include <algorithm>
#include <cmath>

namespace rbcx::view {

bool PlaneField::at(double x, double y, double& ux, double& uy) const {
  const double fx = (x - x0) / h, fy = (y - y0) / h;
  if (!(fx >= 0 && fy >= 0 && fx <= nx - 1 && fy <= ny - 1)) return false;
  const int i = std::min(static_cast<int>(fx), nx - 2), j = std::min(static_cast<int>(fy), ny - 2);
  const double a = fx - i, b = fy - j;
  auto at_node = [&](int ii, int jj, int c) { return u[2 * (static_cast<std::size_t>(ii) + static_cast<std::size_t>(nx) * jj) + c]; };
  for (int c = 0; c < 2; ++c) {
    const double v = (1 - a) * (1 - b) * at_node(i, j, c) + a * (1 - b) * at_node(i + 1, j, c) + (1 - a) * b * at_node(i, j + 1, c) +
                     a * b * at_node(i + 1, j + 1, c);
    (c == 0 ? ux : uy) = v;
  }
  return true;
}

namespace {

// Occupancy grid of cells of the separation's size: finds whether a point is near a line.
class Occupancy {
 public:
  Occupancy(const PlaneField& f, double cell)
      : x0_(f.x0), y0_(f.y0), cell_(cell),
        nx_(static_cast<int>(std::ceil((f.nx - 1) * f.h / cell)) + 1),
        ny_(static_cast<int>(std::ceil((f.ny - 1) * f.h / cell)) + 1),
        bins_(static_cast<std::size_t>(nx_) * ny_) {}
  // True if a point of another line (or of this line more than `skip` points back) is nearer than d.
  bool near(const Eigen::Vector2d& p, double d, int line, int index, int skip) const {
    const int ci = bin_x(p.x()), cj = bin_y(p.y());
    for (int j = std::max(cj - 1, 0); j <= std::min(cj + 1, ny_ - 1); ++j)
      for (int i = std::max(ci - 1, 0); i <= std::min(ci + 1, nx_ - 1); ++i)
        for (const Entry& e : bins_[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx_) * j])
          if ((e.line != line || std::abs(e.index - index) > skip) && (e.p - p).squaredNorm() < d * d) return true;
    return false;
  }
  void add(const Eigen::Vector2d& p, int line, int index) {
    bins_[static_cast<std::size_t>(bin_x(p.x())) + static_cast<std::size_t>(nx_) * bin_y(p.y())].push_back({p, line, index});
  }

 private:
  struct Entry {
    Eigen::Vector2d p;
    int line, index;
  };
  int bin_x(double x) const { return std::clamp(static_cast<int>((x - x0_) / cell_), 0, nx_ - 1); }
  int bin_y(double y) const { return std::clamp(static_cast<int>((y - y0_) / cell_), 0, ny_ - 1); }
  double x0_, y0_, cell_;
  int nx_, ny_;
  std::vector<std::vector<Entry>> bins_;
};

}  // namespace

std::vector<Streamline> streamlines(const PlaneField& f, const StreamlineOptions& o) {
  std::vector<Streamline> out;
  if (f.empty() || f.nx < 2 || f.ny < 2) return out;
  const double dsep = o.separation, dtest = 0.5 * o.separation, h = o.step;
  // Unit direction of the (disturbance) velocity; false where the field ends or stalls.
  double umax = 0;
  for (std::size_t k = 0; k + 1 < f.u.size(); k += 2) umax = std::max(umax, std::hypot(f.u[k], f.u[k + 1]));
  auto dir = [&](const Eigen::Vector2d& p, Eigen::Vector2d& d) {
    double ux, uy;
    if (!f.at(p.x(), p.y(), ux, uy)) return false;
    if (o.disturbance) ux -= p.y();
    const double s = std::hypot(ux, uy);
    if (!(s > 1e-6 * std::max(umax, 1e-30))) return false;
    d = {ux / s, uy / s};
    return true;
  };
  // One RK4 step; false where the field ends, stalls, or turns more than 45 degrees within the
  // step (a vortex centre tighter than the step can resolve).
  auto rk4 = [&](const Eigen::Vector2d& p, double sign, Eigen::Vector2d& q) {
    Eigen::Vector2d k1, k2, k3, k4;
    if (!dir(p, k1) || !dir(p + 0.5 * sign * h * k1, k2) || !dir(p + 0.5 * sign * h * k2, k3) ||
        !dir(p + sign * h * k3, k4) || k1.dot(k4) < std::sqrt(0.5))
      return false;
    q = p + sign * h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    return true;
  };

  Occupancy occ(f, dsep);
  const int skip = static_cast<int>(std::ceil(2.0 * dsep / h));  // own recent points are not "near"
  const double xmax = f.x0 + (f.nx - 1) * f.h, ymax = f.y0 + (f.ny - 1) * f.h;
  for (double sy = f.y0 + 0.5 * dsep; sy < ymax; sy += dsep)
    for (double sx = f.x0 + 0.5 * dsep; sx < xmax; sx += dsep) {
      const Eigen::Vector2d seed(sx, sy);
      Eigen::Vector2d d0;
      const int id = static_cast<int>(out.size());
      if (!dir(seed, d0) || occ.near(seed, dsep, id, 0, 0)) continue;
      Streamline line;
      std::vector<Eigen::Vector2d> half[2];
      for (int side = 0; side < 2 && !line.closed; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        Eigen::Vector2d p = seed, q;
        for (int n = 1; n <= o.max_points; ++n) {
          if (!rk4(p, sign, q)) break;
          const int index = side == 0 ? n : -n;
          if (occ.near(q, dtest, id, index, skip)) break;
          // Back at the seed after going round: a closed orbit.
          if (side == 0 && n > 4 && (q - seed).norm() < h) {
            line.closed = true;
            break;
          }
          half[side].push_back(q);
          p = q;
        }
      }
      line.point.assign(half[1].rbegin(), half[1].rend());
      line.point.push_back(seed);
      line.point.insert(line.point.end(), half[0].begin(), half[0].end());
      // Drop stubs and the tight spirals round a vortex centre: shorter than the separation
      // across, they only blot the picture.
      Eigen::Vector2d lo = line.point.front(), hi = lo;
      for (const Eigen::Vector2d& q : line.point) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
      if (line.point.size() < 3 || (hi - lo).maxCoeff() < dsep) continue;
      // Register the line only now, so it does not stop itself while growing.
      const int n_back = static_cast<int>(half[1].size());
      for (std::size_t k = 0; k < line.point.size(); ++k) occ.add(line.point[k], id, static_cast<int>(k) - n_back);
      out.push_back(std::move(line));
    }
  return out;
}

}  // namespace rbcx::view
