#pragma once
// What the sweep tests share: a small sweep (level 2, a 6 R box, t* 0.3 or so: about 0.4 s a
// point), reading sweep.h5's columns, and running a sweep in the background to kill it.
#include <hdf5.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "shell.hpp"

namespace cli_test {

inline const std::string sweep_scene = std::string(RBCX_SOURCE_DIR) +
                                       "/assets/scenes/validation_G0.2.toml --set cell.mesh_level=2 --set domain.box=6 "
                                       "--set run.snapshot_every=0.1 --set run.t_end=10 --threads 1";

// A numeric column of DIR/sweep.h5 (/points/NAME).
inline std::vector<double> sweep_numbers(const std::string& h5, const std::string& name) {
  std::vector<double> v;
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return v;
  const hid_t d = H5Dopen2(f, ("points/" + name).c_str(), H5P_DEFAULT);
  if (d >= 0) {
    const hid_t s = H5Dget_space(d);
    v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(s);
    H5Dclose(d);
  }
  H5Fclose(f);
  return v;
}

// A text column of DIR/sweep.h5.
inline std::vector<std::string> sweep_texts(const std::string& h5, const std::string& name) {
  std::vector<std::string> v;
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return v;
  const hid_t d = H5Dopen2(f, ("points/" + name).c_str(), H5P_DEFAULT);
  if (d >= 0) {
    const hid_t s = H5Dget_space(d), t = H5Dget_type(d);
    std::vector<char*> p(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data());
    for (char* c : p) v.emplace_back(c ? c : "");
    H5Dvlen_reclaim(t, s, H5P_DEFAULT, p.data());
    H5Tclose(t);
    H5Sclose(s);
    H5Dclose(d);
  }
  H5Fclose(f);
  return v;
}

// Two sweep tables alike in everything but the clock and the memory.
inline void expect_same_table(const std::string& a, const std::string& b) {
  for (const char* c : {"name", "status", "reason", "regime"}) EXPECT_EQ(sweep_texts(a, c), sweep_texts(b, c)) << c;
  for (const char* c : {"index", "regime_period", "tank_treading_period", "mean_inclination_deg", "D_mean",
                        "D_amplitude", "volume_drift", "area_drift", "t_star", "steps", "predicted_seconds", "cycles",
                        "cycle_period_sd", "cycle_D_amplitude_mean", "cycle_D_amplitude_sd"}) {
    const std::vector<double> x = sweep_numbers(a, c), y = sweep_numbers(b, c);
    ASSERT_EQ(x.size(), y.size()) << c;
    EXPECT_EQ(x.size(), sweep_numbers(a, "index").size()) << c << ": a column of every point";
    for (std::size_t i = 0; i < x.size(); ++i)
      EXPECT_TRUE(x[i] == y[i] || (x[i] != x[i] && y[i] != y[i])) << c << " row " << i << ": " << x[i] << " vs " << y[i];
  }
}

// Starts `command` in its own process group (so killing the group kills the job and its runs,
// as when a node is lost); returns the group's id.
inline int start_in_background(const std::string& command, const std::string& log) {
  const Result r = shell("setsid " + command + " > " + log + " 2>&1 & echo $!");
  return std::stoi(r.out);
}

// Waits up to `seconds` for `ready`; false if it never came.
inline bool wait_for(const std::function<bool()>& ready, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace cli_test
