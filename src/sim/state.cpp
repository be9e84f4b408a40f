#include "sim/state.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace rbcx::sim {

namespace {
Fluid make_fluid(const Model& m) {
  if (m.setup.single) return Fluid(std::in_place_type<lattice::Lattice<float>>, m.lattice);
  return Fluid(std::in_place_type<lattice::Lattice<double>>, m.lattice);
}
}  // namespace

State initial_state(const Model& m) {
  State s{make_fluid(m), {}, {}, 0.0};
  std::visit([](auto& l) { l.init_shear(); }, s.fluid);
  // The cell sits at the box centre, where u = gammadot y is zero (or y0 above it).
  const double c = 0.5 * (m.units.n - 1);
  s.X = m.cell.mesh.nodes.colwise() + Eigen::Vector3d(c, c + m.setup.y0, c);
  return s;
}

SavedState save(const State& s) {
  SavedState v;
  v.steps = s.steps();
  v.t_star = s.t_star;
  v.X = s.X;
  std::visit([&](const auto& l) { v.populations.assign(l.state(), l.state() + l.state_size()); }, s.fluid);
  return v;
}

void restore(const Model& m, State& s, const SavedState& v) {
  const Eigen::Index n = m.cell.mesh.nodes.cols();
  if (v.X.cols() != n)
    throw std::invalid_argument("checkpoint has " + std::to_string(v.X.cols()) + " membrane nodes, this setup " +
                                std::to_string(n));
  std::visit(
      [&](auto& l) {
        // Single-precision populations went into the checkpoint as doubles: exactly back.
        using T = typename std::decay_t<decltype(l)>::value_type;
        const std::vector<T> raw(v.populations.begin(), v.populations.end());
        l.restore_state(raw.data(), raw.size(), v.steps, v.population_layout);
      },
      s.fluid);
  s.X = v.X;
  s.t_star = v.t_star;
}

}  // namespace rbcx::sim
