#include "membrane/membrane.hpp"

namespace rbcx::membrane {

Membrane::Membrane(const Mesh& ref, const MembraneParams& p) {
  if (p.elastic) elastic_.emplace(ref, p.law);
  if (p.bending.kappa > 0.0) bending_ = make_bending(ref, p.bending);
  if (p.k_area > 0.0 || p.k_local_area > 0.0) area_.emplace(ref, p.k_area, p.k_local_area);
  if (p.k_volume > 0.0) volume_.emplace(ref, p.k_volume);
  if (elastic_ || area_ || volume_)
    triangles_.emplace(ref, p.elastic ? std::optional<ElasticLaw>(p.law) : std::nullopt, p.k_area, p.k_local_area,
                       p.k_volume);
}

EnergyBudget Membrane::forces(const Points& x, Points& f) const {
  // Both passes on the nodes as quads (lanes.hpp): converted once here, not once per term.
  f.setZero(3, x.cols());
  return add_through_quads(x, f, xq_, fq_, [this](const NodeQuads& xq, NodeQuads& fq) {
    EnergyBudget e;
    if (triangles_) {
      const TriangleEnergies t = triangles_->add_forces(xq, fq);
      e.elastic = t.elastic;
      e.area = t.area;
      e.volume = t.volume;
    }
    if (bending_) e.bending = bending_->add_forces(xq, fq);
    return e;
  });
}

void Membrane::begin_forces(const Points& x) const {
  to_quads(x, xq_);
  fq_.assign(xq_.size(), Lanes{});
}

TriangleEnergies Membrane::add_triangle_terms() const {
  return triangles_ ? triangles_->add_forces(xq_, fq_) : TriangleEnergies{};
}

double Membrane::add_bending() const { return bending_ ? bending_->add_forces(xq_, fq_) : 0.0; }

void Membrane::finish_forces(Points& f) const {
  f.setZero(3, static_cast<Eigen::Index>(xq_.size()));
  add_quads(fq_, f);
}

EnergyBudget Membrane::energy(const Points& x) const {
  EnergyBudget e;
  if (elastic_) e.elastic = elastic_->energy(x);
  if (bending_) e.bending = bending_->energy(x);
  if (area_) e.area = area_->global_energy(x) + area_->local_energy(x);
  if (volume_) e.volume = volume_->energy(x);
  return e;
}

}  // namespace rbcx::membrane
