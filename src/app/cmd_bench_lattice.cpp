// `rbcx bench lattice`: the D3Q19 step against the memory roofline (an in-place update of 19
// streams with the force field's 3 read beside them, the sweep's own pattern), with the STREAM
// triad beside it.
#include <cstdio>
#include <string>
#include <vector>

#include "app/bench_commands.hpp"
#include "app/commands.hpp"
#include "bench/lattice_bench.hpp"
#include "bench/stream.hpp"

namespace rbcx::app {

namespace {

const char* lattice_usage =
    "usage: rbcx bench lattice [--sizes 64,128] [--threads 1,2] [--precision double,float]\n"
    "                          [--seconds S] [--no-force] [--json]\n"
    "Measures the D3Q19 step (TRT, Guo force field, moving walls) in million lattice updates\n"
    "per second (MLUPS) and as a fraction of the roofline: an in-place update of 19 streams of\n"
    "the lattice's layout and precision (one loop per row, all 19 in its body) with the force\n"
    "field's 3 streams read beside them, measured right before it; both counted as 19 loads +\n"
    "19 stores + 3 force loads per cell (328 B double, 164 B float; 304 and 152 with\n"
    "--no-force, where the reference has no read streams either); the reference's best of\n"
    "no software prefetch and prefetch 4 and 8 lines ahead. The STREAM triad is shown\n"
    "beside it, counted as 24 B (STREAM) and 32 B (with write-allocate) per element. JSON\n"
    "traffic_fraction counts the kernel's whole rows (the padding lines of rows whose nx is not\n"
    "a multiple of a cache line included) as the reference counts its own: roofline_fraction x\n"
    "row_pitch_per_cells (1 where nx fills whole lines, as at 64 and 128).\n";

}  // namespace

int bench_lattice_cmd(int argc, char** argv) {
  std::vector<int> sizes{64, 128}, threads{1, 2};
  std::vector<std::string> precisions{"double", "float"};
  double seconds = 1.0;
  bool json = false, force = true;
  BenchArgs args(argc, argv, "lattice", lattice_usage);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "--json") {
      json = true;
    } else if (arg == "--no-force") {
      force = false;
    } else if (arg == "--sizes") {
      sizes = int_list("--sizes", args.value(), 4, 512);
    } else if (arg == "--threads") {
      threads = int_list("--threads", args.value(), 1, 256);
    } else if (arg == "--precision") {
      precisions = split(args.value());
      for (const std::string& p : precisions)
        if (p != "double" && p != "float")
          throw UsageError{"bench", "--precision takes double and/or float, got '" + p + "'"};
      if (precisions.empty()) throw UsageError{"bench", "--precision needs a value"};
    } else if (arg == "--seconds") {
      seconds = seconds_arg(args.value());
    } else {
      args.unknown();
    }
  }
  if (args.help()) return 0;

  // The references are measured right before each configuration, so the ratio compares the
  // kernel with what the memory system gives at that moment (this machine is shared and its
  // bandwidth drifts by tens of percent over minutes).
  if (!json)
    std::printf("%6s %7s %9s %9s %10s %8s %10s %10s %9s %11s %9s\n", "size", "threads", "precision", "MLUPS",
                "B/update", "GB/s", "in-place", "triad/WA", "roofline", "(mean run)", "vs triad");
  std::vector<perf::LatticeBenchResult> results;
  for (int s : sizes)
    for (const std::string& prec : precisions)
      for (int t : threads) {
        perf::LatticeBenchConfig cfg;
        cfg.size = s;
        cfg.threads = t;
        cfg.precision = prec;
        cfg.force_field = force;
        cfg.seconds = seconds;
        const perf::StreamResult triad = perf::stream_triad(t);
        const perf::LatticeBenchResult r = perf::bench_lattice(cfg, triad);
        results.push_back(r);
        if (!json)
          std::printf("%5d^3 %7d %9s %9.1f %10.0f %8.2f %10.2f %5.1f/%-4.1f %8.1f%% %10.1f%% %8.1f%%\n", s, t,
                      prec.c_str(), r.mlups, r.bytes_per_update, r.bandwidth * 1e-9, r.in_place.bytes_per_second * 1e-9,
                      triad.bytes_per_second * 1e-9, triad.write_allocate_bytes_per_second * 1e-9,
                      100.0 * r.roofline_fraction, 100.0 * r.roofline_fraction_mean, 100.0 * r.triad_fraction);
        std::fflush(stdout);
      }
  if (json) {
    std::printf("[\n");
    for (std::size_t k = 0; k < results.size(); ++k) {
      const auto& r = results[k];
      std::printf(
          "  {\"size\": %d, \"threads\": %d, \"precision\": \"%s\", \"force_field\": %s, \"steps\": %ld, "
          "\"seconds\": %.6f, \"mlups\": %.3f, \"bytes_per_update\": %.0f, \"roofline_bytes\": %.0f, "
          "\"bandwidth_gbs\": %.4f, \"stream_triad_gbs\": %.4f, \"roofline_fraction\": %.4f, "
          "\"mlups_mean\": %.3f, \"roofline_fraction_mean\": %.4f, \"roofline_reference\": \"in_place\", "
          "\"row_pitch_per_cells\": %.4f, \"traffic_fraction\": %.4f, "
          "\"in_place_gbs\": %.4f, \"in_place_streams\": %d, \"in_place_read_streams\": %d, \"in_place_prefetch_lines\": %d, \"in_place_elements\": %zu, \"in_place_row\": %zu, "
          "\"in_place_rows\": %zu, "
          "\"in_place_element_bytes\": %zu, \"stream_triad_write_allocate_gbs\": %.4f, \"triad_fraction\": %.4f}%s\n",
          r.config.size, r.config.threads, r.config.precision.c_str(), r.config.force_field ? "true" : "false",
          r.steps, r.seconds, r.mlups, r.bytes_per_update, r.roofline_bytes, r.bandwidth * 1e-9,
          r.stream_bandwidth * 1e-9, r.roofline_fraction, r.mlups_mean, r.roofline_fraction_mean,
          r.row_pitch_per_cells, r.traffic_fraction,
          r.in_place.bytes_per_second * 1e-9, r.in_place.streams, r.in_place.read_streams, r.in_place.prefetch_lines, r.in_place.elements, r.in_place.row,
          r.in_place.rows, r.in_place.element_bytes,
          r.stream_write_allocate_bandwidth * 1e-9, r.triad_fraction, k + 1 < results.size() ? "," : "");
    }
    std::printf("]\n");
  }
  return 0;
}

}  // namespace rbcx::app
