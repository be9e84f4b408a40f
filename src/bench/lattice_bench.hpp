#pragma once
// Throughput of the lattice step against the memory roofline.
#include <string>
#include <vector>

namespace rbcx::perf {

struct LatticeBenchConfig {
  int size = 64;                  // cells per edge of the cubic box
  int threads = 1;
  std::string precision = "double";  // "double" or "float"
  bool force_field = true;        // the IBM coupling always carries a force field
  double seconds = 1.0;           // minimum measured time per configuration
};

struct LatticeBenchResult {
  LatticeBenchConfig config;
  long steps = 0;
  double seconds = 0.0;
  double mlups = 0.0;              // million lattice-cell updates per second, best step pair
  double mlups_mean = 0.0;         // the same over the whole measured time
  double bytes_per_update = 0.0;   // what this kernel moves per cell (populations + force)
  double roofline_bytes = 0.0;     // the least any D3Q19 update needs: 19 loads + 19 stores
  double bandwidth = 0.0;          // mlups * roofline_bytes, bytes/s
  double stream_bandwidth = 0.0;   // triad bandwidth with the same thread count
  double roofline_fraction = 0.0;  // bandwidth / stream_bandwidth (best against best)
  double roofline_fraction_mean = 0.0;  // from mlups_mean
};

// Runs a sheared, forced box of the given size for at least config.seconds and reports.
LatticeBenchResult bench_lattice(const LatticeBenchConfig& config, double stream_bandwidth);

}  // namespace rbcx::perf
