#pragma once
// The watchdog of a run: checks that catch a blow-up early and say what to change, instead of
// letting NaNs fill the results. It never alters the state (no node is deleted, no force capped):
// it only reports. Checked at every output (the caller decides how often):
//   finite      every node position and velocity is finite
//   node speed  no node moved more than max_node_step lattice spacings in the last step (the IB
//               coupling assumes a node stays well inside its kernel's support from step to step)
//   inverted    no triangle's normal points against its corners' mean normal (a fold)
//   density     the fluid density around the cell stays within max_density_deviation of 1
//               (weak compressibility; large excursions precede a blow-up)
#include <optional>
#include <string>

#include "sim/model.hpp"
#include "sim/state.hpp"
#include "sim/step.hpp"

namespace rbcx::sim {

// Bending per unit G that kept tank-treading RBCs from folding to t* = 60 at level 3 (issue 15:
// without it the compressed tips pass the Skalak law's compressive limit and crumple). Used by
// the fold advice here and by `rbcx check`'s warning.
constexpr double fold_free_bending_per_G = 0.04;

struct WatchdogLimits {
  double max_node_step = 0.2;          // lattice spacings per step
  double max_density_deviation = 0.05;
};

struct Alarm {
  std::string check;   // "finite", "node speed", "inverted", "density"
  long step = 0;
  int node = -1;       // the node concerned (-1: none)
  double value = 0;    // what was measured
  std::string key;     // the scene key most likely to fix it, with advice
  std::string message() const;
};

std::optional<Alarm> inspect(const Model& m, const State& s, const WatchdogLimits& limits = {});
// The alarm for an Instability thrown by a step.
Alarm alarm_of(const Model& m, const Instability& e);

}  // namespace rbcx::sim
