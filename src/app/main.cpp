// rbcx: a red blood cell in simple shear flow. This file only dispatches subcommands.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include <unistd.h>

#include "app/commands.hpp"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

// The one list of subcommands: --help, dispatch and error messages all read it.
constexpr Command commands[] = {
    {"run", "simulate a scene: `rbcx run SCENE [--set k=v]... [--out DIR]` -> results.h5, results.xdmf",
     rbcx::app::cmd_run},
    {"check", "what a scene becomes in lattice units, its validity and cost, without running",
     rbcx::app::cmd_check},
    {"play", "play a recording headless: `rbcx play recordings/NAME.toml [--out DIR]` -> frames, movie, results",
     rbcx::app::cmd_play},
    {"render", "figures, frames and movies from results: `rbcx render DIR/results.h5 --view 3d|profile|montage|plot`",
     rbcx::app::cmd_render},
    {"study", "what accuracy costs: `rbcx study cost SCENE [--levels 2,3,4] [--kernels 2,4]` -> table, chart, cost model",
     rbcx::app::cmd_study},
    {"sweep", "a scene over a range: `rbcx sweep SCENE --vary flow.G=log(0.0005,2.3,12)` -> run folders, sweep.h5/csv (MPI: mpirun -np N)",
     rbcx::app::cmd_sweep},
    {"serve", "explore live from a browser: `rbcx serve [SCENE] [--port 8080]` prints a URL with a token",
     rbcx::app::cmd_serve},
    {"bench", "measure speed: `rbcx bench lattice` (MLUPS and memory roofline)", rbcx::app::cmd_bench},
};

void print_help() {
  std::printf(
      "rbcx %s: one red blood cell in simple shear flow (IB-LBM + FEM)\n\n"
      "usage: rbcx <command> [options]    (rbcx <command> --help for its options)\n"
      "       rbcx                         plays the default recording (quick preset) into rbcx-out/\n\ncommands:\n",
      RBCX_VERSION);
  for (const Command& c : commands) std::printf("  %-8s %s\n", c.name, c.summary);
}

// `rbcx serve` solves beside its renderer and, often, the browser, on the same cores: there its
// OpenMP threads wait at a barrier asleep, not spinning (OMP_WAIT_POLICY=passive), so that a frame
// does not wait for a core a spinning thread holds. libgomp reads the policy when it loads, so
// serve sets it and starts itself again, once, unless the user chose a policy. Measured with
// `rbcx bench serve` (2 cores, level 3): spinning threads cut the solver's rate with chromium beside
// it to 0.23-0.26 of its rate alone, sleeping ones to 0.42; alone, sleeping costs the step 4%.
void wait_passively_if_serving(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "serve") != 0 || std::getenv("OMP_WAIT_POLICY")) return;
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);  // the binary's own name, as ps shows it
  if (n <= 0) return;
  self[n] = '\0';
  setenv("OMP_WAIT_POLICY", "passive", 1);
  execv(self, argv);  // only returns if it failed: then serve runs as it is
  unsetenv("OMP_WAIT_POLICY");
}

}  // namespace

int main(int argc, char** argv) {
  wait_passively_if_serving(argc, argv);
  if (argc < 2) return rbcx::app::cmd_default();
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    print_help();
    return 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("rbcx %s\n", RBCX_VERSION);
    return 0;
  }
  for (const Command& c : commands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      return c.run(argc - 1, argv + 1);
    } catch (const rbcx::app::UsageError& e) {
      std::fprintf(stderr, "rbcx %s: %s\n(see `rbcx %s --help`)\n", e.command, e.message.c_str(), e.command);
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rbcx %s: error: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::string names;
  for (const Command& c : commands) names += std::string(names.empty() ? "" : ", ") + c.name;
  std::fprintf(stderr, "rbcx: unknown command '%s'; commands are: %s (see `rbcx --help`)\n", argv[1],
               names.c_str());
  return 2;
}
