#include "bench/stream.hpp"

#include <omp.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <new>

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

template <class T>
InPlaceResult in_place_streams(int threads, std::size_t stride, std::size_t row, std::size_t rows, int trials) {
  constexpr int Q = 19;
  constexpr std::size_t huge = std::size_t(2) << 20;
  const std::size_t bytes = (Q * stride * sizeof(T) + huge - 1) / huge * huge;
  void* mem = std::aligned_alloc(huge, bytes);
  if (!mem) throw std::bad_alloc();
  madvise(mem, bytes, MADV_HUGEPAGE);  // as the lattice's buffers (advice only)
  const std::unique_ptr<T[], decltype(&std::free)> data(static_cast<T*>(mem), &std::free);
  T* const base = data.get();
  const long R = static_cast<long>(rows), W = static_cast<long>(row);
  auto sweep = [&](T s, T c) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long r = 0; r < R; ++r) {
      T* __restrict p[Q];
      for (int q = 0; q < Q; ++q) p[q] = base + static_cast<std::size_t>(q) * stride + static_cast<std::size_t>(r * W);
#pragma GCC ivdep
      for (long i = 0; i < W; ++i) {
#pragma GCC unroll 19
        for (int q = 0; q < Q; ++q) p[q][i] = s * p[q][i] + c;
      }
    }
  };
  sweep(T(0), T(1));  // first touch, by the same schedule
  double best = 1e30;
  for (int t = 0; t < trials; ++t) {
    const auto t0 = std::chrono::steady_clock::now();
    sweep(T(0.5), T(0.5));  // stays at 1: no denormals, nothing the compiler can drop
    best = std::min(best, seconds_since(t0));
  }
  volatile T sink = base[stride / 2];
  (void)sink;
  const double moved = 2.0 * sizeof(T) * Q * static_cast<double>(rows) * static_cast<double>(row);
  return {moved / best, Q, stride, row, rows, sizeof(T), threads};
}

template InPlaceResult in_place_streams<double>(int, std::size_t, std::size_t, std::size_t, int);
template InPlaceResult in_place_streams<float>(int, std::size_t, std::size_t, std::size_t, int);

}  // namespace rbcx::perf
