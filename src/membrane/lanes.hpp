#pragma once
// Four elements at once for the membrane's element loops, with GCC's vector extensions (AVX2
// under the project's -march=x86-64-v3): GCC does not vectorise these loops itself (indexed
// loads of the corners; with them the cost model declines), so they are written once as
// templates on the value type and run on `Lanes` for blocks of four elements and on double for
// the rest. Each lane computes exactly what the double version computes.
#include <cmath>

namespace rbcx::membrane {

using Lanes = double __attribute__((vector_size(32)));
inline constexpr int lane_count = 4;

inline double lane_sqrt(double v) { return std::sqrt(v); }
inline Lanes lane_sqrt(Lanes v) { return Lanes{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])}; }

// v[l] for lane l of a Lanes, v itself for a double.
inline double& lane(double& v, int) { return v; }
inline double& lane(Lanes& v, int l) { return reinterpret_cast<double*>(&v)[l]; }

}  // namespace rbcx::membrane
