#include "view/section.hpp"

namespace rbcx::view {

std::vector<Segment> section(const Eigen::Matrix3Xd& x, const std::vector<std::array<int, 3>>& tri, double z0) {
  std::vector<Segment> out;
  for (const auto& t : tri) {
    // Points where the plane crosses the triangle's edges; a vertex exactly on the plane counts
    // as above, so each crossing is found once.
    Eigen::Vector2d p[3];
    int n = 0;
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d a = x.col(t[e]), b = x.col(t[(e + 1) % 3]);
      const bool sa = a.z() >= z0, sb = b.z() >= z0;
      if (sa == sb) continue;
      const double s = (z0 - a.z()) / (b.z() - a.z());
      const Eigen::Vector3d q = a + s * (b - a);
      p[n++] = q.head<2>();
    }
    // A vertex on the plane gives a zero-length piece in the triangles that only touch it.
    if (n == 2 && (p[0] - p[1]).squaredNorm() > 1e-24) out.push_back({p[0], p[1]});
  }
  return out;
}

}  // namespace rbcx::view
