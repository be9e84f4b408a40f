// `rbcx bench ...`: speed measurements that report a ratio to a physical limit, one file each
// (cmd_bench_lattice.cpp, _step, _render, _play); this picks one.
#include <cstdio>
#include <cstring>
#include <string>

#include "app/bench_commands.hpp"
#include "app/commands.hpp"

namespace rbcx::app {

int cmd_bench(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs("usage: rbcx bench <what> [options]\n  lattice   the D3Q19 step against the memory roofline\n"
               "  step      one coupled step split into its parts, per mesh level\n"
               "  render    frames per second of the renderer and PNG encoding time\n"
               "  play      what rendering while recording costs the solver\n"
               "  serve     what a browser viewer of `rbcx serve` gets (fps, latency) and costs the solver\n",
               argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "lattice")) return bench_lattice_cmd(argc - 1, argv + 1);
  if (!std::strcmp(argv[1], "step")) return bench_step_cmd(argc - 1, argv + 1);
  if (!std::strcmp(argv[1], "render")) return bench_render_cmd(argc - 1, argv + 1);
  if (!std::strcmp(argv[1], "play")) return bench_play_cmd(argc - 1, argv + 1);
  if (!std::strcmp(argv[1], "serve")) return bench_serve_cmd(argc - 1, argv + 1);
  throw UsageError{"bench", std::string("unknown benchmark '") + argv[1] + "'; available: lattice, step, render, play, serve"};
}

}  // namespace rbcx::app
