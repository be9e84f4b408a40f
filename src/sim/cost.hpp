#pragma once
// First cost model of a coupled step, from measurements on this project's machine (2 cores,
// AMD EPYC, double precision, 2 threads): the lattice at 160 MLUPS (rbcx bench lattice, 66^3 box
// with its force field) and membrane + spreading + interpolation with the 4-point kernel at
// 0.54 ms for 642 nodes. Used to predict run times before a run; to be replaced by a model
// fitted from `rbcx study cost`.
namespace rbcx::sim {

inline constexpr double cost_seconds_per_cell_update = 1.0 / 160e6;
inline constexpr double cost_seconds_per_node_update = 0.54e-3 / 642;

inline double estimate_seconds_per_step(double cells, double nodes) {
  return cells * cost_seconds_per_cell_update + nodes * cost_seconds_per_node_update;
}

}  // namespace rbcx::sim
