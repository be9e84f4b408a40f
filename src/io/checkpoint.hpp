#pragma once
// Checkpoints: DIR/checkpoint.h5 holds what `rbcx run --resume DIR` needs to continue a run bit
// for bit: the resolved scene, the lattice's raw populations and step count, the node positions,
// the integrated t*, and how many samples and snapshots the results file had at that moment.
// Written as PATH.partial and renamed, so a crash while writing leaves the previous one whole.
//   attributes  scene_toml, steps, t_star, samples, snapshots, rbcx_version, population_layout
//   /populations (N, double: the lattice storage), /positions (Nn x 3, lattice units)
// population_layout names the lattice storage's layout (lattice.hpp, Lattice::state_layout);
// checkpoints written before it existed are layout 1.
#include <string>
#include <vector>

#include "membrane/mesh.hpp"

namespace rbcx::io {

struct Checkpoint {
  std::string scene_toml, rbcx_version;
  long steps = 0, samples = 0, snapshots = 0;
  int population_layout = 1;
  double t_star = 0;
  membrane::Points positions;       // 3 x Nn
  std::vector<double> populations;
};

// Throws std::runtime_error naming the file.
void write_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::string& path);

}  // namespace rbcx::io
