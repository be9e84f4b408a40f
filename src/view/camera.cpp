#include "view/camera.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace rbcx::view {

namespace {
constexpr float deg = 3.14159265358979f / 180.0f;

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}
}  // namespace

Camera orbit_camera(const Orbit& o, float aspect) {
  const float az = o.azimuth_deg * deg, el = o.elevation_deg * deg;
  Camera c;
  // The shear plane is x-y with y up (the walls): orbit about y.
  c.eye = o.target + o.distance * Eigen::Vector3f(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  c.view = look_at(c.eye, o.target, Eigen::Vector3f::UnitY());
  const float near = 0.05f * o.distance, far = 10.0f * o.distance;
  const float t = 1.0f / std::tan(0.5f * o.fov_deg * deg);
  c.projection.setZero();
  c.projection(0, 0) = t / aspect;
  c.projection(1, 1) = t;
  c.projection(2, 2) = (far + near) / (near - far);
  c.projection(2, 3) = 2 * far * near / (near - far);
  c.projection(3, 2) = -1;
  return c;
}

Camera plane_camera(float x0, float x1, float y0, float y1) {
  Camera c;
  c.eye = Eigen::Vector3f(0.5f * (x0 + x1), 0.5f * (y0 + y1), 100.0f);
  c.view = Eigen::Matrix4f::Identity();
  c.projection.setIdentity();
  c.projection(0, 0) = 2 / (x1 - x0);
  c.projection(1, 1) = 2 / (y1 - y0);
  c.projection(2, 2) = -0.01f;
  c.projection(0, 3) = -(x1 + x0) / (x1 - x0);
  c.projection(1, 3) = -(y1 + y0) / (y1 - y0);
  return c;
}

Eigen::Vector3f project(const Camera& c, const Eigen::Vector3f& p, float w, float h) {
  const Eigen::Vector4f q = c.projection * c.view * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
  const Eigen::Vector3f ndc = q.head<3>() / q.w();
  return {0.5f * (ndc.x() + 1) * w, 0.5f * (1 - ndc.y()) * h, ndc.z()};
}

}  // namespace rbcx::view
