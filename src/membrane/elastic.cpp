#include "membrane/elastic.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace rbcx::membrane {

ElasticLaw make_law(const std::string& name, double Es, double C, ForceArea area) {
  if (!(Es > 0.0) || !std::isfinite(Es))
    throw std::invalid_argument("membrane modulus Es must be a positive number, got " + std::to_string(Es));
  const auto kind = find_name(law_names, name);
  if (!kind) throw std::invalid_argument("unknown membrane law \"" + name + "\"; allowed: " + name_list(law_names));
  if (*kind == LawKind::skalak) {
    if (!(C > 0.0) || !std::isfinite(C))
      throw std::invalid_argument("cell.C (Skalak area coefficient) must be > 0, got " + std::to_string(C));
    return Skalak{Es, C, area};
  }
  return NeoHookean{Es, area};
}

const char* law_name(const ElasticLaw& law) {
  return name_of(law_names, std::holds_alternative<Skalak>(law) ? LawKind::skalak : LawKind::neo_hookean);
}

ElasticElement elastic_element(const Points& nodes, const Triangle& t) {
  const Eigen::Vector3d e1 = nodes.col(t[1]) - nodes.col(t[0]);
  const Eigen::Vector3d e2 = nodes.col(t[2]) - nodes.col(t[0]);
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2);
  const double det = g11 * g22 - g12 * g12;
  if (!(det > 0.0)) throw std::invalid_argument("reference mesh has a degenerate triangle");
  return {g22 / det, -g12 / det, g11 / det, 1.0 / det, 0.5 * std::sqrt(det)};
}

Elasticity::Elasticity(const Mesh& ref, const ElasticLaw& law) : tri_(ref.triangles), law_(law) {
  std::vector<int> corners;
  corners.reserve(3 * tri_.size());
  for (const Triangle& t : tri_) corners.insert(corners.end(), t.begin(), t.end());
  gather_ = NodeGather(ref.size(), corners);
  contrib_.resize(3, static_cast<Eigen::Index>(corners.size()));
  energy_.resize(tri_.size());
  el_.reserve(tri_.size());
  for (const Triangle& t : tri_) el_.push_back(elastic_element(ref.nodes, t));
}

void Elasticity::set_law(const ElasticLaw& law) {
  if (law.index() != law_.index()) throw std::invalid_argument("a live change keeps the membrane law; another law needs a new term");
  law_ = law;
}

template <class Law>
double Elasticity::accumulate(const Law& law, const Points& x, Points* f) const {
  const int nt = static_cast<int>(tri_.size());
  for (int k = 0; k < nt; ++k) {
    const Triangle& t = tri_[k];
    const ElasticElement& m = el_[k];
    const Eigen::Vector3d x0 = x.col(t[0]);
    const Eigen::Vector3d e1 = x.col(t[1]) - x0, e2 = x.col(t[2]) - x0;
    const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2);
    const double I1 = m.m11 * g11 + 2.0 * m.m12 * g12 + m.m22 * g22 - 2.0;
    const double I2 = (g11 * g22 - g12 * g12) * m.inv_det - 1.0;
    const LawValue w = evaluate(law, I1, I2);
    energy_[k] = m.A0 * w.W;
    if (!f) continue;
    // dI1/de1 = 2 (m11 e1 + m12 e2), dI1/de2 = 2 (m12 e1 + m22 e2);
    // d(det G)/de1 = 2 (g22 e1 - g12 e2), d(det G)/de2 = 2 (g11 e2 - g12 e1).
    double a = 2.0 * m.A0 * w.dW_dI1, b = 2.0 * m.A0 * w.dW_dI2 * m.inv_det;
    if (law.area == ForceArea::deformed) {
      // Weighted by the present area A = J A0 instead of A0 (elastic.hpp, ForceArea).
      const double J = std::sqrt(I2 + 1.0);
      a *= J;
      b *= J;
    }
    const Eigen::Vector3d f1 = -(a * (m.m11 * e1 + m.m12 * e2) + b * (g22 * e1 - g12 * e2));
    const Eigen::Vector3d f2 = -(a * (m.m12 * e1 + m.m22 * e2) + b * (g11 * e2 - g12 * e1));
    contrib_.col(3 * k) = -(f1 + f2);
    contrib_.col(3 * k + 1) = f1;
    contrib_.col(3 * k + 2) = f2;
  }
  if (f) gather_.add(contrib_, *f);
  double energy = 0.0;
  for (double e : energy_) energy += e;
  return energy;
}

double Elasticity::add_forces(const Points& x, Points& f) const {
  return std::visit([&](const auto& law) { return accumulate(law, x, &f); }, law_);
}

double Elasticity::energy(const Points& x) const {
  return std::visit([&](const auto& law) { return accumulate(law, x, nullptr); }, law_);
}

std::vector<std::array<double, 2>> Elasticity::principal_stretches(const Points& x) const {
  std::vector<std::array<double, 2>> out(tri_.size());
  for (std::size_t k = 0; k < tri_.size(); ++k) {
    const Triangle& t = tri_[k];
    const ElasticElement& m = el_[k];
    const Eigen::Vector3d e1 = x.col(t[1]) - x.col(t[0]), e2 = x.col(t[2]) - x.col(t[0]);
    const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2);
    const double tr = m.m11 * g11 + 2.0 * m.m12 * g12 + m.m22 * g22;  // lambda1^2 + lambda2^2
    const double det = (g11 * g22 - g12 * g12) * m.inv_det;           // lambda1^2 lambda2^2
    const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
    out[k] = {std::sqrt(0.5 * tr + disc), std::sqrt(std::max(0.0, 0.5 * tr - disc))};
  }
  return out;
}

}  // namespace rbcx::membrane
