#pragma once
// STREAM triad a[i] = b[i] + s c[i] (McCalpin), the bandwidth a memory-bound kernel is held to.
#include <cstddef>

namespace rbcx::perf {

struct StreamResult {
  double bytes_per_second;  // STREAM convention: 24 bytes per element, best of the trials
  std::size_t elements;
  int threads;
};

// Arrays of `elements` doubles each (default: 3 x 256 MiB, far beyond any cache here).
StreamResult stream_triad(int threads, std::size_t elements = std::size_t(1) << 25, int trials = 5);

}  // namespace rbcx::perf
