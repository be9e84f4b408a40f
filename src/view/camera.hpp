#pragma once
// An orbit camera around a target, and the projection it implies (OpenGL conventions: right-
// handed eye space looking down -z, clip depth in [-1, 1]).
#include <Eigen/Core>

#include "view/frame.hpp"

namespace rbcx::view {

struct Orbit {
  float azimuth_deg = -30;    // about the world y axis, from +z towards +x
  float elevation_deg = 20;   // above the x-z plane
  float distance = 7.0f;      // from the target, in R
  float fov_deg = 35;         // vertical field of view
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
};

Camera orbit_camera(const Orbit& o, float aspect);
// Camera looking down -z at the shear plane, orthographic, showing [x0, x1] x [y0, y1].
Camera plane_camera(float x0, float x1, float y0, float y1);

// Where a world point lands in a panel of w x h pixels (y down); z is the NDC depth.
Eigen::Vector3f project(const Camera& c, const Eigen::Vector3f& p, float w, float h);

}  // namespace rbcx::view
