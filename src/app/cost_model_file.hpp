#pragma once
// cost_model.toml: the coefficients `rbcx study cost` fitted (sim/cost.hpp), for `rbcx check`.
//   per_cell = 6.2e-9          # seconds per lattice cell update
//   per_node = 0.0             # seconds per membrane node (forces, update)
//   per_node_point = 1.3e-8    # seconds per node and delta-kernel point (spread, interpolate)
#include <string>

#include "sim/cost.hpp"

namespace rbcx::app {

// Throws std::runtime_error naming the file and the key that is missing or not a number >= 0.
sim::CostModel read_cost_model(const std::string& path);
// Written whole or not at all (.partial, then renamed); `comment` goes on top as # lines.
void write_cost_model(const std::string& path, const sim::CostModel& m, const std::string& comment);

}  // namespace rbcx::app
