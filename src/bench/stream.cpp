#include "bench/stream.hpp"

#include <omp.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <new>
#include <stdexcept>

namespace rbcx::perf {

namespace {
template <class T>
std::unique_ptr<T[], decltype(&std::free)> aligned_array(std::size_t n) {
  void* p = std::aligned_alloc(64, (n * sizeof(T) + 63) / 64 * 64);
  if (!p) throw std::bad_alloc();
  return {static_cast<T*>(p), &std::free};
}
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

StreamResult stream_triad(int threads, std::size_t n, int trials) {
  auto a = aligned_array<double>(n), b = aligned_array<double>(n), c = aligned_array<double>(n);
  double* A = a.get();
  const double* B = b.get();
  const double* C = c.get();
  const long N = static_cast<long>(n);
  // First touch with the same static schedule as the triad itself.
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < N; ++i) {
    A[i] = 0.0;
    b[i] = 1.0;
    c[i] = 2.0;
  }
  const double s = 3.0;
  double best = 1e30;
  for (int t = 0; t < trials; ++t) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long i = 0; i < N; ++i) A[i] = B[i] + s * C[i];
    best = std::min(best, seconds_since(t0));
  }
  // Keep the result observable so the loop is not removed.
  volatile double sink = A[N / 2];
  (void)sink;
  const double elements = static_cast<double>(n);
  return {24.0 * elements / best, 32.0 * elements / best, n, threads};
}

namespace {
// 2 MiB-aligned, marked for transparent huge pages, as the lattice's buffers (advice only).
template <class T>
std::unique_ptr<T[], decltype(&std::free)> huge_array(std::size_t n) {
  constexpr std::size_t huge = std::size_t(2) << 20;
  const std::size_t bytes = std::max<std::size_t>((n * sizeof(T) + huge - 1) / huge * huge, huge);
  void* mem = std::aligned_alloc(huge, bytes);
  if (!mem) throw std::bad_alloc();
  madvise(mem, bytes, MADV_HUGEPAGE);
  return {static_cast<T*>(mem), &std::free};
}

// One sweep of the rows with R arrays read beside the 19 updated ones, a cache line of each at
// a time, with software prefetch PF lines ahead in every array (0: none); R and PF fixed at
// compile time so the loop body is as plain as the kernel's. Rows are whole lines (the
// lattice's pitch).
template <class T, int R, int PF>
void in_place_sweep(int threads, T* base, const T* extra, std::size_t stride, long rows, long row, T s, T c) {
  constexpr int Q = 19;
  constexpr long line = 64 / sizeof(T);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long r = 0; r < rows; ++r) {
    T* __restrict p[Q];
    const T* __restrict e[R > 0 ? R : 1];
    for (int q = 0; q < Q; ++q) p[q] = base + static_cast<std::size_t>(q) * stride + static_cast<std::size_t>(r * row);
    for (int q = 0; q < R; ++q) e[q] = extra + static_cast<std::size_t>(q) * stride + static_cast<std::size_t>(r * row);
    for (long i0 = 0; i0 < row; i0 += line) {
      if constexpr (PF > 0) {
#pragma GCC unroll 19
        for (int q = 0; q < Q; ++q) __builtin_prefetch(p[q] + i0 + PF * line, 1, 3);
#pragma GCC unroll 3
        for (int q = 0; q < R; ++q) __builtin_prefetch(e[q] + i0 + PF * line, 0, 3);
      }
#pragma GCC ivdep
      for (long i = i0; i < i0 + line; ++i) {
        T add = c;
        if constexpr (R > 0) {
#pragma GCC unroll 3
          for (int q = 0; q < R; ++q) add += e[q][i];  // the read arrays hold 0: values stay put
        }
#pragma GCC unroll 19
        for (int q = 0; q < Q; ++q) p[q][i] = s * p[q][i] + add;
      }
    }
  }
}

template <class T, int R>
void in_place_sweep(int prefetch, int threads, T* base, const T* extra, std::size_t stride, long rows, long row, T s,
                    T c) {
  if (prefetch == 0) in_place_sweep<T, R, 0>(threads, base, extra, stride, rows, row, s, c);
  else if (prefetch == 4) in_place_sweep<T, R, 4>(threads, base, extra, stride, rows, row, s, c);
  else in_place_sweep<T, R, 8>(threads, base, extra, stride, rows, row, s, c);
}
}  // namespace

template <class T>
InPlaceResult in_place_streams(int threads, std::size_t stride, std::size_t row, std::size_t rows, int read_streams,
                               int trials) {
  constexpr int Q = 19;
  if (read_streams != 0 && read_streams != 3)
    throw std::invalid_argument("in_place_streams: read_streams must be 0 or 3 (the force field's components)");
  const auto data = huge_array<T>(Q * stride);
  const auto extra = huge_array<T>(static_cast<std::size_t>(read_streams) * stride);
  T* const base = data.get();
  const long R = static_cast<long>(rows), W = static_cast<long>(row);
  if (row % (64 / sizeof(T)) != 0) throw std::invalid_argument("in_place_streams: rows must be whole cache lines");
  auto sweep = [&](int prefetch, T s, T c) {
    if (read_streams == 3) in_place_sweep<T, 3>(prefetch, threads, base, extra.get(), stride, R, W, s, c);
    else in_place_sweep<T, 0>(prefetch, threads, base, nullptr, stride, R, W, s, c);
  };
  // First touch by the same schedule.
  if (read_streams > 0) {
    T* const e = extra.get();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long r = 0; r < R; ++r)
      for (int q = 0; q < read_streams; ++q)
        std::fill_n(e + static_cast<std::size_t>(q) * stride + static_cast<std::size_t>(r * W), W, T(0));
  }
  sweep(0, T(0), T(1));
  // The roofline is the fastest this pattern moves: plain, and with software prefetch 4 and 8
  // lines ahead (the sweep prefetches 8; here prefetch raised this reference from about 75 to
  // about 100 GB/s), trials interleaved so each variant sees the same machine.
  double best = 1e30;
  int best_prefetch = 0;
  for (int t = 0; t < trials; ++t)
    for (int prefetch : {0, 4, 8}) {
      const auto t0 = std::chrono::steady_clock::now();
      sweep(prefetch, T(0.5), T(0.5));  // stays at 1: no denormals, nothing the compiler can drop
      const double dt = seconds_since(t0);
      if (dt < best) {
        best = dt;
        best_prefetch = prefetch;
      }
    }
  volatile T sink = base[stride / 2];
  (void)sink;
  const double moved =
      (2.0 * Q + read_streams) * sizeof(T) * static_cast<double>(rows) * static_cast<double>(row);
  return {moved / best, Q, read_streams, best_prefetch, stride, row, rows, sizeof(T), threads};
}

template InPlaceResult in_place_streams<double>(int, std::size_t, std::size_t, std::size_t, int, int);
template InPlaceResult in_place_streams<float>(int, std::size_t, std::size_t, std::size_t, int, int);

}  // namespace rbcx::perf
