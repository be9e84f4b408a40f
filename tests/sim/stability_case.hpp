#pragma once
// One hard case (tests/sim/test_stability*.cpp), end to end: `rbcx run` on the case's scene to
// t_end, with its watchdog at every output (0.1 t*: finite values, node speed, folded
// triangles, density); it must finish (exit 0) and leave a complete, readable results file:
// every time series to t_end, every snapshot, the final regime. From that file: volume within
// 1%, area within 2% when C >= 10, every triangle angle above 10 degrees.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "../app/shell.hpp"
#include "io/results_reader.hpp"
#include "scene/scene.hpp"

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
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rbcx_stability_" + std::string(c.name) + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const double every = 0.1, snapshot_every = c.t_end / 2;
  std::ofstream(dir / "scene.toml") << c.toml << "\n[run]\nt_end = " << c.t_end << "\noutput_every = " << every
                                    << "\nsnapshot_every = " << snapshot_every << "\n";
  const cli_test::Result r =
      cli_test::rbcx("run " + (dir / "scene.toml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << c.name << ":\n" << r.out;

  const io::ResultsReader res((dir / "out" / "results.h5").string());
  const std::vector<double>& t = res.series("t_star");
  const std::size_t n = static_cast<std::size_t>(std::lround(c.t_end / every)) + 1;
  ASSERT_EQ(t.size(), n) << c.name;
  EXPECT_GE(t.back(), c.t_end - 1e-9) << c.name;
  for (const char* name : {"D_xy", "theta_deg", "marker_angle_deg", "volume_rel", "area_rel", "min_angle_deg"}) {
    ASSERT_EQ(res.series(name).size(), n) << c.name << " " << name;
    for (double v : res.series(name)) ASSERT_TRUE(std::isfinite(v)) << c.name << " " << name;
  }
  ASSERT_EQ(res.snapshot_times().size(), 3u) << c.name;
  for (std::size_t k = 0; k < 3; ++k)
    for (double v : res.positions(k)) ASSERT_TRUE(std::isfinite(v)) << c.name << " snapshot " << k;
  EXPECT_FALSE(res.text_attribute("regime").empty()) << c.name;  // written at the end

  double worst_volume = 0, worst_area = 0, min_angle = 90, turn = 0;
  const std::vector<double>&vol = res.series("volume_rel"), &area = res.series("area_rel"),
                          &angle = res.series("min_angle_deg"), &theta = res.series("theta_deg");
  for (std::size_t i = 0; i < n; ++i) {
    worst_volume = std::max(worst_volume, std::abs(vol[i] - 1));
    worst_area = std::max(worst_area, std::abs(area[i] - 1));
    min_angle = std::min(min_angle, angle[i]);
    if (i > 0) turn += std::remainder(theta[i] - theta[i - 1], 180.0);
  }
  if (seen) seen->theta_turn_deg = turn;
  const scene::Scene sc = scene::parse(c.toml, c.name);
  EXPECT_LT(worst_volume, 0.01) << c.name;
  if (sc.C >= 10) {
    EXPECT_LT(worst_area, 0.02) << c.name;
  }
  EXPECT_GT(min_angle, 10.0) << c.name;
  std::printf("%s: volume drift %.2e, area drift %.2e, smallest angle %.1f deg\n", c.name, worst_volume, worst_area,
              min_angle);
  fs::remove_all(dir);
}

// A biconcave RBC (Skalak, C = 10 unless said) in a box of 6 R with its matched lattice.
inline std::string rbc(const std::string& cell, const std::string& flow, const std::string& domain = "", int level = 3) {
  return "[cell]\nshape = \"biconcave\"\nmesh_level = " + std::to_string(level) + "\n" + cell + "\n[flow]\n" + flow +
         "\n[domain]\nbox = 6\n" + domain + "\n";
}
}  // namespace stability_test
