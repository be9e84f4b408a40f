#include "sim/measure.hpp"

#include <cmath>

namespace rbcx::sim {

Diagnostics frame_diagnostics(const Model& m, const State& s) {
  const membrane::Points& X = s.X;
  const auto& tri = m.cell.mesh.triangles;
  Diagnostics d;
  const double nan = std::nan("");
  d.t_star = s.t_star;
  const Eigen::Vector3d centroid = X.rowwise().mean();
  d.section = shear_plane_section(X, tri, centroid.z());
  // Not measured when the scene turns the marker off: NaN in the results, and the regime says so.
  d.marker_angle_deg =
      m.setup.marker ? angle_deg(X(0, m.cell.marker), X(1, m.cell.marker), d.section.cx, d.section.cy) : nan;
  d.volume_rel = membrane::volume(X, tri) / m.V0;
  d.area_rel = membrane::area(X, tri) / m.A0;
  d.ellipsoid = {nan, nan, nan, nan, nan};
  d.energy = {nan, nan, nan, nan};
  d.axis_deg = d.min_angle_deg = d.lattice_mass = nan;
  return d;
}

Diagnostics diagnostics(const Model& m, const State& s) {
  const membrane::Points& X = s.X;
  const auto& tri = m.cell.mesh.triangles;
  Diagnostics d = frame_diagnostics(m, s);
  d.axis_deg = 0;
  d.ellipsoid = inertia_ellipsoid(X, tri);
  d.energy = m.membrane.energy(X);
  d.min_angle_deg = membrane::quality(X, tri).min_angle_deg;
  d.lattice_mass = std::visit([](const auto& l) { return l.mass(); }, s.fluid);
  return d;
}

}  // namespace rbcx::sim
