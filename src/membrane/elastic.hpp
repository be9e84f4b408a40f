#pragma once
// In-plane elasticity of the membrane by flat triangular elements (Charrier et al. 1989;
// Shrivastava & Tang 1993; seed section 2.2.2, eq. 6-7).
//
// Each triangle stays flat. With edge vectors e1 = x1 - x0, e2 = x2 - x0 and their Gram matrix
// G = [e_i . e_j], and Gr the same for the reference triangle, the in-plane right Cauchy-Green
// tensor has the invariants
//   I1 = lambda1^2 + lambda2^2 - 2 = tr(Gr^-1 G) - 2,   I2 = lambda1^2 lambda2^2 - 1 = det G / det Gr - 1,
// with no local frame or rotation needed. The element energy is A0 W(I1, I2) (the seed's V_e W
// per unit thickness) and the nodal forces are its exact negative gradient. This is the seed's
// eq. 7 (forces from dW/dlambda_i via the chain rule) written through the invariants, which stays
// regular where lambda1 = lambda2, e.g. in the stress-free reference state.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "common/names.hpp"

#include "membrane/gather.hpp"
#include "membrane/mesh.hpp"

namespace rbcx::membrane {

// Which area a triangle's corner forces are weighted by (scene key cell.force_area).
//   reference: F = -A0 dW/dx, the exact gradient of the energy A0 W (W per undeformed area,
//     the virtual work of Charrier et al. 1989); the default, and the model the tests verify.
//   deformed: F = -A dW/dx with the triangle's present area A = J A0 (J = sqrt(I2 + 1)), i.e.
//     every tension J times the law's. This is what the front-tracking capsules of Basilisk
//     compute (lagrangian_caps/elasticity-ft.h multiplies dW/dlambda by the triangle's current
//     area; it says it follows Doddi & Bagchi 2008), whose published neo-Hookean runs make the
//     reference band of reference notes 1.2. It is the gradient of no energy; it exists to
//     compare like with like with those runs (README, "Capsules in resolution"; issue 14).
enum class ForceArea { reference, deformed };
inline constexpr Name<ForceArea> force_area_names[] = {
    {ForceArea::reference, "reference", "reference area", "forces are the strain energy's gradient (default)"},
    {ForceArea::deformed, "deformed", "deformed area",
     "forces weighted by each triangle's present area, as Basilisk's front tracking (not an energy gradient)"},
};

// Skalak et al. 1973, seed eq. 6: W = Es/12 [ I1^2 + 2 I1 - 2 I2 + C I2^2 ].
// Small-strain shear modulus Es/3, area modulus Es (1 + 2C)/3 (reference notes, section 0).
struct Skalak {
  double Es;  // the seed's membrane elasticity Es (energy per area)
  double C;   // area-dilation coefficient (> 0)
  ForceArea area = ForceArea::reference;
};

// The Skalak law's principal tension along l1, in units of Es (seed eq. 7):
// T1 = (l1 / l2) [l1^2 - 1 + C I2 l2^2] / 3, I2 = (l1 l2)^2 - 1; T2 swaps l1 and l2.
inline double skalak_tension(double l1, double l2, double C) {
  const double I2 = l1 * l1 * l2 * l2 - 1.0;
  return (l1 / l2) * (l1 * l1 - 1.0 + C * I2 * l2 * l2) / 3.0;
}
// The most compressive tension the Skalak law can carry, in units of Es: equibiaxial
// T(l) = [l^2 - 1 + C (l^4 - 1) l^2] / 3 has its minimum where l^4 = (C - 1) / (3C) (for C > 1;
// -1.43 at C = 10, -6.56 at C = 50). Compressed further, the element needs less force to
// shrink more: its energy is not convex there, and a region pushed past it collapses.
inline double skalak_compressive_limit(double C) {
  const double sq = std::sqrt(std::max(C - 1.0, 0.0) / (3.0 * C));  // l^2 at the minimum
  return (sq - 1.0 + C * (sq * sq - 1.0) * sq) / 3.0;
}

// Neo-Hookean in the same Es = 3 Gs convention: W = Es/6 [ I1 + 2 + 1/(I2 + 1) - 3 ], whose
// principal tension is T1 = Es / (3 l1 l2) (l1^2 - 1/(l1 l2)^2) (Ramanujan & Pozrikidis 1998).
struct NeoHookean {
  double Es;
  ForceArea area = ForceArea::reference;
};

// Adding a law: a struct here, an evaluate() overload, an entry in law_names and make_law().
using ElasticLaw = std::variant<Skalak, NeoHookean>;

// "skalak" | "neo-hookean"; C is used by Skalak only. Throws std::invalid_argument.
enum class LawKind { skalak, neo_hookean };
inline constexpr Name<LawKind> law_names[] = {
    {LawKind::skalak, "skalak", "Skalak", "Skalak et al. 1973 with area coefficient cell.C (seed eq. 6)"},
    {LawKind::neo_hookean, "neo-hookean", "neo-Hookean", "the thin-shell neo-Hookean law (capsule validations)"},
};
ElasticLaw make_law(const std::string& name, double Es, double C, ForceArea area = ForceArea::reference);
// The force area of a law (either alternative).
inline ForceArea force_area(const ElasticLaw& law) {
  return std::visit([](const auto& l) { return l.area; }, law);
}
const char* law_name(const ElasticLaw& law);

// W and its partial derivatives with respect to I1 and I2, for one element (V = double) or for
// several in vector lanes (membrane/lanes.hpp).
template <class V>
struct LawValueOf {
  V W, dW_dI1, dW_dI2;
};
using LawValue = LawValueOf<double>;

template <class V>
inline LawValueOf<V> evaluate(const Skalak& p, V I1, V I2) {
  const double k = p.Es / 12.0;
  return {k * (I1 * I1 + 2.0 * I1 - 2.0 * I2 + p.C * I2 * I2), k * (2.0 * I1 + 2.0), k * (-2.0 + 2.0 * p.C * I2)};
}
template <class V>
inline LawValueOf<V> evaluate(const NeoHookean& p, V I1, V I2) {
  const double k = p.Es / 6.0;
  const V J2 = I2 + 1.0;
  return {k * (I1 - 1.0 + 1.0 / J2), V{} + k, -k / (J2 * J2)};
}

// What an element keeps of its reference triangle: Gr^-1, 1 / det Gr = 1 / (2 A0)^2, and A0.
struct ElasticElement {
  double m11, m12, m22;  // inverse reference Gram matrix Gr^-1
  double inv_det;
  double A0;
};
// The element of triangle t of the reference nodes; throws std::invalid_argument if degenerate.
ElasticElement elastic_element(const Points& reference_nodes, const Triangle& t);

class Elasticity {
 public:
  Elasticity(const Mesh& reference, const ElasticLaw& law);

  // Adds the elastic nodal forces to f (3 x Nn) and returns the elastic energy; not for
  // concurrent calls on one object (it keeps scratch space).
  double add_forces(const Points& x, Points& f) const;
  double energy(const Points& x) const;
  // Principal stretches (lambda1 >= lambda2) of every triangle, for tensions and diagnostics.
  std::vector<std::array<double, 2>> principal_stretches(const Points& x) const;
  const ElasticLaw& law() const { return law_; }
  // New moduli of the same law (a live change); throws std::invalid_argument for another law.
  void set_law(const ElasticLaw& law);

 private:
  template <class Law>
  double accumulate(const Law& law, const Points& x, Points* f) const;

  std::vector<Triangle> tri_;
  NodeGather gather_;
  mutable Points contrib_;               // 3 x (3 Nt) corner forces
  mutable std::vector<double> energy_;  // per triangle
  std::vector<ElasticElement> el_;
  ElasticLaw law_;
};

}  // namespace rbcx::membrane
