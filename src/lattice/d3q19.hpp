#pragma once
// D3Q19 velocity set (seed eq. 2) and weights (seed, after eq. 3), in lattice units
// (dx = dt = 1, c = 1, cs^2 = 1/3). Directions come in opposite pairs (2k-1, 2k) so that
// opposite(i) and the TRT pair loops need no table.
#include <array>

namespace rbcx::lattice::d3q19 {

inline constexpr int Q = 19;

// c[i] = (cx, cy, cz); 0 is the rest population.
inline constexpr int c[Q][3] = {
    {0, 0, 0},                                                              // 0
    {1, 0, 0},   {-1, 0, 0},  {0, 1, 0},   {0, -1, 0},  {0, 0, 1},  {0, 0, -1},  // 1-6
    {1, 1, 0},   {-1, -1, 0}, {1, -1, 0},  {-1, 1, 0},                      // 7-10
    {0, 1, 1},   {0, -1, -1}, {0, 1, -1},  {0, -1, 1},                      // 11-14
    {1, 0, 1},   {-1, 0, -1}, {1, 0, -1},  {-1, 0, 1},                      // 15-18
};

inline constexpr double w[Q] = {1.0 / 3.0,  1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0,
                                1.0 / 18.0, 1.0 / 18.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0,
                                1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0,
                                1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0};

inline constexpr double cs2 = 1.0 / 3.0;

constexpr int opposite(int i) { return i == 0 ? 0 : ((i & 1) ? i + 1 : i - 1); }

}  // namespace rbcx::lattice::d3q19
