#include "sim/units.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rbcx::sim {

namespace {
void positive(const char* key, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string(key) + " must be a positive number, got " + std::to_string(v));
}
}  // namespace

double area_stiffness(double area_modulus, double radius) {
  return std::max(1.0, area_modulus / (area_mode_factor * radius));
}

LatticeUnits derive(const Dimensionless& d) {
  positive("flow.G", d.G);
  positive("flow.Re", d.Re);
  positive("domain.resolution", d.radius);
  positive("domain.box", d.box);
  if (!(d.tau > 0.5)) throw std::invalid_argument("domain.tau must be > 0.5, got " + std::to_string(d.tau));
  if (!(d.bending >= 0.0)) throw std::invalid_argument("cell.bending must be >= 0, got " + std::to_string(d.bending));
  LatticeUnits u;
  u.n = static_cast<int>(std::lround(d.box * d.radius));
  u.tau = d.tau;
  u.nu = (d.tau - 0.5) / 3.0;
  u.mu = u.nu;
  u.gammadot = d.Re * u.nu / (d.radius * d.radius);
  u.wall_speed = 0.5 * u.gammadot * u.n;
  u.wall_mach = u.wall_speed * std::sqrt(3.0);
  u.Es = u.mu * u.gammadot * d.radius / d.G;
  u.kappa = d.bending * u.Es * d.radius * d.radius;
  u.c0 = d.spontaneous_curvature / d.radius;
  u.steps_per_tstar = 1.0 / u.gammadot;
  u.membrane_stability = u.Es / u.mu * area_stiffness(d.breathing_modulus, d.radius);
  return u;
}

}  // namespace rbcx::sim
