#include "bench/stream.hpp"

#include <omp.h>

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
InPlaceResult in_place_streams(int threads, int streams, std::size_t n, int trials) {
  auto data = aligned_array<T>(static_cast<std::size_t>(streams) * n);
  T* base = data.get();
  // Blocks of 1024 values (8 or 4 KiB, a few rows of x) of every stream in turn, as the sweep
  // walks its rows through all 19 populations at once.
  constexpr long block = 1024;
  const long N = static_cast<long>(n), blocks = (N + block - 1) / block;
  auto sweep = [&](T s, T c) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long k = 0; k < blocks; ++k) {
      const long i0 = k * block, i1 = std::min(N, i0 + block);
      for (int q = 0; q < streams; ++q) {
        T* a = base + static_cast<long>(q) * N;
#pragma GCC ivdep
        for (long i = i0; i < i1; ++i) a[i] = s * a[i] + c;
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
  volatile T sink = base[N / 2];
  (void)sink;
  const double bytes = 2.0 * sizeof(T) * static_cast<double>(streams) * static_cast<double>(n);
  return {bytes / best, streams, n, sizeof(T), threads};
}

template InPlaceResult in_place_streams<double>(int, int, std::size_t, int);
template InPlaceResult in_place_streams<float>(int, int, std::size_t, int);

}  // namespace rbcx::perf
