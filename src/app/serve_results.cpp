// `rbcx serve results.h5`: a viewer of a saved run in the browser. No solver: the snapshots
// of the file are the timeline; the same renderer, views and colour maps as `rbcx render`, and
// export of what is on screen (without the panel) as a PNG or a movie.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

#include "app/results_view.hpp"
#include "app/serve_shared.hpp"
#include "io/results_reader.hpp"
#include "render/movie.hpp"
#include "render/png.hpp"
#include "serve/imgui_input.hpp"
#include "serve/status.hpp"
#include "ui/panel_window.hpp"
#include "ui/results_panel.hpp"
#include "view/views.hpp"

namespace rbcx::app {

namespace fs = std::filesystem;

int serve_results(const ServeArgs& args) {
  const io::ResultsReader reader(args.path);  // throws, naming the file, when it is not a results file
  const std::size_t n = reader.snapshot_times().size();
  if (n == 0) throw std::runtime_error(args.path + ": no snapshots to show (the run saved none: run.snapshot_every)");
  const std::string out = args.out.empty()
                              ? (fs::path("rbcx-out") / ("serve-" + fs::path(args.path).parent_path().filename().string() +
                                                         "-" + fs::path(args.path).stem().string()))
                                    .string()
                              : args.out;

  std::mutex status_mutex;
  serve::LiveStatus status;
  std::unique_ptr<serve::Server> server;
  server = open_server(
      args,
      [&] {
        serve::LiveStatus s;
        {
          std::lock_guard<std::mutex> g(status_mutex);
          s = status;
        }
        s.clients = server->clients(), s.frames_sent = server->frames_sent();
        s.bytes_sent = server->bytes_sent(), s.bad_messages = server->bad_messages();
        return serve::to_json(s);
      },
      args.path + " (a saved run, " + std::to_string(n) + " snapshots)", out);
  catch_stop_signals();
  render::Renderer renderer;
  serve::map_keys();
  Encoder encoder(*server);

  ui::ResultsPanelView pv;
  pv.file = args.path;
  pv.G = reader.attribute("G");
  pv.mesh_level = static_cast<int>(reader.attribute("mesh_level"));
  pv.regime = reader.text_attribute("regime");
  pv.snapshots = static_cast<int>(n);
  view::ViewOptions look;
  look.width = args.width, look.height = args.height;
  Pointer pointer;
  ui::ResultsPanelActions actions;
  const float panel_width = ui::panel_column_width(pv.width_fraction, args.width);
  view::Snapshot shown = load_snapshot(reader, 0);
  int loaded = 0;
  long rendered = 0;
  int viewers = -1;
  std::string last_export;
  // This frame and the last one sent, kept between frames (their storage is reused).
  render::Image img, previous;
  auto last_step = std::chrono::steady_clock::now();

  // A colour map's scale spans the whole run, so colours compare between snapshots.
  view::NodeScalar cached = view::NodeScalar::none;
  std::pair<double, double> range;
  auto run_scale = [&](view::ViewOptions& o) {
    if (o.colour == view::NodeScalar::none) return;
    if (cached != o.colour) {
      std::vector<view::Snapshot> all;
      for (std::size_t k = 0; k < n; ++k) all.push_back(load_snapshot(reader, k));
      std::vector<const view::Snapshot*> ptrs;
      for (const view::Snapshot& s : all) ptrs.push_back(&s);
      range = view::colour_range(ptrs, o.colour), cached = o.colour;
    }
    o.colour_lo = range.first, o.colour_hi = range.second, o.colour_scale = "over the run";
  };
  // The view as it is on screen, without the panel, at the frame's full size.
  auto view_of = [&](const view::Snapshot& s, int width) {
    view::ViewOptions o = look;
    run_scale(o);
    return ui::view_in_frame(s, o, pv.view, width, args.width, args.height);
  };
  auto do_export = [&](bool movie) {
    fs::create_directories(out);
    try {
      if (!movie) {
        char name[64];
        std::snprintf(name, sizeof name, "/snapshot_%03d_%s.png", pv.snapshot, pv.view.c_str());
        last_export = out + name;
        const std::string tmp = last_export + ".partial.png";
        render::write_png(tmp, renderer.render(view_of(shown, args.width)), render::png_small);
        fs::rename(tmp, last_export);
      } else {
        last_export = out + "/movie_" + pv.view + ".mp4";
        render::MovieWriter m(last_export, args.width, args.height, 10);
        for (std::size_t k = 0; k < n && !serve_stop(); ++k) m.add(renderer.render(view_of(load_snapshot(reader, k), args.width)));
        if (serve_stop()) throw std::runtime_error("stopped");
        m.finish();
      }
      pv.message = "exported " + last_export;
      std::printf("rbcx serve: exported %s\n", last_export.c_str());
      std::fflush(stdout);
    } catch (const std::exception& e) {
      pv.message = std::string("export failed: ") + e.what();
    }
  };
  auto widgets = [&] {
    actions = ui::draw_results_panel(pv, args.width, args.height);
    if (actions.snapshot) pv.snapshot = *actions.snapshot;
    if (actions.view) pv.view = *actions.view;
    if (actions.colour) pv.colour = *actions.colour, look.colour = view::parse_node_scalar(*actions.colour);
    if (actions.toggle_play) pv.playing = !pv.playing;
  };

  while (!serve_stop()) {
    bool dirty = false;
    if (const int c = server->clients(); c != viewers) viewers = c, dirty = true;
    const auto events = server->take_events(pv.playing ? 10 : 30);
    if (!events.empty()) dirty = true;
    take_input(events, args.width - panel_width, look.orbit, pointer, renderer, args.width, args.height, widgets);
    // Playing: the next snapshot every 0.2 s, round to the start at the end.
    const auto now = std::chrono::steady_clock::now();
    if (pv.playing && now - last_step > std::chrono::milliseconds(200)) {
      pv.snapshot = (pv.snapshot + 1) % pv.snapshots, last_step = now, dirty = true;
    }
    if (actions.export_png || actions.export_movie) {
      do_export(actions.export_movie);
      actions.export_png = actions.export_movie = false;
      dirty = true;
    }
    if (!dirty) continue;
    if (pv.snapshot != loaded) shown = load_snapshot(reader, static_cast<std::size_t>(pv.snapshot)), loaded = pv.snapshot;
    pv.t_star = shown.t_star, pv.D_xy = shown.D_xy, pv.theta_deg = shown.theta_deg;
    const auto r0 = std::chrono::steady_clock::now();
    if (viewers > 0) {
      renderer.render_into(view_of(shown, args.width - static_cast<int>(panel_width)), img, widgets);
      ++rendered;
    } else {
      renderer.ui_only(args.width, args.height, widgets);
    }
    const double render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r0).count();
    {
      std::lock_guard<std::mutex> g(status_mutex);
      status.mode = "results";
      status.snapshot = pv.snapshot, status.snapshots = pv.snapshots, status.frame_index = pv.snapshot;
      status.t_star = shown.t_star, status.paused = !pv.playing;
      status.G = pv.G, status.mesh_level = pv.mesh_level, status.regime = pv.regime, status.results = args.path;
      status.notice = pv.message, status.last_export = last_export;
      view_status(status, pv.view, pv.colour, look.orbit, args, actions.window, actions.widgets, rendered, encoder,
                  render_ms);
    }
    if (viewers > 0 && img.rgba != previous.rgba) {
      std::swap(previous, img);
      encoder.submit(previous);
    }
  }
  std::printf("rbcx serve: stopping; exports in %s\n", out.c_str());
  return 0;
}

}  // namespace rbcx::app
