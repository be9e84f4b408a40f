#pragma once
// The bandwidths a memory-bound kernel is held to, each named by its access pattern, so that a
// ratio compares like with like (issue 19):
//   triad     a[i] = b[i] + s c[i] (McCalpin's STREAM): counted as STREAM counts it, 24 bytes per
//             element, and with the write-allocate read of a[] that a store miss costs, 32 bytes;
//   in place  a_q[i] = s a_q[i] + c over the 19 arrays of the lattice's populations, its layout:
//             every element read once and written once, no write-allocate (the line is already
//             in cache when it is written), 2 x element size bytes per element. This is the AA
//             sweep's own pattern: 19 loads and 19 stores of the same lines per cell.
#include <cstddef>

namespace rbcx::perf {

struct StreamResult {
  double bytes_per_second;                 // STREAM convention: 24 bytes per element, best trial
  double write_allocate_bytes_per_second;  // the same trial counted as 32 bytes per element
  std::size_t elements;
  int threads;
};

// Arrays of `elements` doubles each (default: 3 x 256 MiB, far beyond any cache here).
StreamResult stream_triad(int threads, std::size_t elements = std::size_t(1) << 25, int trials = 5);

// What an in-place reference measured: its pattern and the bandwidth of its best trial.
struct InPlaceResult {
  double bytes_per_second;     // 2 x element_bytes x streams x rows x row per trial, best trial
  int streams;                 // arrays updated side by side (19)
  std::size_t elements;        // per array: the lattice's stride, ghosts and padding included
  std::size_t row;             // elements per row (the lattice's row pitch)
  std::size_t rows;            // rows per array (ny nz)
  std::size_t element_bytes;   // 8 (double) or 4 (float)
  int threads;
};

// In-place update of the 19 population arrays of a lattice's layout (arrays `stride` elements
// apart, `rows` rows of `row` elements each, allocated as the lattice allocates: 2 MiB-aligned,
// transparent huge pages): rows shared among threads by a static schedule, and along each row
// one loop whose body updates all 19 arrays, as the sweep loads all 19 populations of a vector
// of cells. (One array after the other, a block at a time, measured 30-85 GB/s here depending on
// the block: with few arrays active at once that is another pattern.)
template <class T>
InPlaceResult in_place_streams(int threads, std::size_t stride, std::size_t row, std::size_t rows, int trials = 5);

}  // namespace rbcx::perf
