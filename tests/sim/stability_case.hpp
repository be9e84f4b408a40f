#pragma once
// One hard case (tests/sim/test_stability*.cpp): run a scene to t_end, inspecting it every 0.1 t*
// with the watchdog; then volume within 1%, area within 2% when C >= 10, every triangle angle
// above 10 degrees.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "scene/scene.hpp"
#include "sim/simulation.hpp"
#include "sim/watchdog.hpp"

namespace stability_test {
using namespace rbcx;

struct Case {
  const char* name;
  std::string toml;
  double t_end;
};

// What a case saw; `theta_turn_deg` is how far the inclination turned (unwrapped modulo 180,
// negative: clockwise, the sense of the shear's vorticity).
struct Seen {
  double theta_turn_deg = 0;
};

inline void run_case(const Case& c, Seen* seen = nullptr) {
  const scene::Scene sc = scene::parse(c.toml, c.name);
  sim::Simulation s(scene::run_setup(sc));
  const double every = 0.1;
  double worst_volume = 0, worst_area = 0, min_angle = 90;
  double theta = s.diagnostics().section.theta_deg, turn = 0;
  for (double t = every; t <= c.t_end + 1e-9; t += every) {
    ASSERT_NO_THROW(s.run_to(t)) << c.name << " at t* = " << t;
    const auto alarm = sim::inspect(s);
    ASSERT_FALSE(alarm.has_value()) << c.name << ": " << alarm->message();
    const sim::Diagnostics d = s.diagnostics();
    worst_volume = std::max(worst_volume, std::abs(d.volume_rel - 1));
    worst_area = std::max(worst_area, std::abs(d.area_rel - 1));
    min_angle = std::min(min_angle, d.min_angle_deg);
    turn += std::remainder(d.section.theta_deg - theta, 180.0);
    theta = d.section.theta_deg;
  }
  if (seen) seen->theta_turn_deg = turn;
  EXPECT_LT(worst_volume, 0.01) << c.name;
  if (sc.C >= 10) {
    EXPECT_LT(worst_area, 0.02) << c.name;
  }
  EXPECT_GT(min_angle, 10.0) << c.name;
  std::printf("%s: volume drift %.2e, area drift %.2e, smallest angle %.1f deg\n", c.name, worst_volume, worst_area,
              min_angle);
}

// A biconcave RBC (Skalak, C = 10 unless said) in a box of 6 R with its matched lattice.
inline std::string rbc(const std::string& cell, const std::string& flow, const std::string& domain = "", int level = 3) {
  return "[cell]\nshape = \"biconcave\"\nmesh_level = " + std::to_string(level) + "\n" + cell + "\n[flow]\n" + flow +
         "\n[domain]\nbox = 6\n" + domain + "\n";
}
}  // namespace stability_test
