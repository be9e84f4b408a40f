#pragma once
// Runs a scene and records what the RBC validations look at, every `every` t*.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "sim/regime.hpp"
#include "sim/simulation.hpp"

namespace rbc_validation {
using namespace rbcx;

struct Track {
  std::vector<double> t, D, theta, marker, L1;
  double worst_volume = 0;
  sim::Regime regime() const { return sim::classify(t, theta, marker); }
};

inline Track track(const std::string& toml, double t_end, double every) {
  sim::Simulation s(scene::run_setup(scene::parse(toml, "validation")));
  Track k;
  for (double t = 0;; t += every) {
    if (t > 0) s.run_to(t);
    const sim::Diagnostics d = s.diagnostics();
    k.t.push_back(d.t_star);
    k.D.push_back(d.section.D_xy);
    k.theta.push_back(d.section.theta_deg);
    k.marker.push_back(d.marker_angle_deg);
    k.L1.push_back(d.section.L1);
    k.worst_volume = std::max(k.worst_volume, std::abs(d.volume_rel - 1));
    if (t >= t_end - 1e-9) break;
  }
  return k;
}

// A biconcave RBC (Skalak C = 10, no bending) at G, from theta0, in a box of `box` R with the
// lattice matched to the mesh level.
inline std::string rbc(double G, int level, double theta0_deg, double box) {
  return "[cell]\nshape = \"biconcave\"\nmesh_level = " + std::to_string(level) +
         "\ntheta0_deg = " + std::to_string(theta0_deg) + "\n[flow]\nG = " + std::to_string(G) +
         "\n[domain]\nbox = " + std::to_string(box) + "\n[run]\nsnapshot_every = 0\n";
}

}  // namespace rbc_validation
