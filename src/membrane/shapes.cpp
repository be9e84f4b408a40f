#include "membrane/shapes.hpp"

#include <atomic>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rbcx::membrane {

Shape parse_shape(const std::string& n) {
  if (const auto s = find_name(shape_names, n)) return *s;
  throw std::invalid_argument("unknown cell shape \"" + n + "\"; allowed: " + name_list(shape_names));
}

const char* name(Shape s) { return name_of(shape_names, s); }

Points evans_fung(const Points& u, double R0) {
  Points x(3, u.cols());
  for (Eigen::Index i = 0; i < u.cols(); ++i) {
    const double rho2 = u(0, i) * u(0, i) + u(2, i) * u(2, i);
    // On the unit sphere sign(y') sqrt(1 - rho^2) = y' exactly; using y' itself avoids the
    // cancellation of 1 - rho^2 at the rim (which would lift the whole rim by ~1e-8 R0).
    x(0, i) = R0 * u(0, i);
    x(1, i) = 0.5 * R0 * u(1, i) * (evans_fung_c0 + evans_fung_c2 * rho2 + evans_fung_c4 * rho2 * rho2);
    x(2, i) = R0 * u(2, i);
  }
  return x;
}

Points spheroid(const Points& u, double aspect) {
  Points x = u;
  x.row(1) *= aspect;
  return x;
}

namespace {
std::atomic<long> cells_made{0};
}  // namespace

long cells_built() { return cells_made.load(); }

Cell make_cell(const CellSpec& s) {
  ++cells_made;
  if (s.level < 0 || s.level > max_level) {
    std::ostringstream m;
    m << "cell.mesh_level must be 0..5 (12, 42, 162, 642, 2562, 10242 nodes), got " << s.level;
    throw std::invalid_argument(m.str());
  }
  if (!(s.radius > 0.0) || !std::isfinite(s.radius))
    throw std::invalid_argument("cell radius must be a positive number, got " + std::to_string(s.radius));
  if (s.shape == Shape::spheroid && (!(s.aspect > 0.0) || s.aspect > 1.0))
    throw std::invalid_argument("cell.aspect (spheroid axis ratio) must be in (0, 1], got " +
                                std::to_string(s.aspect));
  if (!std::isfinite(s.theta0_deg))
    throw std::invalid_argument("cell.theta0_deg must be a finite angle in degrees");

  Cell cell;
  cell.spec = s;
  const Mesh sphere = icosphere(s.level);
  // The rim point (+1, 0, 0) of the unit sphere maps to the rim of every shape; it is a node at
  // every level >= 1, so the marker is the same material point at every resolution.
  cell.marker = nearest_node(sphere.nodes, Eigen::Vector3d(1, 0, 0));
  cell.mesh.triangles = sphere.triangles;
  switch (s.shape) {
    case Shape::sphere: cell.mesh.nodes = sphere.nodes; break;
    case Shape::biconcave: cell.mesh.nodes = evans_fung(sphere.nodes, 1.0); break;
    case Shape::spheroid: cell.mesh.nodes = spheroid(sphere.nodes, s.aspect); break;
  }
  // Scale the discrete mesh to the requested volume-equivalent radius.
  const double r_eq = std::cbrt(3.0 * volume(cell.mesh.nodes, cell.mesh.triangles) / (4.0 * M_PI));
  cell.mesh.nodes *= s.radius / r_eq;
  // Incline: rotate by theta0 about the vorticity axis z (counter-clockwise in the x-y plane).
  const double th = s.theta0_deg * M_PI / 180.0;
  Eigen::Matrix3d rot;
  rot << std::cos(th), -std::sin(th), 0, std::sin(th), std::cos(th), 0, 0, 0, 1;
  cell.mesh.nodes = rot * cell.mesh.nodes;
  return cell;
}

}  // namespace rbcx::membrane
