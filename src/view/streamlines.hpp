#pragma once
// Streamlines of a shear-plane velocity field: RK4 along the unit direction of u (so the step is a
// length), seeded on an even grid and thinned so that lines keep a minimum separation (after
// Jobard & Lefer 1997, "Creating evenly-spaced streamlines of arbitrary density"). A line ends
// where the field ends or stalls, where it comes too close to another line, or where it closes on
// itself (closed orbits come out as closed curves).
#include <Eigen/Core>
#include <vector>

#include "view/snapshot.hpp"

namespace rbcx::view {

struct StreamlineOptions {
  double separation = 0.5;  // between lines, in the field's length unit
  double step = 0.05;       // RK4 step length
  int max_points = 4000;    // per direction
  bool disturbance = false; // subtract the imposed shear (u - (y, 0)): the flow the cell causes
};

struct Streamline {
  std::vector<Eigen::Vector2d> point;
  bool closed = false;
};

std::vector<Streamline> streamlines(const PlaneField& f, const StreamlineOptions& o);

}  // namespace rbcx::view
