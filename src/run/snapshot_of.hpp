#pragma once
// The one snapshot maker: what drawing needs, and what a results file stores at a snapshot, taken
// from the running cell. The edge where units change for outputs: lengths to R about the box
// centre, velocities to gammadot R. Used by the solver thread's frames and by the results writer.
#include "scene/scene.hpp"
#include "sim/simulation.hpp"
#include "view/snapshot.hpp"

namespace rbcx::run {

// With `slice`, the shear-plane velocity slice through the box centre (the flow_field output).
view::Snapshot snapshot_of(const sim::Simulation& sim, const scene::Scene& sc, const sim::Diagnostics& d, bool slice);

}  // namespace rbcx::run
