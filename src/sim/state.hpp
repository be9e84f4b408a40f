#pragma once
// What a run changes as it goes (the State of the Model/State split, sim/model.hpp): the fluid's
// populations with their step count, the nodes' positions and velocities, the integrated t*.
// A checkpoint keeps it as it is (SavedState: the same, the populations as raw doubles); the
// force field and the node velocities are not kept, since each step computes them afresh
// before it reads them.
#include <variant>
#include <vector>

#include "lattice/lattice.hpp"
#include "membrane/mesh.hpp"
#include "sim/model.hpp"

namespace rbcx::sim {

// Populations and force field in double or single precision (domain.precision); the membrane,
// the coupling's sums and the node positions stay double.
using Fluid = std::variant<lattice::Lattice<double>, lattice::Lattice<float>>;

struct State {
  Fluid fluid;
  membrane::Points X, U;  // node positions (lattice coordinates), velocities of the last step
  double t_star = 0;      // integral of gammadot dt: the sum over steps (a retune may change it)
  long steps() const {
    return std::visit([](const auto& l) { return l.steps(); }, fluid);
  }
};

// At rest in the cell, steady Couette flow in the fluid, the cell at the box centre (or y0 above).
State initial_state(const Model& m);

// A State as a checkpoint stores it.
struct SavedState {
  long steps = 0;
  double t_star = 0;
  membrane::Points X;
  std::vector<double> populations;
  int population_layout = lattice::Lattice<double>::state_layout;  // see Lattice::restore_state
};
SavedState save(const State& s);
// Throws std::invalid_argument if the saved state does not fit the model (other mesh or lattice).
void restore(const Model& m, State& s, const SavedState& saved);

}  // namespace rbcx::sim
