#pragma once
// The initially spherical capsule of the validation cases (reference notes, section 1): R = 8
// lattice spacings, level-3 mesh, 4-point kernel, Re = 0.1, box 10 R.
#include <string>

#include "sim/simulation.hpp"

namespace rbcx::validation {

inline sim::RunSetup sphere_capsule(double G, const std::string& law, double bending = 0.0) {
  sim::RunSetup s;
  s.flow.G = G;
  s.flow.Re = 0.1;
  s.flow.radius = 8.0;
  s.flow.box = 10.0;
  s.flow.bending = bending;
  s.cell.shape = membrane::Shape::sphere;
  s.cell.level = 3;
  s.law = law;
  s.C = 1.0;
  s.kernel = coupling::Kernel::four_point;
  return s;
}

}  // namespace rbcx::validation
