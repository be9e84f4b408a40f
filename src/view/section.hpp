#pragma once
// The membrane's cross-section with a plane z = z0: the profile curve of the seed's Figs. 11 and 14,
// as segments (one per triangle the plane cuts).
#include <Eigen/Core>
#include <array>
#include <vector>

namespace rbcx::view {

struct Segment {
  Eigen::Vector2d a, b;
};

std::vector<Segment> section(const Eigen::Matrix3Xd& x, const std::vector<std::array<int, 3>>& triangles, double z0);

}  // namespace rbcx::view
