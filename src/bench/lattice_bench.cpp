#include "bench/lattice_bench.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "lattice/lattice.hpp"

namespace rbcx::perf {

namespace {
template <class T>
LatticeBenchResult run(const LatticeBenchConfig& cfg, const StreamResult& triad) {
  lattice::Params p;
  p.nx = p.ny = p.nz = cfg.size;
  p.tau = 0.8;
  p.collision = lattice::Collision::trt;
  p.wall_speed = 0.02;
  p.force_field = cfg.force_field;
  p.threads = cfg.threads;
  lattice::Lattice<T> lat(p);
  lat.init_shear();
  if (cfg.force_field) lat.set_uniform_force(1e-6, 0.0, 0.0);
  lat.run(2);  // warm-up: page faults and both parities once
  // The roofline with the kernel's pattern: the 19 arrays of the lattice's own layout and type,
  // and the force field's 3 read beside them when it is on.
  const int force_arrays = cfg.force_field ? 3 : 0;
  const InPlaceResult ref = in_place_streams<T>(cfg.threads, lat.state_size() / lattice::d3q19::Q, lat.row_pitch(),
                                                static_cast<std::size_t>(cfg.size) * cfg.size, force_arrays);

  using clock = std::chrono::steady_clock;
  long steps = 0;
  const auto t0 = clock::now();
  double elapsed = 0.0, best_pair = 1e30;
  // Pairs of steps, so even and odd sweeps are measured equally often. Each pair is one trial;
  // the rate of the best one is compared with the in-place reference's best trial (STREAM's own
  // estimator), so both sides of the ratio see the machine at its least disturbed. The mean is
  // reported too.
  while (elapsed < cfg.seconds || steps < 4) {
    const auto a = clock::now();
    lat.run(2);
    const auto b = clock::now();
    steps += 2;
    best_pair = std::min(best_pair, std::chrono::duration<double>(b - a).count());
    elapsed = std::chrono::duration<double>(b - t0).count();
  }
  LatticeBenchResult r;
  r.config = cfg;
  r.steps = steps;
  r.seconds = elapsed;
  const double cells = static_cast<double>(lat.cells());
  r.mlups = cells * 2.0 / best_pair * 1e-6;
  r.mlups_mean = cells * static_cast<double>(steps) / elapsed * 1e-6;
  r.bytes_per_update = static_cast<double>(lat.bytes_per_update());
  // Counted as the reference counts its own traffic: 19 loads + 19 stores (+ 3 force loads).
  r.roofline_bytes = (2.0 * lattice::d3q19::Q + force_arrays) * sizeof(T);
  r.bandwidth = r.mlups * 1e6 * r.roofline_bytes;
  r.in_place = ref;
  r.roofline_fraction = r.bandwidth / ref.bytes_per_second;
  r.roofline_fraction_mean = r.mlups_mean * 1e6 * r.roofline_bytes / ref.bytes_per_second;
  r.row_pitch_per_cells = static_cast<double>(lat.row_pitch()) / cfg.size;
  r.traffic_fraction = r.roofline_fraction * r.row_pitch_per_cells;
  r.stream_bandwidth = triad.bytes_per_second;
  r.stream_write_allocate_bandwidth = triad.write_allocate_bytes_per_second;
  r.triad_fraction = triad.bytes_per_second > 0 ? r.bandwidth / triad.bytes_per_second : 0.0;
  return r;
}
}  // namespace

LatticeBenchResult bench_lattice(const LatticeBenchConfig& cfg, const StreamResult& triad) {
  if (cfg.precision == "double") return run<double>(cfg, triad);
  if (cfg.precision == "float") return run<float>(cfg, triad);
  throw std::invalid_argument("bench lattice: precision must be \"double\" or \"float\", got \"" +
                              cfg.precision + "\"");
}

}  // namespace rbcx::perf
