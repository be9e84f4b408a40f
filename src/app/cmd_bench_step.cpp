// `rbcx bench step`: one coupled step split into its parts, per mesh level and set of terms.
#include <omp.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "app/bench_commands.hpp"
#include "app/commands.hpp"
#include "bench/step_bench.hpp"
#include "scene/scene.hpp"

namespace rbcx::app {

namespace {

const char* step_usage =
    "usage: rbcx bench step [--levels 2,3,4,5] [--seconds S] [--json] [--table1]\n"
    "       rbcx bench step --scene SCENE [--set section.key=value]... [--seconds S] [--json]\n"
    "Times one coupled step of a biconcave cell (G = 0.2) for each mesh level on its matching\n"
    "lattice (mean mesh edge = dx, box 10 R), split into membrane forces, spreading,\n"
    "interpolation, node update and lattice, for three sets of membrane terms (Skalak; with\n"
    "bending; with bending, area and volume penalties), next to the bare lattice of the same box\n"
    "(nothing but the fluid), plus one diagnostics call. \"membr/bare\" is the membrane forces'\n"
    "time over one bare lattice step. The step is timed three ways in turn: \"in seq\", its stages\n"
    "one after the other; \"overlap\" (two or more threads), the membrane forces and spreading on\n"
    "one thread beside the lattice's unforced rows, then the forced rows on all; \"pipe\" (two or\n"
    "more threads), the whole coupled chain (forces, spreading, forced rows, interpolation, move)\n"
    "on one thread beside the unforced rows. \"step ms\" and the parts are the fastest one's, as a\n"
    "run keeps it (beside the lattice, the force stages' times are their thread's and \"lattice\" is\n"
    "the wall clock of the sweep). \"alone\": the same lattice step by\n"
    "itself, timed in turn with them; \"others\": (step - alone) / step, what the coupling adds to\n"
    "the fluid's own step.\n"
    "--table1: the seed's Table 1 side by side: its four meshes (162 to 10242 nodes, Skalak, no\n"
    "bending) on their matched lattices and on one fixed lattice (R = 8, 80^3), ms per iteration\n"
    "beside the seed's 28, 32, 40 and 80 ms.\n"
    "--scene: the step the scene compiles (its mesh, lattice and effects), stage by stage: an\n"
    "effect that is off has no stage (turn one off with --set effects.disable=[\"bending\"]).\n"
    "Every JSON row has \"stages\": ms per step of each stage, by name (sim/pipeline.hpp).\n";

// {"name": ms, ...} of a row's stages.
std::string stages_json(const perf::StepBenchResult& r) {
  std::string j = "{";
  char b[160];
  for (const auto& [name, ms] : r.stages_ms) {
    std::snprintf(b, sizeof b, "%s\"%s\": %.4f", j.size() > 1 ? ", " : "", name.c_str(), ms);
    j += b;
  }
  return j + "}";
}

// One scene's compiled step, stage by stage.
int scene_step(const scene::Scene& sc, double seconds, bool json) {
  const perf::StepBenchResult r = perf::bench_setup(scene::run_setup(sc), seconds);
  if (json) {
    std::printf("[\n  {\"scene\": \"%s\", \"level\": %d, \"nodes\": %d, \"lattice\": %d, \"steps\": %ld, "
                "\"threads\": %d, \"step_ms\": %.4f, \"membrane_ms\": %.4f, \"spread_ms\": %.4f, "
                "\"interpolate_ms\": %.4f, \"move_ms\": %.4f, \"lattice_ms\": %.4f, \"schedule\": \"%s\", "
                "\"in_sequence_step_ms\": %.4f, \"overlapped_step_ms\": %.4f, \"pipelined_step_ms\": %.4f, "
                "\"lattice_alone_ms\": %.4f, \"stages\": %s}\n]\n",
                sc.source.c_str(), r.level, r.nodes, r.n, r.steps, omp_get_max_threads(), r.step_ms, r.membrane_ms,
                r.spread_ms, r.interpolate_ms, r.move_ms, r.lattice_ms, r.schedule.c_str(), r.in_sequence_step_ms,
                r.overlapped_step_ms, r.pipelined_step_ms, r.lattice_alone_ms, stages_json(r).c_str());
    return 0;
  }
  std::printf("%s: level %d (%d nodes), %d^3 lattice, %ld steps timed\n", sc.source.c_str(), r.level, r.nodes, r.n,
              r.steps);
  std::printf("  %-45s %10s %7s\n", "stage", "ms/step", "share");
  for (const auto& [name, ms] : r.stages_ms)
    std::printf("  %-45s %10.4f %6.1f%%\n", name.c_str(), ms, 100.0 * ms / r.step_ms);
  std::printf("  %-45s %10.4f\n", "step", r.step_ms);
  return 0;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

// Table 1: each mesh on its matched lattice and on the fixed one; what differs is printed.
int table1(double seconds, bool json) {
  std::vector<perf::StepBenchResult> rs;
  for (double radius : {0.0, perf::table1_fixed_radius})
    for (int level = 2; level <= 5; ++level) rs.push_back(perf::bench_step(level, perf::StepTerms::skalak, seconds, radius));
  const int threads = omp_get_max_threads();
  if (json) {
    std::printf("[\n");
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const auto& r = rs[k];
      std::printf("  {\"table1\": true, \"level\": %d, \"nodes\": %d, \"lattice\": %d, \"lattice_mode\": \"%s\", "
                  "\"threads\": %d, \"step_ms\": %.4f, \"membrane_ms\": %.4f, \"lattice_ms\": %.4f, "
                  "\"seed_ms\": %.1f}%s\n",
                  r.level, r.nodes, r.n, k < 4 ? "matched" : "fixed", threads, r.step_ms, r.membrane_ms, r.lattice_ms,
                  perf::seed_table1_ms[r.level - 2], k + 1 < rs.size() ? "," : "");
    }
    std::printf("]\n");
    return 0;
  }
  std::printf("%6s %8s %8s %10s %10s %10s %12s\n", "nodes", "lattice", "mode", "step ms", "membr ms", "seed ms", "seed / here");
  for (std::size_t k = 0; k < rs.size(); ++k) {
    const auto& r = rs[k];
    const double seed = perf::seed_table1_ms[r.level - 2];
    std::printf("%6d %6d^3 %8s %10.3f %10.3f %10.0f %11.1fx\n", r.nodes, r.n, k < 4 ? "matched" : "fixed", r.step_ms,
                r.membrane_ms, seed, seed / r.step_ms);
  }
  std::printf("seed: one Core-i7 at 2.4 GHz, its lattice and thread count not stated. here: %s, %d thread%s,\n"
              "box 10 R, G = 0.2, Skalak C = 10, 4-point kernel, TRT, double precision.\n",
              cpu_model().c_str(), threads, threads == 1 ? "" : "s");
  return 0;
}

}  // namespace

int bench_step_cmd(int argc, char** argv) {
  std::vector<int> levels{2, 3, 4, 5};
  double seconds = 1.0;
  bool json = false, seed_table = false;
  std::string scene_path;
  std::vector<std::string> sets;
  BenchArgs args(argc, argv, "step", step_usage);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "--scene") {
      scene_path = args.value();
    } else if (arg == "--set") {
      sets.push_back(args.value());
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "--table1") {
      seed_table = true;
    } else if (arg == "--levels") {
      levels = int_list("--levels", args.value(), 2, 5);
    } else if (arg == "--seconds") {
      seconds = seconds_arg(args.value());
    } else {
      args.unknown();
    }
  }
  if (args.help()) return 0;
  if (seed_table) return table1(seconds, json);
  if (!scene_path.empty()) {
    try {
      return scene_step(scene::load(scene_path, sets), seconds, json);
    } catch (const scene::SceneError& e) {
      std::fprintf(stderr, "rbcx bench step: %s\n", e.what());
      return 1;
    }
  }
  if (!sets.empty()) throw UsageError{"bench", "--set goes with --scene SCENE"};
  if (!json)
    std::printf("%5s %6s %5s %-7s %9s %10s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s %8s %7s\n", "level", "nodes", "box",
                "terms", "membr ms", "membr/bare", "spread", "interp", "move", "lattice", "alone", "step ms", "in seq",
                "overlap", "pipe", "bare ms", "diag ms", "others");
  // Short names for the table; the JSON carries the full ones.
  auto short_name = [](perf::StepTerms t) {
    return t == perf::StepTerms::skalak ? "S" : t == perf::StepTerms::skalak_bending ? "S+b" : "S+b+A+V";
  };
  std::vector<perf::StepBenchResult> rs;
  for (int l : levels)
    for (perf::StepTerms terms : {perf::StepTerms::skalak, perf::StepTerms::skalak_bending, perf::StepTerms::all}) {
      const perf::StepBenchResult r = perf::bench_step(l, terms, seconds);
      rs.push_back(r);
      if (!json)
        std::printf("%5d %6d %4d^3 %-7s %9.3f %9.1f%% %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %8.3f %6.1f%%\n",
                    r.level, r.nodes, r.n, short_name(terms), r.membrane_ms, 100.0 * r.membrane_share, r.spread_ms,
                    r.interpolate_ms, r.move_ms, r.lattice_ms, r.lattice_alone_ms, r.step_ms, r.in_sequence_step_ms,
                    r.overlapped_step_ms, r.pipelined_step_ms, r.bare_lattice_ms, r.diagnostics_ms,
                    100.0 * r.non_lattice_fraction);
      std::fflush(stdout);
    }
  if (json) {
    std::printf("[\n");
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const auto& r = rs[k];
      std::printf("  {\"level\": %d, \"nodes\": %d, \"lattice\": %d, \"bending\": %s, \"terms\": \"%s\", \"steps\": %ld, "
                  "\"membrane_ms\": %.4f, \"spread_ms\": %.4f, \"interpolate_ms\": %.4f, \"move_ms\": %.4f, "
                  "\"lattice_ms\": %.4f, \"step_ms\": %.4f, \"bare_lattice_ms\": %.4f, \"diagnostics_ms\": %.4f, "
                  "\"non_lattice_fraction\": %.4f, \"membrane_share\": %.4f, \"lattice_alone_ms\": %.4f, "
                  "\"overlapped\": %s, \"in_sequence_step_ms\": %.4f, \"overlapped_step_ms\": %.4f, "
                  "\"pipelined_step_ms\": %.4f, \"schedule\": \"%s\", \"stages\": %s}%s\n",
                  r.level, r.nodes, r.n, r.bending() ? "true" : "false", perf::step_terms_name(r.terms), r.steps,
                  r.membrane_ms, r.spread_ms, r.interpolate_ms, r.move_ms, r.lattice_ms, r.step_ms, r.bare_lattice_ms,
                  r.diagnostics_ms, r.non_lattice_fraction, r.membrane_share, r.lattice_alone_ms,
                  r.overlapped ? "true" : "false", r.in_sequence_step_ms, r.overlapped_step_ms, r.pipelined_step_ms,
                  r.schedule.c_str(), stages_json(r).c_str(),
                  k + 1 < rs.size() ? "," : "");
    }
    std::printf("]\n");
  }
  return 0;
}

}  // namespace rbcx::app
