#include "membrane/bending.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <stdexcept>

#include "membrane/dihedral.hpp"
#include "membrane/helfrich.hpp"

namespace rbcx::membrane {

BendingModel parse_bending_model(const std::string& n) {
  if (const auto m = find_name(bending_models, n)) return *m;
  throw std::invalid_argument("unknown bending model \"" + n + "\"; allowed: " + name_list(bending_models));
}

const char* name(BendingModel m) { return name_of(bending_models, m); }

double Bending::add_forces(const Points& x, Points& f) const {
  return add_through_quads(x, f, xq_, fq_, [this](const NodeQuads& xq, NodeQuads& fq) { return add_forces(xq, fq); });
}

std::unique_ptr<Bending> make_bending(const Mesh& ref, const BendingParams& p) {
  if (!(p.kappa >= 0.0) || !std::isfinite(p.kappa))
    throw std::invalid_argument("bending modulus must be >= 0, got " + std::to_string(p.kappa));
  if (!std::isfinite(p.c0)) throw std::invalid_argument("spontaneous curvature must be finite");
  switch (p.model) {
    case BendingModel::helfrich: return std::make_unique<HelfrichBending>(ref, p.kappa, p.c0);
    case BendingModel::dihedral: return std::make_unique<DihedralBending>(ref, p.kappa, p.c0);
  }
  throw std::invalid_argument("unknown bending model");
}

std::vector<Hinge> hinges(const Mesh& m) {
  // Each directed edge (a, b) belongs to exactly one counter-clockwise triangle; its wing is the
  // third node. The hinge pairs it with the triangle holding (b, a).
  std::map<std::pair<int, int>, int> wing;
  for (const Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k) wing[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
  std::vector<Hinge> h;
  for (const auto& [edge, c] : wing) {
    const auto [a, b] = edge;
    if (a > b) continue;  // one hinge per undirected edge
    const auto other = wing.find({b, a});
    if (other == wing.end()) throw std::invalid_argument("bending needs a closed, consistently oriented mesh");
    h.push_back({a, b, c, other->second});
  }
  return h;
}

double dihedral_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d) {
  const Eigen::Vector3d e = b - a;
  const Eigen::Vector3d n1 = e.cross(c - a), n2 = (a - b).cross(d - b);
  return std::atan2(n1.cross(n2).dot(e) / e.norm(), n1.dot(n2));
}

}  // namespace rbcx::membrane
