#include "bench/lattice_bench.hpp"

#include <chrono>
#include <stdexcept>

#include "lattice/lattice.hpp"

namespace rbcx::perf {

namespace {
template <class T>
LatticeBenchResult run(const LatticeBenchConfig& cfg, double stream_bw) {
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

  using clock = std::chrono::steady_clock;
  long steps = 0;
  const auto t0 = clock::now();
  double elapsed = 0.0;
  // Pairs of steps, so even and odd sweeps are measured equally often.
  while (elapsed < cfg.seconds) {
    lat.run(2);
    steps += 2;
    elapsed = std::chrono::duration<double>(clock::now() - t0).count();
  }
  LatticeBenchResult r;
  r.config = cfg;
  r.steps = steps;
  r.seconds = elapsed;
  r.mlups = static_cast<double>(lat.cells()) * steps / elapsed * 1e-6;
  r.bytes_per_update = static_cast<double>(lat.bytes_per_update());
  r.roofline_bytes = 2.0 * lattice::d3q19::Q * sizeof(T);
  r.bandwidth = r.mlups * 1e6 * r.roofline_bytes;
  r.stream_bandwidth = stream_bw;
  r.roofline_fraction = stream_bw > 0 ? r.bandwidth / stream_bw : 0.0;
  return r;
}
}  // namespace

LatticeBenchResult bench_lattice(const LatticeBenchConfig& cfg, double stream_bw) {
  if (cfg.precision == "double") return run<double>(cfg, stream_bw);
  if (cfg.precision == "float") return run<float>(cfg, stream_bw);
  throw std::invalid_argument("bench lattice: precision must be \"double\" or \"float\", got \"" +
                              cfg.precision + "\"");
}

}  // namespace rbcx::perf
