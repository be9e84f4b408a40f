#pragma once
// Whether a scene is inside the method's validity: every warning `rbcx check`, `run`, `play`
// and `study` print, from one place, with its threshold named here. Each warning names the key
// to change and a value that would do.
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace rbcx::scene {

// Thresholds of the warnings (the explicit-coupling bound is max_membrane_stability, scene.hpp).
inline constexpr double max_wall_mach = 0.1;        // compressibility error ~ Ma^2
inline constexpr double min_tau = 0.55;             // BGK/TRT near 1/2: under-resolved viscosity
inline constexpr double min_mean_edge = 0.5;        // mesh edge / dx: shorter wastes nodes,
inline constexpr double max_mean_edge = 2.0;        //   longer lets the fluid leak through
inline constexpr double min_quantitative_R = 6.0;   // lattice spacings per R (kernel widening)
inline constexpr double kernel_widening_dx = 0.5;   // the IB kernel widens the cell by ~dx/2
inline constexpr double area_load_factor = 1.7;     // area change ~ 1.7 G Es / Ks (measured)
inline constexpr double max_area_change = 0.02;     // what an RBC membrane allows
inline constexpr double area_modulus_per_G = 170;   // area penalty that holds it to ~1%
inline constexpr double fold_G = 0.1;               // tank-treading RBCs fold without bending
inline constexpr double fold_t_end = 15;            //   once they run past t* ~ 16

// The scene's parse warnings followed by the validity warnings, in a fixed order.
std::vector<std::string> warnings(const Scene& s);

}  // namespace rbcx::scene
