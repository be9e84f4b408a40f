// Google Benchmark view of the lattice step: MLUPS and the fraction of the roofline (an in-place
// update of 19 streams of the lattice's stride and precision with the force field's 3 read
// beside them, stream.hpp, measured in this same run) that 19 loads + 19 stores + 3 force loads
// per cell reach.
#include <benchmark/benchmark.h>

#include <map>
#include <tuple>

#include "bench/stream.hpp"
#include "lattice/lattice.hpp"

namespace {

// One reference per thread count, size and precision, measured once per process.
template <class T>
double in_place(int threads, const rbcx::lattice::Lattice<T>& lat, int n) {
  static std::map<std::tuple<int, int>, double> cache;
  const auto key = std::make_tuple(threads, n);
  auto it = cache.find(key);
  if (it == cache.end())
    it = cache.emplace(key, rbcx::perf::in_place_streams<T>(threads, lat.state_size() / rbcx::lattice::d3q19::Q,
                                                            lat.row_pitch(), static_cast<std::size_t>(n) * n, 3)
                                .bytes_per_second)
             .first;
  return it->second;
}

template <class T>
void BM_LatticeStep(benchmark::State& state) {
  using namespace rbcx::lattice;
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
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
  const double roofline = in_place<T>(threads, lat, n);
  for (auto _ : state) lat.run(2);
  const double updates = 2.0 * static_cast<double>(lat.cells()) * state.iterations();
  state.counters["MLUPS"] = benchmark::Counter(updates * 1e-6, benchmark::Counter::kIsRate);
  state.counters["roofline_fraction"] =
      benchmark::Counter(updates * (2.0 * d3q19::Q + 3) * sizeof(T) / roofline, benchmark::Counter::kIsRate);
}

BENCHMARK_TEMPLATE(BM_LatticeStep, double)->ArgsProduct({{64, 128}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_LatticeStep, float)->ArgsProduct({{64, 128}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
