// Membrane force evaluation per term, in nanoseconds per node, at the levels a run uses.
#include <benchmark/benchmark.h>

#include "membrane/membrane.hpp"
#include "membrane/shapes.hpp"

namespace {
using namespace rbcx::membrane;

Points deformed(const Cell& c) {
  Points x = c.mesh.nodes;
  x.row(0) += 0.1 * x.row(1);  // a sheared cell
  return x;
}

template <class Setup>
void run(benchmark::State& state, Setup&& setup) {
  CellSpec s;
  s.level = static_cast<int>(state.range(0));
  const Cell c = make_cell(s);
  const Points x = deformed(c);
  MembraneParams p = setup();
  const Membrane m(c.mesh, p);
  Points f;
  for (auto _ : state) {
    EnergyBudget e = m.forces(x, f);
    benchmark::DoNotOptimize(e);
  }
  state.counters["ns_per_node"] =
      benchmark::Counter(static_cast<double>(c.mesh.size()) * state.iterations() * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Skalak(benchmark::State& st) { run(st, [] { return MembraneParams{Skalak{1.0, 10.0}}; }); }
void BM_SkalakBending(benchmark::State& st) {
  run(st, [] {
    MembraneParams p{Skalak{1.0, 10.0}};
    p.kappa = 0.01;
    return p;
  });
}
void BM_AllTerms(benchmark::State& st) {
  run(st, [] {
    MembraneParams p{Skalak{1.0, 10.0}};
    p.kappa = 0.01;
    p.k_area = 1.0;
    p.k_local_area = 1.0;
    p.k_volume = 1.0;
    return p;
  });
}
BENCHMARK(BM_Skalak)->DenseRange(3, 5)->UseRealTime();
BENCHMARK(BM_SkalakBending)->DenseRange(3, 5)->UseRealTime();
BENCHMARK(BM_AllTerms)->DenseRange(3, 5)->UseRealTime();
}  // namespace

BENCHMARK_MAIN();
