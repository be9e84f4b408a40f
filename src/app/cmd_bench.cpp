// `rbcx bench ...`: speed measurements that report a ratio to a physical limit.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <future>
#include <thread>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "bench/lattice_bench.hpp"
#include "bench/render_bench.hpp"
#include "bench/step_bench.hpp"
#include "bench/stream.hpp"
#include "render/movie.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "ui/panel.hpp"
#include "ui/session.hpp"
#include "view/views.hpp"

namespace rbcx::app {

namespace {

const char* lattice_usage =
    "usage: rbcx bench lattice [--sizes 64,128] [--threads 1,2] [--precision double,float]\n"
    "                          [--seconds S] [--no-force] [--json]\n"
    "Measures the STREAM triad bandwidth, then the D3Q19 step (TRT, Guo force field,\n"
    "moving walls) in million lattice updates per second (MLUPS) and as a fraction of the\n"
    "triad bandwidth, counting 19 loads + 19 stores per cell (304 B double, 152 B float).\n";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<int> int_list(const char* flag, const std::string& s, int lo, int hi) {
  std::vector<int> v;
  for (const std::string& item : split(s)) {
    char* end = nullptr;
    const long x = std::strtol(item.c_str(), &end, 10);
    if (*end != '\0' || x < lo || x > hi)
      throw UsageError{"bench", std::string(flag) + " takes integers in [" + std::to_string(lo) + ", " +
                                    std::to_string(hi) + "], got '" + item + "'"};
    v.push_back(static_cast<int>(x));
  }
  if (v.empty()) throw UsageError{"bench", std::string(flag) + " needs at least one value"};
  return v;
}

// --seconds: the minimum measuring time per configuration.
double seconds_arg(const std::string& v) {
  char* end = nullptr;
  const double s = std::strtod(v.c_str(), &end);
  if (*end != '\0' || !(s > 0.0) || s > 600.0)
    throw UsageError{"bench", "--seconds takes a number in (0, 600], got '" + v + "'"};
  return s;
}

int bench_lattice_cmd(int argc, char** argv) {
  std::vector<int> sizes{64, 128}, threads{1, 2};
  std::vector<std::string> precisions{"double", "float"};
  double seconds = 1.0;
  bool json = false, force = true;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw UsageError{"bench", arg + " needs a value"};
      return argv[++a];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(lattice_usage, stdout);
      return 0;
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "--no-force") {
      force = false;
    } else if (arg == "--sizes") {
      sizes = int_list("--sizes", value(), 4, 512);
    } else if (arg == "--threads") {
      threads = int_list("--threads", value(), 1, 256);
    } else if (arg == "--precision") {
      precisions = split(value());
      for (const std::string& p : precisions)
        if (p != "double" && p != "float")
          throw UsageError{"bench", "--precision takes double and/or float, got '" + p + "'"};
      if (precisions.empty()) throw UsageError{"bench", "--precision needs a value"};
    } else if (arg == "--seconds") {
      seconds = seconds_arg(value());
    } else {
      throw UsageError{"bench", "unknown option '" + arg + "' for `bench lattice`"};
    }
  }

  // The triad is measured right before each configuration, so the ratio compares the kernel
  // with what the memory system gives at that moment (this machine is shared and its bandwidth
  // drifts by tens of percent over minutes).
  if (!json)
    std::printf("%6s %7s %9s %9s %10s %10s %10s %9s %11s\n", "size", "threads", "precision", "MLUPS", "B/update",
                "GB/s", "triad GB/s", "roofline", "(mean run)");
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
        const double triad = perf::stream_triad(t).bytes_per_second;
        const perf::LatticeBenchResult r = perf::bench_lattice(cfg, triad);
        results.push_back(r);
        if (!json)
          std::printf("%5d^3 %7d %9s %9.1f %10.0f %10.2f %10.2f %8.1f%% %10.1f%%\n", s, t, prec.c_str(), r.mlups,
                      r.bytes_per_update, r.bandwidth * 1e-9, triad * 1e-9, 100.0 * r.roofline_fraction,
                      100.0 * r.roofline_fraction_mean);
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
          "\"mlups_mean\": %.3f, \"roofline_fraction_mean\": %.4f}%s\n",
          r.config.size, r.config.threads, r.config.precision.c_str(), r.config.force_field ? "true" : "false",
          r.steps, r.seconds, r.mlups, r.bytes_per_update, r.roofline_bytes, r.bandwidth * 1e-9,
          r.stream_bandwidth * 1e-9, r.roofline_fraction, r.mlups_mean, r.roofline_fraction_mean,
          k + 1 < results.size() ? "," : "");
    }
    std::printf("]\n");
  }
  return 0;
}

const char* step_usage =
    "usage: rbcx bench step [--levels 2,3,4,5] [--seconds S] [--json]\n"
    "Times one coupled step of a biconcave cell (G = 0.2) for each mesh level on its matching\n"
    "lattice (mean mesh edge = dx, box 10 R), split into membrane forces, spreading,\n"
    "interpolation, node update and lattice, for three sets of membrane terms (Skalak; with\n"
    "bending; with bending, area and volume penalties), next to the bare lattice of the same box\n"
    "(nothing but the fluid), plus one diagnostics call. \"membr/bare\" is the membrane forces'\n"
    "time over one bare lattice step.\n";

int bench_step_cmd(int argc, char** argv) {
  std::vector<int> levels{2, 3, 4, 5};
  double seconds = 1.0;
  bool json = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw UsageError{"bench", arg + " needs a value"};
      return argv[++a];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(step_usage, stdout);
      return 0;
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "--levels") {
      levels = int_list("--levels", value(), 2, 5);
    } else if (arg == "--seconds") {
      seconds = seconds_arg(value());
    } else {
      throw UsageError{"bench", "unknown option '" + arg + "' for `bench step`"};
    }
  }
  if (!json)
    std::printf("%5s %6s %5s %-7s %9s %10s %9s %9s %9s %9s %9s %9s %8s %7s\n", "level", "nodes", "box", "terms",
                "membr ms", "membr/bare", "spread", "interp", "move", "lattice", "step ms", "bare ms", "diag ms", "others");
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
        std::printf("%5d %6d %4d^3 %-7s %9.3f %9.1f%% %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %8.3f %6.1f%%\n", r.level,
                    r.nodes, r.n, short_name(terms), r.membrane_ms, 100.0 * r.membrane_share, r.spread_ms,
                    r.interpolate_ms, r.move_ms, r.lattice_ms, r.step_ms, r.bare_lattice_ms, r.diagnostics_ms,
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
                  "\"non_lattice_fraction\": %.4f, \"membrane_share\": %.4f}%s\n",
                  r.level, r.nodes, r.n, r.bending ? "true" : "false", perf::step_terms_name(r.terms), r.steps,
                  r.membrane_ms, r.spread_ms, r.interpolate_ms, r.move_ms, r.lattice_ms, r.step_ms, r.bare_lattice_ms,
                  r.diagnostics_ms, r.non_lattice_fraction, r.membrane_share, k + 1 < rs.size() ? "," : "");
    }
    std::printf("]\n");
  }
  return 0;
}

const char* render_usage =
    "usage: rbcx bench render [--sizes 1280x720,1920x1080] [--seconds S] [--json]\n"
    "Frames per second of the 3-D view of a level-4 cell (2562 nodes) with shear-plane streamlines,\n"
    "split into building the draw lists and drawing + read-back, next to an empty frame (clear and\n"
    "read-back only) and the goal of 10 frames/s; and the PNG encoding time of one frame at the\n"
    "fast setting (no filter search, light deflate; used for frame sequences) and the default one.\n";

int bench_render_cmd(int argc, char** argv) {
  std::vector<std::string> sizes{"1280x720", "1920x1080"};
  double seconds = 1.0;
  bool json = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw UsageError{"bench", arg + " needs a value"};
      return argv[++a];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(render_usage, stdout);
      return 0;
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "--sizes") {
      sizes = split(value());
    } else if (arg == "--seconds") {
      seconds = seconds_arg(value());
    } else {
      throw UsageError{"bench", "unknown option '" + arg + "' for `bench render`"};
    }
  }
  std::vector<perf::RenderBenchResult> rs;
  for (const std::string& s : sizes) {
    int w = 0, h = 0;
    if (std::sscanf(s.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
      throw UsageError{"bench", "--sizes takes WIDTHxHEIGHT items (16 to 8192), got '" + s + "'"};
    rs.push_back(perf::bench_render(w, h, seconds));
  }
  if (json) {
    std::printf("[\n");
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const auto& r = rs[k];
      std::printf("  {\"width\": %d, \"height\": %d, \"nodes\": %d, \"frames\": %d, \"view_ms\": %.3f, "
                  "\"draw_ms\": %.3f, \"empty_frame_ms\": %.3f, \"fps\": %.2f, \"goal_ratio\": %.3f, "
                  "\"empty_ratio\": %.3f, \"png_fast_ms\": %.2f, \"png_default_ms\": %.2f}%s\n",
                  r.width, r.height, r.nodes, r.frames, r.view_ms, r.draw_ms, r.empty_ms, r.fps, r.goal_ratio,
                  r.empty_ratio, r.png_fast_ms, r.png_default_ms, k + 1 < rs.size() ? "," : "");
    }
    std::printf("]\n");
    return 0;
  }
  std::printf("%10s %6s %8s %8s %9s %7s %9s %10s %11s %13s\n", "size", "nodes", "view ms", "draw ms", "empty ms",
              "fps", "fps/goal", "vs empty", "png fast ms", "png default ms");
  for (const auto& r : rs)
    std::printf("%4dx%-5d %6d %8.2f %8.2f %9.2f %7.1f %8.2fx %9.2fx %11.1f %13.1f\n", r.width, r.height, r.nodes,
                r.view_ms, r.draw_ms, r.empty_ms, r.fps, r.goal_ratio, r.empty_ratio, r.png_fast_ms, r.png_default_ms);
  return 0;
}

const char* play_usage =
    "usage: rbcx bench play [--scene FILE] [--t-end T] [--every T] [--repeats N] [--set k=v]...\n"
    "What rendering while recording costs the solver: the same session (default: the validation\n"
    "scene at its default level 4, a frame every 0.1 t*) run twice on its solver thread, once with\n"
    "frames taken and discarded and once rendered at 1280x720 with the panel, PNG-encoded (on the\n"
    "writer thread) and piped to ffmpeg, alternately, N times each (default 2); reports solver\n"
    "steps/s of both and their ratio.\n";

// Seconds of one session; `render` draws, encodes and pipes every frame. The frames are taken on
// a thread of their own which, when rendering, yields to the solver as `rbcx play` does, so
// the priority of this (the calling) thread never changes between runs.
double play_once(const std::string& scene, const std::vector<std::string>& sets, double t_end, double every, bool render,
                 long& steps) {
  ui::SessionOptions o;
  o.frame_every = every;
  o.t_end = t_end;
  ui::Session s(scene, sets, o);
  const std::string dir = (std::filesystem::temp_directory_path() / "rbcx_bench_play").string();
  std::string error;
  // What a long recording pays per frame is the question, so the one-off start-up (llvmpipe
  // compiling its shaders and pipeline variants on the first draws, ffmpeg and x264 starting) is
  // done before the clock starts (a recording pays it once, at its start).
  std::unique_ptr<render::Renderer> r;
  std::unique_ptr<render::AsyncPngWriter> png;
  std::unique_ptr<render::MovieWriter> movie;
  auto draw = [&](const ui::Frame& f) {
    view::ViewOptions vo;
    vo.width = 1280 - 362;
    vo.height = 720;
    view::Frame fr = view::view_3d(f.snapshot, vo);
    fr.width = 1280;
    ui::PanelView pv;
    return r->render(fr, [&] { ui::draw_panel(f, pv, 1280, 720); });
  };
  std::promise<void> ready;
  std::thread consumer([&] {
    try {
      if (render) {
        // As `rbcx play` does: the thread that draws yields to the solver, and what it starts
        // (llvmpipe's threads, the PNG writer, ffmpeg) inherits that.
        yield_to_solver();
        std::filesystem::create_directories(dir);
        r = std::make_unique<render::Renderer>();
        png = std::make_unique<render::AsyncPngWriter>();
        movie = std::make_unique<render::MovieWriter>(dir + "/movie.mp4", 1280, 720, 10.0);
        ui::Frame warm;
        warm.snapshot = perf::bench_snapshot();
        for (int k = 0; k < 2; ++k) movie->add(draw(warm));
        png->write(dir + "/warm.png", draw(warm));
        png->flush();
      }
      ready.set_value();
      ui::Frame f;
      long k = 0;
      while (s.next(f)) {
        if (!f.error.empty()) throw std::runtime_error(f.error);
        steps = f.steps;
        if (!render) continue;
        render::Image img = draw(f);
        movie->add(img);
        png->write(dir + "/frame_" + std::to_string(k++) + ".png", std::move(img));
      }
      if (render) {
        png->flush();
        movie->finish();
      }
    } catch (const std::exception& e) {
      error = e.what();
      try {
        ready.set_value();
      } catch (...) {
      }
    }
  });
  ready.get_future().wait();
  const auto t0 = std::chrono::steady_clock::now();
  s.start();
  consumer.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::filesystem::remove_all(dir);
  if (!error.empty()) throw std::runtime_error(error);
  return seconds;
}

int bench_play_cmd(int argc, char** argv) {
  std::string scene = std::string(RBCX_SOURCE_DIR) + "/assets/scenes/validation_G0.2.toml";
  std::vector<std::string> sets;
  double t_end = 0.3, every = 0.1;
  int repeats = 2;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw UsageError{"bench", arg + " needs a value"};
      return argv[++a];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(play_usage, stdout);
      return 0;
    } else if (arg == "--scene") {
      scene = value();
    } else if (arg == "--set") {
      sets.push_back(value());
    } else if (arg == "--t-end") {
      t_end = seconds_arg(value());
    } else if (arg == "--every") {
      every = seconds_arg(value());
    } else if (arg == "--repeats") {
      repeats = int_list("--repeats", value(), 1, 20).front();
    } else {
      throw UsageError{"bench", "unknown option '" + arg + "' for `bench play`"};
    }
  }
  // Alternating runs (bare, rendered, bare, rendered): this machine's speed drifts by several
  // percent from minute to minute, and alternating spreads the drift over both.
  double rate[2] = {0, 0}, lo[2] = {1e300, 1e300}, hi[2] = {0, 0};
  long steps = 0;
  for (int rep = 0; rep < 2 * repeats; ++rep) {
    const int drawn = rep % 2;
    long n = 0;
    const double sec = play_once(scene, sets, t_end, every, drawn == 1, n);
    const double r = n / sec;
    steps = n;
    rate[drawn] += r / repeats;
    lo[drawn] = std::min(lo[drawn], r);
    hi[drawn] = std::max(hi[drawn], r);
  }
  const double frames = std::floor(t_end / every + 1e-9) + 1;
  std::printf("session to t* = %g, a frame every %g t* (%.0f frames), %ld steps, %d runs of each\n", t_end, every, frames,
              steps, repeats);
  std::printf("  frames discarded:          %8.1f steps/s (%.1f-%.1f)\n", rate[0], lo[0], hi[0]);
  std::printf("  rendered + PNG + movie:    %8.1f steps/s (%.1f-%.1f)\n", rate[1], lo[1], hi[1]);
  std::printf("  solver speed kept:         %7.1f%%  (goal >= 90%%)\n", 100.0 * rate[1] / rate[0]);
  return 0;
}

}  // namespace

int cmd_bench(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs("usage: rbcx bench <what> [options]\n  lattice   the D3Q19 step against the memory roofline\n"
               "  step      one coupled step split into its parts, per mesh level\n"
               "  render    frames per second of the renderer and PNG encoding time\n"
               "  play      what rendering while recording costs the solver\n",
               argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "lattice")) return bench_lattice_cmd(argc - 1, argv + 1);
  if (!std::strcmp(argv[1], "step")) return bench_step_cmd(argc - 1, argv + 1);
  if (!std::strcmp(argv[1], "render")) return bench_render_cmd(argc - 1, argv + 1);
  if (!std::strcmp(argv[1], "play")) return bench_play_cmd(argc - 1, argv + 1);
  throw UsageError{"bench", std::string("unknown benchmark '") + argv[1] + "'; available: lattice, step, render, play"};
}

}  // namespace rbcx::app
