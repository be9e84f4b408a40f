#include "study/published.hpp"

#include <cmath>

namespace rbcx::study {

namespace {
bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); }
// The middle and half-range of a set of published values.
Published band(double lo, double hi, const char* source) { return {0.5 * (lo + hi), 0.5 * (hi - lo), source}; }
}  // namespace

std::optional<Published> published_steady_D(const std::string& shape, const std::string& law, double C,
                                            double bending, double G) {
  if (shape != "sphere") return std::nullopt;
  if (law == "skalak" && G <= 0.01) {
    // D = (5/4)(3 + g) Ca / (2 + 18 Kb + 12 g Kb), Ca = Ca_Gs = 3 G, g = Gs/Ks = 1/(1 + 2C),
    // Kb = kappa/(Gs R^2) = 3 bending: reference notes 1.1 with Helfrich bending (O(G) theory,
    // 10% at G <= 0.01); without bending (15/4) G (2 + 3C)/(1 + 2C).
    const double g = 1.0 / (1.0 + 2.0 * C), Kb = 3.0 * bending;
    return Published{1.25 * (3.0 + g) * 3.0 * G / (2.0 + 18.0 * Kb + 12.0 * g * Kb), 0.0,
                     bending > 0.0 ? "small-deformation theory with Helfrich bending (notes 1.1)"
                                   : "small-deformation theory (notes 1.1)"};
  }
  if (law == "neo-hookean" && bending == 0.0 && near(G, 0.05))
    return band(0.261, 0.279, "Ramanujan & Pozrikidis 1998, Doddi & Bagchi 2008 (notes 1.2)");
  if (law == "neo-hookean" && bending == 0.0 && near(G, 0.1))
    return band(0.382, 0.392, "Ramanujan & Pozrikidis 1998, Doddi & Bagchi 2008 (notes 1.2)");
  if (law == "neo-hookean" && near(bending, 0.0375) && near(G, 0.05))
    return band(0.1334, 0.164, "six published values (notes 1.4)");
  return std::nullopt;
}

}  // namespace rbcx::study
