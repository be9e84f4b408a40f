#pragma once
// The bandwidths a memory-bound kernel is held to, each named by its access pattern, so that a
// ratio compares like with like (issue 19):
//   triad     a[i] = b[i] + s c[i] (McCalpin's STREAM): counted as STREAM counts it, 24 bytes per
//             element, and with the write-allocate read of a[] that a store miss costs, 32 bytes;
//   in place  a_q[i] = s a_q[i] + c over the 19 arrays of the lattice's populations, its layout:
//             every element read once and written once, no write-allocate (the line is already
//             in cache when it is written), 2 x element size bytes per element. This is the AA
//             sweep's own pattern: 19 loads and 19 stores of the same lines per cell; with the
//             body-force field on, 3 more arrays of the same layout are read beside them (the
//             force's components), element size bytes each, as the sweep reads them.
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
  double bytes_per_second;     // (2 streams + read_streams) x element_bytes x rows x row per
                               // trial, best trial
  int streams;                 // arrays updated side by side (19)
  int read_streams;            // arrays only read beside them (3 with a force field, else 0)
  int prefetch_lines;          // the fastest variant's software prefetch distance (0: none)
  std::size_t elements;        // per array: the lattice's stride, padding included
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
// the block: with few arrays active at once that is another pattern.) read_streams more arrays
// of the same layout, in their own allocation as the lattice's force field, are read in the same
// body (3 for a forced sweep). The best trial of three variants counts: no software prefetch,
// and prefetch 4 and 8 cache lines ahead in every array (as the sweep prefetches).
template <class T>
InPlaceResult in_place_streams(int threads, std::size_t stride, std::size_t row, std::size_t rows, int read_streams,
                               int trials = 5);

}  // namespace rbcx::perf
