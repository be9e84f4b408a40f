#include "bench/stream.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <new>

namespace rbcx::perf {

StreamResult stream_triad(int threads, std::size_t n, int trials) {
  auto alloc = [n] {
    void* p = std::aligned_alloc(64, (n * sizeof(double) + 63) / 64 * 64);
    if (!p) throw std::bad_alloc();
    return std::unique_ptr<double[], decltype(&std::free)>(static_cast<double*>(p), &std::free);
  };
  auto a = alloc(), b = alloc(), c = alloc();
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
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
  }
  // Keep the result observable so the loop is not removed.
  volatile double sink = A[N / 2];
  (void)sink;
  return {24.0 * static_cast<double>(n) / best, n, threads};
}

}  // namespace rbcx::perf
