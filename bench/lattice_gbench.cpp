// Google Benchmark view of the lattice step: MLUPS and the fraction of the STREAM triad
// bandwidth (measured in this same run) that 19 loads + 19 stores per cell reach.
#include <benchmark/benchmark.h>

#include <map>

#include "bench/stream.hpp"
#include "lattice/lattice.hpp"

namespace {

double triad(int threads) {
  static std::map<int, double> cache;
  auto it = cache.find(threads);
  if (it == cache.end()) it = cache.emplace(threads, rbcx::perf::stream_triad(threads).bytes_per_second).first;
  return it->second;
}

template <class T>
void BM_LatticeStep(benchmark::State& state) {
  using namespace rbcx::lattice;
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const double stream = triad(threads);
  Params p;
  p.nx = p.ny = p.nz = n;
  p.tau = 0.8;
  p.collision = Collision::trt;
  p.wall_speed = 0.02;
  p.force_field = true;
  p.threads = threads;
  Lattice<T> lat(p);
  lat.init_shear();
  lat.set_uniform_force(1e-6, 0.0, 0.0);
  lat.run(2);
  for (auto _ : state) lat.run(2);
  const double updates = 2.0 * static_cast<double>(lat.cells()) * state.iterations();
  state.counters["MLUPS"] = benchmark::Counter(updates * 1e-6, benchmark::Counter::kIsRate);
  state.counters["roofline_fraction"] =
      benchmark::Counter(updates * 2.0 * d3q19::Q * sizeof(T) / stream, benchmark::Counter::kIsRate);
}

BENCHMARK_TEMPLATE(BM_LatticeStep, double)->ArgsProduct({{64, 128}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_LatticeStep, float)->ArgsProduct({{64, 128}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
