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
  if (law == "skalak" && bending == 0.0 && G <= 0.01)
    // D = (15/4) G (2 + 3C)/(1 + 2C): reference notes 1.1 (O(G) theory; 10% at G <= 0.01).
    return Published{3.75 * G * (2 + 3 * C) / (1 + 2 * C), 0.0, "small-deformation theory (notes 1.1)"};
  if (law == "neo-hookean" && bending == 0.0 && near(G, 0.05))
    return band(0.261, 0.279, "Ramanujan & Pozrikidis 1998, Doddi & Bagchi 2008 (notes 1.2)");
  if (law == "neo-hookean" && bending == 0.0 && near(G, 0.1))
    return band(0.382, 0.392, "Ramanujan & Pozrikidis 1998, Doddi & Bagchi 2008 (notes 1.2)");
  if (law == "neo-hookean" && near(bending, 0.0375) && near(G, 0.05))
    return band(0.1334, 0.164, "six published values (notes 1.4)");
  return std::nullopt;
}

}  // namespace rbcx::study
