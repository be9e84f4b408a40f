#pragma once
// The cost model of a coupled step: time per step from the lattice cells, the membrane nodes and
// the delta kernel's support (points per node: 8, 27 or 64 for the 2-, 3- and 4-point kernels),
//   seconds per step = per_cell cells + (per_node + per_node_point points) nodes.
// The lattice update is memory-bound (cost per cell), the membrane forces and the node update
// cost per node, spreading and interpolation per node and kernel point. `rbcx study cost` fits
// the three coefficients on a ladder of runs and writes them to cost_model.toml, which
// `rbcx check --cost-model` reads; the defaults below are such a fit on this project's machine.
namespace rbcx::sim {

struct CostModel {
  double per_cell = 0, per_node = 0, per_node_point = 0;  // seconds
  double seconds_per_step(double cells, double nodes, int kernel_points) const {
    return per_cell * cells + (per_node + per_node_point * kernel_points) * nodes;
  }
};

// Fitted by `rbcx study cost assets/scenes/validation_G0.2.toml --levels 2,3,4 --kernels 2,4
// --t 2` (2 cores, AMD EPYC, 2 threads, double precision; README, "What accuracy costs"), after
// the one-pass membrane and the interpolation from the sweep's velocity; it predicted each of the
// six runs from the other five within -28% .. +58% (the +58%: one run measured in a fast minute).
inline constexpr CostModel default_cost_model{5.72e-9, 3.00e-8, 7.47e-9};

// Points of the delta kernel per node, from its width (2, 3 or 4 lattice spacings).
inline constexpr int kernel_points(int width) { return width * width * width; }

}  // namespace rbcx::sim
