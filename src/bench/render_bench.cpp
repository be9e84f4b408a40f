#include "bench/render_bench.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "membrane/shapes.hpp"
#include "render/jpeg.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "view/views.hpp"

namespace rbcx::perf {

namespace {
using clock = std::chrono::steady_clock;
double ms_since(clock::time_point t0) { return std::chrono::duration<double, std::milli>(clock::now() - t0).count(); }
// CPU time of the whole process (every thread) in ms.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}
}  // namespace

// A level-4 biconcave cell at 30 degrees in a shear flow with a vortex where the cell is
// (tank-treading-like), on the 111 x 111 slice of a matched level-4 box.
view::Snapshot bench_snapshot() {
  membrane::CellSpec c;
  c.level = 4;
  c.radius = 1.0;
  c.theta0_deg = 30;
  const membrane::Cell cell = membrane::make_cell(c);
  view::Snapshot s;
  s.positions = cell.mesh.nodes;
  s.reference = cell.mesh.nodes;
  s.triangles = cell.mesh.triangles;
  s.marker = cell.marker;
  s.G = 0.2;
  s.t_star = 2.5;
  s.flow.nx = s.flow.ny = 111;
  s.flow.h = 10.0 / 111;
  s.flow.x0 = s.flow.y0 = -0.5 * (s.flow.nx - 1) * s.flow.h;
  for (int j = 0; j < s.flow.ny; ++j)
    for (int i = 0; i < s.flow.nx; ++i) {
      const double x = s.flow.x0 + i * s.flow.h, y = s.flow.y0 + j * s.flow.h, w = std::exp(-(x * x + y * y));
      s.flow.u.push_back(y - w * y);
      s.flow.u.push_back(w * x * 0.5);
    }
  return s;
}

RenderBenchResult bench_render(int width, int height, double seconds, int msaa, const BenchScene* scene) {
  RenderBenchResult r;
  r.width = width;
  r.height = height;
  r.msaa = msaa;
  r.live = scene != nullptr;
  const view::Snapshot s = scene ? view::Snapshot{} : bench_snapshot();
  r.nodes = scene ? scene->nodes : static_cast<int>(s.positions.cols());
  view::ViewOptions o;
  o.width = width;
  o.height = height;
  auto make = [&] { return scene ? scene->frame(width, height) : view::view_3d(s, o); };
  const std::function<void()> widgets = scene ? scene->widgets : std::function<void()>{};
  render::Renderer renderer(render::RendererOptions{msaa});
  view::Frame empty;
  empty.width = width;
  empty.height = height;
  renderer.render(make(), widgets);  // warm-up: JIT-compiled shaders, buffers
  renderer.render(empty);

  render::Image img;
  double view_total = 0, draw_total = 0;
  const double cpu0 = process_cpu_ms();
  const auto start = clock::now();
  do {
    auto t0 = clock::now();
    const view::Frame f = make();
    view_total += ms_since(t0);
    t0 = clock::now();
    renderer.render_into(f, img, widgets);  // as a live loop draws: its image kept
    draw_total += ms_since(t0);
    ++r.frames;
  } while (ms_since(start) < 1e3 * seconds);
  r.cpu_ms = (process_cpu_ms() - cpu0) / r.frames;
  r.view_ms = view_total / r.frames;
  r.draw_ms = draw_total / r.frames;
  if (widgets) {
    int n = 0;
    const double c0 = process_cpu_ms();
    const auto t0 = clock::now();
    do {
      renderer.render_into(make(), img);
      ++n;
    } while (ms_since(t0) < 500.0 * seconds);
    r.kept_draw_ms = ms_since(t0) / n;
    r.kept_cpu_ms = (process_cpu_ms() - c0) / n;
    renderer.render_into(make(), img, widgets);  // the last frame (encoded below) is a whole one
  }
  int n_empty = 0;
  const auto t_empty = clock::now();
  render::Image blank;
  do {
    renderer.render_into(empty, blank);
    ++n_empty;
  } while (ms_since(t_empty) < 250.0 * seconds);
  r.empty_ms = ms_since(t_empty) / n_empty;

  // PNG encoding of the last frame, as the async writer does it (to a temporary file).
  const std::string tmp = (std::filesystem::temp_directory_path() / "rbcx_bench_render.png").string();
  for (int level : {render::png_fast, render::png_small}) {
    int n = 0;
    const auto t0 = clock::now();
    do {
      render::write_png(tmp, img, level);
      ++n;
    } while (ms_since(t0) < 250.0 * seconds);
    (level == render::png_fast ? r.png_fast_ms : r.png_default_ms) = ms_since(t0) / n;
  }
  std::filesystem::remove(tmp);
  {
    render::JpegEncoder jpeg;
    int n = 0;
    const auto t0 = clock::now();
    do {
      jpeg.encode(img);
      ++n;
    } while (ms_since(t0) < 250.0 * seconds);
    r.jpeg_ms = ms_since(t0) / n;
  }
  r.fps = 1e3 / (r.view_ms + r.draw_ms);
  r.goal_ratio = r.fps / 10.0;
  r.empty_ratio = (r.view_ms + r.draw_ms) / r.empty_ms;
  return r;
}

}  // namespace rbcx::perf
