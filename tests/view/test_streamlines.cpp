// Streamlines of analytic shear-plane fields: what RK4 tracing and even seeding must give.
#include <gtest/gtest.h>

#include <cmath>

#include "view/streamlines.hpp"

using namespace rbcx::view;

namespace {
template <class F>
PlaneField field(F&& u, double half, double h) {
  PlaneField f;
  f.nx = f.ny = static_cast<int>(std::lround(2 * half / h)) + 1;
  f.x0 = f.y0 = -half;
  f.h = h;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const Eigen::Vector2d v = u(f.x0 + i * h, f.y0 + j * h);
      f.u.push_back(v.x());
      f.u.push_back(v.y());
    }
  return f;
}
}  // namespace

// u = (y, 0): straight horizontal lines spanning the field, evenly spaced.
TEST(Streamlines, PureShearGivesStraightHorizontalLines) {
  const PlaneField f = field([](double, double y) { return Eigen::Vector2d(y, 0); }, 2.0, 0.1);
  StreamlineOptions o;
  o.separation = 0.4;
  const std::vector<Streamline> lines = streamlines(f, o);
  ASSERT_GE(lines.size(), 8u);
  for (const Streamline& l : lines) {
    EXPECT_FALSE(l.closed);
    double xmin = 1e9, xmax = -1e9;
    for (const Eigen::Vector2d& p : l.point) {
      EXPECT_NEAR(p.y(), l.point.front().y(), 1e-9);
      xmin = std::min(xmin, p.x());
      xmax = std::max(xmax, p.x());
    }
    EXPECT_GT(xmax - xmin, 3.8);  // across the whole field
  }
}

// The disturbance of pure shear is zero everywhere: no lines at all.
TEST(Streamlines, DisturbanceOfTheImposedShearIsEmpty) {
  const PlaneField f = field([](double, double y) { return Eigen::Vector2d(y, 0); }, 2.0, 0.1);
  StreamlineOptions o;
  o.disturbance = true;
  EXPECT_TRUE(streamlines(f, o).empty());
}

// u = (-y, x): closed circles about the origin, each of constant radius.
TEST(Streamlines, RigidRotationGivesClosedCircles) {
  const PlaneField f = field([](double x, double y) { return Eigen::Vector2d(-y, x); }, 2.0, 0.05);
  StreamlineOptions o;
  o.separation = 0.3;
  o.step = 0.03;
  const std::vector<Streamline> lines = streamlines(f, o);
  int closed = 0;
  for (const Streamline& l : lines) {
    const double r0 = l.point.front().norm();
    if (r0 > 1.9) continue;  // circles cut by the field's edge
    EXPECT_TRUE(l.closed) << "line at r = " << r0;
    closed += l.closed;
    double turned = 0;
    for (std::size_t k = 0; k < l.point.size(); ++k) {
      EXPECT_NEAR(l.point[k].norm(), r0, 1e-3 * std::max(r0, 0.1));
      if (k) turned += std::remainder(std::atan2(l.point[k].y(), l.point[k].x()) -
                                          std::atan2(l.point[k - 1].y(), l.point[k - 1].x()), 2 * M_PI);
    }
    if (l.closed) {
      // Closing is detected at the first step that lands within one step of the seed, and that
      // point is not kept: the stored points fall short of a full turn by less than 2 steps / r.
      EXPECT_NEAR(std::abs(turned), 2 * M_PI, 2.0 * o.step / r0);
    }
  }
  EXPECT_GE(closed, 4);
}

// Lines keep apart: no two lines come closer than half the separation.
TEST(Streamlines, LinesKeepTheirSeparation) {
  const PlaneField f = field([](double x, double y) { return Eigen::Vector2d(y + 0.3 * x, -0.3 * y + 0.2); }, 2.0, 0.1);
  StreamlineOptions o;
  o.separation = 0.4;
  const std::vector<Streamline> lines = streamlines(f, o);
  ASSERT_GE(lines.size(), 3u);
  for (std::size_t a = 0; a < lines.size(); ++a)
    for (std::size_t b = a + 1; b < lines.size(); ++b)
      for (const Eigen::Vector2d& p : lines[a].point)
        for (const Eigen::Vector2d& q : lines[b].point) ASSERT_GT((p - q).norm(), 0.5 * o.separation - 0.05);
}
