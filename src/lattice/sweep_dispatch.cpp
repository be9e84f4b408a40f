#include <cstdlib>
#include <cstring>

#include "lattice/sweep.hpp"

namespace rbcx::lattice {

namespace {
// Decided once: the CPU does not change under a running process.
bool use_avx512() {
  static const bool yes = [] {
    const char* forced = std::getenv("RBCX_ISA");
    if (forced && !std::strcmp(forced, "avx2")) return false;
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
           __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  }();
  return yes;
}
}  // namespace

const char* sweep_isa() { return use_avx512() ? "avx512" : "avx2"; }

template <class T>
void sweep(const SweepArgs<T>& a) {
  if (use_avx512())
    sweep_avx512::run(a);
  else
    sweep_avx2::run(a);
}

template void sweep<double>(const SweepArgs<double>&);
template void sweep<float>(const SweepArgs<float>&);

}  // namespace rbcx::lattice
