#pragma once
// Time of one coupled step, split into its parts, for the mesh levels with their matching
// lattices (the seed's Table 1, extended), against the bare lattice of the same box.
#include <string>
#include <vector>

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
  double step_ms = 0;         // sum of the parts
  double bare_lattice_ms = 0; // the same box with nothing but the fluid
  double non_lattice_fraction = 0;
  double membrane_share = 0;  // membrane_ms / bare_lattice_ms (issue 3's aim: under 5%)
};

// level: 2..5; the scene defaults otherwise (biconcave, G = 0.2, matched resolution, box 10 R).
StepBenchResult bench_step(int level, StepTerms terms, double seconds);

}  // namespace rbcx::perf
