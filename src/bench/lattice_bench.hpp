#pragma once
// Throughput of the lattice step against the memory roofline.
#include <string>
#include <vector>

#include "bench/stream.hpp"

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
  double roofline_bytes = 0.0;     // the traffic counted: 19 loads + 19 stores, + 3 force loads
                                   // with the force field (= the reference's count per element)
  double bandwidth = 0.0;          // mlups * roofline_bytes, bytes/s
  // The roofline: an in-place update of 19 streams of this lattice's precision and stride with
  // this thread count, and 3 read streams beside them with the force field (stream.hpp),
  // measured in this run right before the kernel, best trial.
  InPlaceResult in_place;
  double roofline_fraction = 0.0;  // bandwidth / in_place.bytes_per_second (best against best)
  double roofline_fraction_mean = 0.0;  // from mlups_mean, against the same reference
  // The lines the sweep really moves per row: the whole row pitch (nx rounded up to whole cache
  // lines; 1 x where nx fills them), over the nx cells it is credited for. traffic_fraction =
  // roofline_fraction x row_pitch_per_cells: the kernel's physical traffic over the same
  // reference (which counts whole rows too).
  double row_pitch_per_cells = 1.0;
  double traffic_fraction = 0.0;
  // The triad next to it (measured by the caller), for comparison only: STREAM's 24 B count and
  // the 32 B one with write-allocate; triad_fraction = bandwidth / the 24 B figure.
  double stream_bandwidth = 0.0;
  double stream_write_allocate_bandwidth = 0.0;
  double triad_fraction = 0.0;
};

// Runs a sheared, forced box of the given size for at least config.seconds and reports, its
// roofline measured with the kernel's own access pattern; `triad` is shown beside it.
LatticeBenchResult bench_lattice(const LatticeBenchConfig& config, const StreamResult& triad);

}  // namespace rbcx::perf
