#include "lattice/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "lattice/d3q19.hpp"

namespace rbcx::lattice {

const char* name(Collision c) { return name_of(collision_names, c); }
const char* name(Forcing f) { return f == Forcing::guo ? "guo" : "luo"; }

namespace {
[[noreturn]] void refuse(const std::string& what) {
  throw std::invalid_argument("lattice: " + what);
}
}  // namespace

void validate(const Params& p) {
  if (p.nx < 1 || p.ny < 1 || p.nz < 1) {
    std::ostringstream m;
    m << "grid size must be at least 1 cell along each axis, got nx=" << p.nx << " ny=" << p.ny
      << " nz=" << p.nz;
    refuse(m.str());
  }
  if (!(p.tau > 0.5) || !std::isfinite(p.tau)) {
    std::ostringstream m;
    m << "tau must be a finite number > 0.5 (viscosity nu = (tau - 1/2)/3 must be positive), got "
      << p.tau;
    refuse(m.str());
  }
  if (p.collision == Collision::trt && (!(p.magic > 0.0) || !std::isfinite(p.magic))) {
    std::ostringstream m;
    m << "TRT magic parameter Lambda must be > 0 (3/16 = 0.1875 puts walls half-way), got "
      << p.magic;
    refuse(m.str());
  }
  const double mach = std::abs(p.wall_speed) / std::sqrt(d3q19::cs2);
  if (!std::isfinite(p.wall_speed) || mach > max_wall_mach) {
    std::ostringstream m;
    m << "wall Mach number |wall_speed|/cs = " << mach << " exceeds " << max_wall_mach
      << " (the equilibrium is a low-Mach expansion); use |wall_speed| <= "
      << max_wall_mach * std::sqrt(d3q19::cs2) << " lattice units";
    refuse(m.str());
  }
  if (!p.walls && p.wall_speed != 0.0) {
    refuse("wall_speed is set but walls are off (periodic in y): turn walls on or set wall_speed = 0");
  }
  if (p.threads < 0) refuse("threads must be >= 0 (0 = OpenMP default), got " + std::to_string(p.threads));
}

double tau_minus(const Params& p) {
  if (p.collision == Collision::bgk) return p.tau;
  return 0.5 + p.magic / (p.tau - 0.5);
}

}  // namespace rbcx::lattice
