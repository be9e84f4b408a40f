// Membrane force evaluation per term, in nanoseconds per node, at the levels a run uses.
// OMP_NUM_THREADS sets the thread count (results do not depend on it).
#include <benchmark/benchmark.h>

#include "membrane/membrane.hpp"
#include "membrane/shapes.hpp"

namespace {
using namespace rbcx::membrane;

// A level-L biconcave cell, sheared a little so every term has work to do.
struct Fixture {
  Cell cell;
  Points x;
  explicit Fixture(int level) {
    CellSpec s;
    s.level = level;
    cell = make_cell(s);
    x = cell.mesh.nodes;
    x.row(0) += 0.1 * x.row(1);
  }
};

template <class Term>
void run(benchmark::State& state, const Fixture& fx, const Term& term) {
  Points f = Points::Zero(3, fx.cell.mesh.size());
  for (auto _ : state) {
    double e = term.add_forces(fx.x, f);
    benchmark::DoNotOptimize(e);
  }
  state.counters["ns_per_node"] = benchmark::Counter(static_cast<double>(fx.cell.mesh.size()) * state.iterations() * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Each term alone, and all at once, through Membrane::forces: what a coupled step calls (the
// one-pass triangle terms and bending on node quads, conversions included). The per-term
// classes (Elasticity, AreaPenalty, VolumePenalty) are the tests' reference, not timed here.
struct Forces {
  Membrane m;
  mutable Points f;
  double add_forces(const Points& x, Points&) const { return m.forces(x, f).total(); }
};
MembraneParams nothing() {
  MembraneParams p;
  p.elastic = false;
  return p;
}
void term(benchmark::State& st, const MembraneParams& p) {
  const Fixture fx(static_cast<int>(st.range(0)));
  run(st, fx, Forces{Membrane(fx.cell.mesh, p), Points()});
}
void BM_Skalak(benchmark::State& st) { term(st, MembraneParams{Skalak{1.0, 10.0}}); }
void BM_NeoHookean(benchmark::State& st) { term(st, MembraneParams{NeoHookean{1.0}}); }
void BM_Bending(benchmark::State& st) {
  MembraneParams p = nothing();
  p.bending.kappa = 0.01;
  term(st, p);
}
void BM_BendingDihedral(benchmark::State& st) {
  MembraneParams p = nothing();
  p.bending = {BendingModel::dihedral, 0.01, 0.0};
  term(st, p);
}
void BM_AreaGlobalAndLocal(benchmark::State& st) {
  MembraneParams p = nothing();
  p.k_area = p.k_local_area = 1.0;
  term(st, p);
}
void BM_Volume(benchmark::State& st) {
  MembraneParams p = nothing();
  p.k_volume = 1.0;
  term(st, p);
}
void BM_AllTerms(benchmark::State& st) {
  MembraneParams p{Skalak{1.0, 10.0}};
  p.bending.kappa = 0.01;
  p.k_area = p.k_local_area = p.k_volume = 1.0;
  term(st, p);
}

BENCHMARK(BM_Skalak)->DenseRange(3, 5)->UseRealTime();
BENCHMARK(BM_NeoHookean)->DenseRange(3, 5)->UseRealTime();
BENCHMARK(BM_Bending)->DenseRange(3, 5)->UseRealTime();
BENCHMARK(BM_BendingDihedral)->DenseRange(3, 5)->UseRealTime();
BENCHMARK(BM_AreaGlobalAndLocal)->DenseRange(3, 5)->UseRealTime();
BENCHMARK(BM_Volume)->DenseRange(3, 5)->UseRealTime();
BENCHMARK(BM_AllTerms)->DenseRange(3, 5)->UseRealTime();
}  // namespace

BENCHMARK_MAIN();
