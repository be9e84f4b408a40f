#pragma once
// A scene: the TOML file that says what to simulate, in the seed's dimensionless groups.
// Parsed once, validated, then immutable. Every key has a default; unknown keys are errors.
//
//   [cell]    shape = "biconcave" | "sphere" | "spheroid", aspect, law = "skalak" | "neo-hookean",
//             force_area = "reference" | "deformed" (the area that weights the elastic forces;
//             "deformed" only to compare with codes that do so, membrane/elastic.hpp),
//             C, bending (kappa / (Es R^2)), bending_model = "helfrich" | "dihedral",
//             spontaneous_curvature (c0 R, energy kappa/2 int (2H - c0)^2), area_modulus (kS / Es, global area penalty, or "auto": what
//             `rbcx check` recommends for the scene's G),
//             volume_modulus (kV R / Es, global volume penalty), mesh_level, theta0_deg,
//             y0 (start off the centre plane towards the top wall, in R)
//   [flow]    G, Re (a number or "auto")
//   [domain]  box (edge in R), resolution (R in lattice units, or "match": mean mesh edge = 1),
//             kernel = "2-point" | "3-point" | "4-point", collision = "bgk" | "trt", tau,
//             precision = "double" | "single" (the populations and force field)
//   [run]     t_end, output_every, snapshot_every (all in t*), checkpoint_every (wall-clock
//             minutes between checkpoints while running; 0: only when the run stops)
//   [effects] disable = [ ... ]   (names in sim/effects.hpp)
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/effects.hpp"
#include "sim/simulation.hpp"

namespace rbcx::scene {

struct Scene {
  // [cell]
  std::string shape = "biconcave";
  double aspect = 0.5;
  std::string law = "skalak";
  std::string force_area = "reference";  // membrane/elastic.hpp, ForceArea
  double C = 10.0;  // the seed does not state C; 10 keeps RBC area changes to a few percent
  double bending = 0.0;
  std::string bending_model = "helfrich";  // membrane/bending.hpp
  double spontaneous_curvature = 0.0;      // c0 R (a sphere's own: 2)
  // Global penalties (reference notes 6.3), off by default as in the seed: E = kS dA^2 / (2 A0)
  // with kS = area_modulus Es, and E = kV dV^2 / (2 V0) with kV = volume_modulus Es / R.
  double area_modulus = 0.0;     // the value used: given, or chosen by "auto" (see resolve)
  bool area_modulus_auto = false;
  double volume_modulus = 0.0;
  int mesh_level = 4;
  double theta0_deg = 45.0;
  double y0 = 0.0;  // the cell's start above the centre plane, in R (a cell near a wall)
  // [flow]
  double G = 0.2;
  bool Re_auto = true;
  double Re = 0.1;  // the value used: given, or chosen by "auto" (see resolve_re)
  // [domain]
  double box = 10.0;
  bool resolution_match = true;
  double resolution = 0.0;  // R in lattice spacings (resolved when "match")
  std::string kernel = "4-point";
  std::string collision = "trt";
  double tau = 1.0;
  std::string precision = "double";
  // [run]
  double t_end = 10.0;
  double output_every = 0.05;
  double snapshot_every = 0.5;
  double checkpoint_every = 5.0;  // wall-clock minutes, not t*: what a killed run can lose
  // [effects]
  std::vector<std::string> disable;

  std::string source = "<scene>";  // file name, for messages
  sim::EffectSet effects;          // derived from the content, minus `disable`
  std::vector<std::string> warnings;
};

// A scene error: file, line and key, and what is allowed.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses TOML text; `overrides` are "dotted.key=value" (value in TOML syntax, or a bare word
// taken as a string). Throws SceneError.
Scene parse(const std::string& text, const std::string& source, const std::vector<std::string>& overrides = {});
Scene load(const std::string& path, const std::vector<std::string>& overrides = {});

// Typed changes of a resolved scene (the live session's commands): the key checked as the file's
// would be, then only what depends on it re-derived. No file and no TOML are involved, and a
// mesh is built only when the geometry changes (mesh level). Throw SceneError naming the key
// and what is allowed.
Scene with_G(const Scene& s, double G);
Scene with_Re(const Scene& s, double Re);  // Re <= 0: "auto"
Scene with_bending(const Scene& s, double bending);
Scene with_effect(const Scene& s, const std::string& effect, bool on);
Scene with_theta0(const Scene& s, double theta0_deg);
Scene with_mesh_level(const Scene& s, int level);
Scene with_kernel(const Scene& s, const std::string& kernel);

// The fully resolved scene as TOML (every key, with the values used), for results files.
std::string to_toml(const Scene& s);

// Ceiling of "auto" Reynolds numbers, and the explicit-coupling bound it respects.
inline constexpr double re_auto_ceiling = 0.1;
inline constexpr double max_membrane_stability = 0.5;

// The simulation setup in the solver's terms.
sim::RunSetup run_setup(const Scene& s);

}  // namespace rbcx::scene
