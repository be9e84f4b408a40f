#pragma once
// Time of one coupled step, split into its parts, for the mesh levels with their matching
// lattices (the seed's Table 1, extended), against the bare lattice of the same box.
#include <string>
#include <utility>
#include <vector>

#include "sim/simulation.hpp"

namespace rbcx::perf {

// The membrane terms of a row: the elastic law alone, with bending, or everything an RBC scene
// can switch on (Skalak, bending, global area and volume penalties).
enum class StepTerms { skalak, skalak_bending, all };
const char* step_terms_name(StepTerms t);  // "skalak", "skalak+bending", "skalak+bending+area+volume"

struct StepBenchResult {
  int level = 0, nodes = 0, n = 0;  // mesh level, membrane nodes, lattice cells per edge
  StepTerms terms = StepTerms::skalak;
  bool bending() const { return terms != StepTerms::skalak; }
  long steps = 0;
  double membrane_ms = 0, spread_ms = 0, interpolate_ms = 0, move_ms = 0, lattice_ms = 0;
  double diagnostics_ms = 0;  // one call of Simulation::diagnostics (per output, not per step)
  double step_ms = 0;         // wall clock per step (the parts add up to more when overlapped)
  double bare_lattice_ms = 0; // the same box with nothing but the fluid
  // The coupled step's own lattice step alone (the same force field, forced rows and kept
  // velocity; nothing beside it): what the fluid costs in this step.
  double lattice_alone_ms = 0;
  // (step_ms - lattice_alone_ms) / step_ms: the share of the step that is not the fluid's,
  // "others" (issue 19's goal: <= 10% at level 3).
  double non_lattice_fraction = 0;
  // The three schedules of the step (Simulation::Schedule), timed in turn; step_ms and the
  // parts are the fastest one's, as a run keeps it.
  bool overlapped = false;        // the fastest has the forces beside the unforced rows (overlapped or pipelined)
  std::string schedule = "in_sequence";  // which: "in_sequence", "overlapped" or "pipelined"
  double in_sequence_step_ms = 0; // the stages one after the other
  double overlapped_step_ms = 0;  // the forces beside the unforced rows, then all forced rows (0: one thread)
  double pipelined_step_ms = 0;   // the whole coupled chain on one thread beside the unforced rows (0: one thread)
  double membrane_share = 0;  // membrane_ms / bare_lattice_ms (issue 3's aim: under 5%)
  // ms per step of each stage of the compiled step, by name, in step order (sim/pipeline.hpp).
  std::vector<std::pair<std::string, double>> stages_ms;
};

// level: 2..5; the scene defaults otherwise (biconcave, G = 0.2, box 10 R). radius: R in lattice
// spacings; 0 matches the lattice to the mesh (mean edge = dx).
StepBenchResult bench_step(int level, StepTerms terms, double seconds, double radius = 0.0);
// The same for any setup (a scene's, `rbcx bench step --scene`): its own stages and terms.
StepBenchResult bench_setup(const sim::RunSetup& setup, double seconds);

// The seed's Table 1 (seconds per iteration, Core-i7 2.4 GHz; its lattice is not stated): 162,
// 642, 2562 and 10242 nodes, levels 2 to 5.
inline constexpr double seed_table1_ms[4] = {28.0, 32.0, 40.0, 80.0};
// The fixed lattice the Table 1 comparison also runs every mesh on: R = 8 dx, 80^3 in the 10 R box
// (the capsule validations' resolution).
inline constexpr double table1_fixed_radius = 8.0;

}  // namespace rbcx::perf
