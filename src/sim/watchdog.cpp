#include "sim/watchdog.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rbcx::sim {

std::string Alarm::message() const {
  char b[160];
  std::snprintf(b, sizeof b, "watchdog: %s check failed at step %ld", check.c_str(), step);
  std::string m = b;
  if (node >= 0) m += ", node " + std::to_string(node);
  std::snprintf(b, sizeof b, " (measured %.4g)", value);
  m += b;
  return m + "; " + key;
}

namespace {
// The explicit membrane coupling's stability bound (rbcx check prints the number): above it,
// whatever check fires, the scene's Re is the key to change.
std::string coupling_advice(const Model& model, const std::string& otherwise) {
  const double m = model.units.membrane_stability;
  if (m <= 0.5 * (1 + 1e-9)) return otherwise;  // "auto" Re sits on the bound
  char b[200];
  std::snprintf(b, sizeof b,
                "the explicit membrane coupling is unstable (Es dt/(mu dx) = %.3g > 0.5): lower flow.Re or use "
                "flow.Re = \"auto\"",
                m);
  return b;
}
}  // namespace

Alarm alarm_of(const Model& m, const Instability& e) {
  return Alarm{"node speed", e.step, e.node, e.speed,
               coupling_advice(m, "a node moved more than a lattice spacing in one step: lower flow.Re or raise "
                                  "domain.resolution")};
}

std::optional<Alarm> inspect(const Model& m, const State& s, const WatchdogLimits& lim) {
  const membrane::Points& X = s.X;
  const membrane::Points& U = s.U;
  const long step = s.steps();
  // Finite positions and velocities.
  for (Eigen::Index i = 0; i < X.cols(); ++i)
    if (!X.col(i).allFinite() || (U.cols() == X.cols() && !U.col(i).allFinite()))
      return Alarm{"finite", step, static_cast<int>(i), NAN,
                   coupling_advice(m, "the explicit membrane coupling is unstable: lower flow.Re or use flow.Re = \"auto\" (see rbcx check)")};
  // Runaway node speed.
  if (U.cols() == X.cols() && U.cols() > 0) {
    Eigen::Index worst = 0;
    const double speed = U.colwise().norm().maxCoeff(&worst);
    if (speed > lim.max_node_step)
      return Alarm{"node speed", step, static_cast<int>(worst), speed,
                   coupling_advice(m, "a node moves too far per step: lower flow.Re (fewer, smaller steps per t*) or raise domain.resolution")};
  }
  // Inverted (folded) triangles: each triangle's normal against its corners' mean normal.
  const auto& tri = m.cell.mesh.triangles;
  membrane::Points vn = membrane::Points::Zero(3, X.cols());
  std::vector<Eigen::Vector3d> tn(tri.size());
  for (std::size_t t = 0; t < tri.size(); ++t) {
    const auto& v = tri[t];
    tn[t] = (X.col(v[1]) - X.col(v[0])).cross(X.col(v[2]) - X.col(v[0]));
    for (int k : v) vn.col(k) += tn[t];
  }
  for (std::size_t t = 0; t < tri.size(); ++t) {
    const Eigen::Vector3d mean = vn.col(tri[t][0]) + vn.col(tri[t][1]) + vn.col(tri[t][2]);
    const double c = tn[t].normalized().dot(mean.normalized());
    if (c < 0) {
      char advice[200];
      std::snprintf(advice, sizeof advice,
                    "the mesh folded: add bending (cell.bending; about %.2g, i.e. %g G, kept swinging cells well "
                    "at level 3) or use a finer mesh (cell.mesh_level)",
                    std::max(0.01, fold_free_bending_per_G * m.setup.flow.G), fold_free_bending_per_G);
      return Alarm{"inverted", step, tri[t][0], c, coupling_advice(m, advice)};
    }
  }
  // Density around the cell: the cells its kernel reaches.
  const Eigen::Vector3d lo = X.rowwise().minCoeff().array() - 3, hi = X.rowwise().maxCoeff().array() + 3;
  double worst = 0;
  std::visit([&](const auto& lat) {
    const lattice::Params& p = lat.params();
    for (int z = std::max(0, int(std::floor(lo.z()))); z <= std::min(p.nz - 1, int(std::ceil(hi.z()))); ++z)
      for (int y = std::max(0, int(std::floor(lo.y()))); y <= std::min(p.ny - 1, int(std::ceil(hi.y()))); ++y)
        for (int x = std::max(0, int(std::floor(lo.x()))); x <= std::min(p.nx - 1, int(std::ceil(hi.x()))); ++x)
          worst = std::max(worst, std::abs(lat.macro(x, y, z).rho - 1.0));
  }, s.fluid);
  if (!(worst <= lim.max_density_deviation))
    return Alarm{"density", step, -1, worst,
                 coupling_advice(m, "the fluid is compressed too much near the cell: lower flow.Re (or flow.G) so the lattice velocities fall")};
  return std::nullopt;
}

}  // namespace rbcx::sim
