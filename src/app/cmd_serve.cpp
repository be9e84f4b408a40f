// `rbcx serve [SCENE | RECORDING] [--port 8080] [--host 127.0.0.1]`: a live session driven from a
// browser. The solver runs on its own thread (run::Session), this thread renders offscreen
// with the real ImGui panel and feeds it the browser's input, an encoder thread turns frames
// into JPEG, and civetweb's threads carry them out (serve/server.hpp). Rendering yields to the
// solver (nice 10), as in `rbcx play`.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <tuple>
#include <memory>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "app/commands.hpp"
#include "app/folder_lock.hpp"
#include "app/run_output.hpp"
#include "app/serve_shared.hpp"
#include "render/context.hpp"
#include "render/jpeg.hpp"
#include "render/renderer.hpp"
#include "run/session.hpp"
#include "scene/validity.hpp"
#include "serve/imgui_input.hpp"
#include "serve/server.hpp"
#include "serve/status.hpp"
#include "ui/kept_panel.hpp"
#include "ui/panel.hpp"
#include "ui/panel_window.hpp"
#include "ui/recording.hpp"
#include "ui/recording_writer.hpp"
#include "view/views.hpp"

namespace rbcx::app {

namespace fs = std::filesystem;
using serve::InputEvent;
using serve::LiveStatus;
using serve::Server;

namespace {

const char* serve_usage =
    "usage: rbcx serve [SCENE.toml | RECORDING.toml | RESULTS.h5] [--port 8080] [--host 127.0.0.1]\n"
    "                  [--set key=value]... [--out DIR] [--threads T] [--size WxH] [--fps N]\n"
    "Starts a live session, paused at t* = 0, and serves one page to drive it from a browser: the\n"
    "frames are rendered here offscreen with the panel, and the page sends pointer, wheel and key\n"
    "events back into it (drag outside the panel to orbit, wheel to zoom). It prints the URL with a\n"
    "random token; every request needs it. From another machine: ssh -L 8080:localhost:8080 HOST.\n"
    "A recording brings its scene, overrides and timeline (played from Play on). Record / Stop in\n"
    "the panel writes DIR/recording_N.toml, which `rbcx play` replays step for step. The session\n"
    "writes DIR/results.h5 and checkpoint.h5 (DIR defaults to rbcx-out/serve-NAME). A results file\n"
    "is shown as a saved run: a timeline over its snapshots, views, colour maps, PNG and movie\n"
    "export into DIR. --port 0 picks a free port. Ctrl-C stops it; every file is written whole.\n"
    "--fps N (1 to 60, default 30): live frames drawn per second at most while the solver runs;\n"
    "each costs the solver CPU time (see `rbcx bench serve`), input is answered at once either way.\n";

// A recording names its scene at the top level (`scene = "..."`); a scene file has none.
bool is_recording(const std::string& path) {
  try {
    const toml::table t = toml::parse_file(path);
    return t.contains("scene");
  } catch (const toml::parse_error&) {
    return false;  // the scene loader reports it, with line and column
  }
}

// What the viewer shows, as a recording's [[set]] entries carry it.
struct Look {
  std::string view, colour;
  float azimuth, elevation, distance;
  bool operator==(const Look&) const = default;
};

// A change the solver applied, as a recording's timeline entry at the t* it applied at.
std::optional<ui::Change> change_of(const run::Command& c) {
  using K = run::Command::Kind;
  ui::Change ch;
  ch.t = std::max(0.0, c.at_t);
  switch (c.kind) {
    case K::set_G: ch.G = c.value; break;
    case K::set_Re: ch.Re = c.on ? 0.0 : c.value; break;
    case K::set_bending: ch.bending = c.value; break;
    case K::set_effect: (c.on ? ch.enable : ch.disable).push_back(c.text); break;
    case K::set_theta0: ch.theta0_deg = c.value; break;
    case K::set_mesh_level: ch.mesh_level = static_cast<int>(c.value); break;
    case K::set_kernel: ch.kernel = c.text; break;
    default: return std::nullopt;
  }
  return ch;
}

// The panel's actions as session commands, and the view changes it asks for.
void apply_actions(const ui::PanelActions& a, const run::Frame& f, run::Session& s, ui::PanelView& pv,
                   view::ViewOptions& look) {
  using K = run::Command::Kind;
  auto post = [&](K k, double v = 0, std::string text = "", bool on = true) { s.post({k, v, std::move(text), on, -1}); };
  if (a.G) post(K::set_G, *a.G);
  if (a.theta0_deg) post(K::set_theta0, *a.theta0_deg);
  if (a.mesh_level) post(K::set_mesh_level, static_cast<double>(*a.mesh_level));
  if (a.re_auto) post(K::set_Re, f.scene ? f.scene->Re : 0.0, "", *a.re_auto);
  if (a.Re) post(K::set_Re, *a.Re, "", false);
  if (a.bending) post(K::set_bending, *a.bending);
  if (a.kernel) post(K::set_kernel, 0, *a.kernel);
  for (const auto& [name, on] : a.effects) post(K::set_effect, 0, name, on);
  if (a.speed) post(K::set_speed, *a.speed);
  if (a.toggle_pause) post(f.paused ? K::resume : K::pause);
  if (a.step) post(K::step);
  if (a.reset) post(K::reset);
  if (a.view) pv.view = *a.view;
  if (a.colour) {
    pv.colour = *a.colour;
    look.colour = view::parse_node_scalar(*a.colour);
  }
}

int serve(const ServeArgs& args) {
  if (fs::path(args.path).extension() == ".h5") {
    if (!args.overrides.empty()) throw UsageError{"serve", "--set changes a scene; a results file is shown as it was saved"};
    return serve_results(args);
  }
  // What to run: a scene, or a recording's scene with its overrides.
  std::string scene_path = args.path;
  std::vector<std::string> overrides;
  std::vector<ui::Change> timeline;  // a recording's: cell changes to the solver, views here
  if (args.path.empty()) {
    // The default: the seed's validation case, at level 3 so that it moves at a live pace.
    scene_path = default_live_scene(overrides);
  } else if (is_recording(args.path)) {
    const ui::Recording rec = ui::load_recording(args.path);
    if (rec.variants.size() > 1) throw std::runtime_error(args.path + ": a live session shows one cell; this recording has " +
                                                          std::to_string(rec.variants.size()) + " variants");
    scene_path = rec.scene_path;
    overrides = rec.overrides;
    if (!rec.variants.empty()) overrides.insert(overrides.end(), rec.variants[0].overrides.begin(), rec.variants[0].overrides.end());
    timeline = rec.timeline;
    std::printf("serve: the recording's scene %s, its timeline loaded (%zu entries; Play plays it)\n", scene_path.c_str(),
                timeline.size());
  }
  overrides.insert(overrides.end(), args.overrides.begin(), args.overrides.end());
  const std::string out =
      args.out.empty() ? (fs::path("rbcx-out") / ("serve-" + fs::path(scene_path).stem().string())).string() : args.out;

  run::SessionOptions so;
  so.frame_every = 0.02;
  so.frame_every_seconds = 1.0 / args.fps;
  so.lossless = false;
  so.threads = args.threads;
  so.start_paused = true;
  so.open_ended = true;
  so.timeline = ui::cell_commands(timeline);
  // This thread and the encoder each borrow a core from the solver while they work on a frame.
  run::CoreLoan loan;
  so.loan = &loan;
  std::optional<FolderLock> writer;  // outlives the session and its outputs
  ResultsObserver results(
      [out](int cell) { return out + "/results" + (cell > 0 ? "_restart" + std::to_string(cell) : "") + ".h5"; }, false);
  so.observers.push_back(&results);
  // The checkpoint, as `rbcx run` keeps it (run.checkpoint_every, and at the stop), with the
  // scene in force: a live session can be picked up with `rbcx run --resume`.
  const scene::Scene first = scene::load(scene_path, overrides);
  Checkpointer checkpoints(out + "/checkpoint.h5", first, false);
  so.observers.push_back(&checkpoints);
  run::Session session(scene_path, overrides, so);  // parses and checks the scene (throws)
  for (const std::string& w : scene::warnings(session.initial_scene())) std::fprintf(stderr, "warning: %s\n", w.c_str());
  writer.emplace(out, "serve");

  // Shared between this thread (writes) and the server's /status (reads).
  std::mutex status_mutex;
  LiveStatus status;
  std::unique_ptr<Server> server;
  server = open_server(
      args,
      [&] {
        LiveStatus s;
        {
          std::lock_guard<std::mutex> g(status_mutex);
          s = status;
        }
        s.clients = server->clients();
        s.frames_sent = server->frames_sent();
        s.bytes_sent = server->bytes_sent();
        s.bad_messages = server->bad_messages();
        return serve::to_json(s);
      },
      scene_path, out);

  catch_stop_signals();
  session.start();
  // The render thread (and the llvmpipe threads it starts) at nice 10, as `rbcx play`'s writer:
  // with the solver's threads asleep at barriers (main.cpp), frames still come 27-28 a second,
  // and the solver keeps more of its rate (bench serve, two rounds: 0.53-0.55 of it with chromium
  // beside it against 0.44-0.48 at nice 0; with a remote viewer 0.68-0.69 against 0.62-0.64).
  yield_to_solver();
  // Live frames: no multisampling (a quarter of the fill work; recordings keep it).
  render::RendererOptions ro;
  ro.msaa = 1;
  render::draw_on_one_thread();
  render::Renderer renderer(ro);
  serve::map_keys();
  Encoder encoder(*server, &loan);

  run::Frame latest;
  bool have = false, ended = false;
  ui::PanelView pv;
  pv.interactive = true;
  pv.deterministic = false;
  ui::PanelEdits edits;
  ui::PanelActions last_actions;
  view::ViewOptions look;
  look.width = args.width;
  look.height = args.height;
  Pointer pointer;
  std::size_t next_view = 0;
  // This frame and the last one sent, kept between frames (their storage is reused).
  render::Image img, previous;
  // The panel's widgets are drawn when what they show changed, else at most 5 times a second
  // (ui/kept_panel.hpp): what they showed when last drawn.
  ui::KeptPanel kept_panel(0.2);
  auto panel_shows = [&] {
    return std::make_tuple(latest.scene.get(), latest.paused, latest.speed, latest.notice, latest.error, pv.view, pv.colour,
                           pv.message, pv.recording);
  };
  decltype(panel_shows()) panel_shown{};
  long rendered = 0;
  int viewers = 0;
  view::NodeScalar scale_of = view::NodeScalar::none;
  double scale_lo = NAN, scale_hi = NAN, scale_t = 0;
  const float panel_width = ui::panel_column_width(pv.width_fraction, args.width);

  // Recording: every change the solver applied since t* = 0 (or the last reset) is kept, since a
  // replay must start from t* = 0; view and camera changes are kept from the Record press on.
  ui::LiveRecording log;
  bool recording = false;
  int recordings = 0;
  std::string last_recording;
  Look recorded_look;
  auto take_applied = [&] {
    for (const run::Command& c : session.take_applied()) {
      if (c.kind == run::Command::Kind::reset) {
        // The clock went back to 0: what was changed so far now holds from t* = 0.
        ui::LiveRecording net;
        for (ui::Change ch : log.timeline) ch.t = 0, net.add(ch);
        log.timeline = net.timeline;
        continue;
      }
      if (auto ch = change_of(c)) log.add(*ch);
    }
  };
  auto look_now = [&] {
    return Look{pv.view, pv.colour, look.orbit.azimuth_deg, look.orbit.elevation_deg, look.orbit.distance};
  };
  auto toggle_record = [&] {
    take_applied();
    if (!recording) {
      recording = true;
      recorded_look = look_now();
      ui::Change ch;
      ch.t = latest.t_star;
      ch.view = pv.view, ch.colour = pv.colour;
      ch.azimuth = look.orbit.azimuth_deg, ch.elevation = look.orbit.elevation_deg, ch.distance = look.orbit.distance;
      log.add(ch);
      pv.message = "recording since t* = " + std::to_string(latest.t_star);
      return;
    }
    recording = false;
    if (!(latest.t_star > 0)) {
      pv.message = "nothing recorded: press Play first (a recording needs t* > 0)";
      return;
    }
    ui::LiveRecording r = log;
    r.description = "live session of " + fs::path(scene_path).filename().string() + " recorded by rbcx serve";
    r.scene_path = fs::absolute(scene_path).string();
    r.overrides = overrides;
    r.t_end = latest.t_star;
    r.width = args.width, r.height = args.height;
    last_recording = out + "/recording_" + std::to_string(++recordings) + ".toml";
    try {
      write_whole(last_recording, ui::recording_text(r));
      pv.message = "recorded to " + last_recording + " (t* = 0 to " + std::to_string(r.t_end) + ")";
      std::printf("rbcx serve: recorded %s\n", last_recording.c_str());
      std::fflush(stdout);
    } catch (const std::exception& e) {
      pv.message = std::string("recording not written: ") + e.what();
    }
  };
  const bool debug = std::getenv("RBCX_SERVE_DEBUG") != nullptr;
  auto widgets = [&] {
    last_actions = ui::draw_panel(latest, pv, args.width, args.height, &edits);
    if (debug && last_actions.G) std::fprintf(stderr, "serve: panel G -> %g\n", *last_actions.G);
    apply_actions(last_actions, latest, session, pv, look);
    if (last_actions.toggle_record) toggle_record();
    pv.recording = recording;
  };
  // The solver's frames are drawn --fps times a second at most (the newest wins; live frames may
  // drop): each costs the solver CPU time on a machine it shares. Input and a new viewer are
  // answered at once.
  using clock = std::chrono::steady_clock;
  const auto frame_interval = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / args.fps));
  auto last_drawn = clock::now() - frame_interval;
  bool frame_due = false;
  while (!serve_stop()) {
    bool dirty = false;
    run::Frame f;
    while (session.try_next(f, &ended)) latest = std::move(f), have = frame_due = true;
    // A viewer came or went: the newcomer needs the present picture.
    if (const int c = server->clients(); c != viewers) viewers = c, dirty = true, kept_panel.forget();
    if (ended && !have) break;
    const auto since = clock::now() - last_drawn;
    if (frame_due && (since >= frame_interval || ended)) dirty = true;
    const int wait_ms =
        dirty ? 0
        : frame_due ? static_cast<int>(std::clamp<long>(std::chrono::duration_cast<std::chrono::milliseconds>(frame_interval - since).count(), 0, 20))
                    : 20;
    const std::vector<InputEvent> events = server->take_events(wait_ms);
    if (!have) continue;
    // A recording's view and camera changes, at the first frame at or after their t*.
    while (next_view < timeline.size() && timeline[next_view].t <= latest.t_star + 1e-9) {
      const ui::Change& c = timeline[next_view++];
      if (c.view) pv.view = *c.view;
      if (c.colour) pv.colour = *c.colour, look.colour = view::parse_node_scalar(*c.colour);
      if (c.flow) look.flow = view::parse_flow(*c.flow);
      if (c.azimuth) look.orbit.azimuth_deg = *c.azimuth;
      if (c.elevation) look.orbit.elevation_deg = *c.elevation;
      if (c.distance) look.orbit.distance = *c.distance;
      dirty = true;
    }
    pv.paused = latest.paused;
    pv.speed = latest.speed;
    // Input: into ImGui, one frame per press or release; drags outside the panel orbit.
    if (!events.empty()) dirty = true;
    if (debug)
      for (const InputEvent& e : events)
        std::fprintf(stderr, "serve: event %d at %.1f %.1f button %d\n", static_cast<int>(e.kind), e.x, e.y, e.button);
    take_input(events, args.width - panel_width, look.orbit, pointer, renderer, args.width, args.height, widgets);
    take_applied();
    // View and camera changes go into the recording at the frame where they show.
    if (recording) {
      const Look now = look_now();
      if (!(now == recorded_look)) {
        ui::Change ch;
        ch.t = latest.t_star;
        if (now.view != recorded_look.view) ch.view = now.view;
        if (now.colour != recorded_look.colour) ch.colour = now.colour;
        if (now.azimuth != recorded_look.azimuth || now.elevation != recorded_look.elevation ||
            now.distance != recorded_look.distance)
          ch.azimuth = now.azimuth, ch.elevation = now.elevation, ch.distance = now.distance;
        log.add(ch);
        recorded_look = now;
      }
    }
    if (!dirty) continue;
    last_drawn = clock::now(), frame_due = false;
    // Nobody watching: no pixels (the status still follows the solver, below).
    const bool watched = server->clients() > 0;
    const auto r0 = std::chrono::steady_clock::now();
    if (watched) {
      const run::CoreLoan::Borrow core(loan);
      // The frame: the cell on the left, the panel on the right (as `rbcx play` lays it out).
      view::ViewOptions o = look;
      // A colour map keeps one scale over the run (since it was chosen, or the cell restarted),
      // so colours compare from frame to frame.
      if (look.colour != view::NodeScalar::none) {
        if (look.colour != scale_of || latest.t_star < scale_t) scale_of = look.colour, scale_lo = scale_hi = NAN;
        const auto [lo, hi] = view::colour_range({&latest.snapshot}, look.colour);
        scale_lo = std::isfinite(scale_lo) ? std::min(scale_lo, lo) : lo;
        scale_hi = std::isfinite(scale_hi) ? std::max(scale_hi, hi) : hi;
        scale_t = latest.t_star;
        o.colour_lo = scale_lo, o.colour_hi = scale_hi, o.colour_scale = "over the run";
      }
      const view::Frame frame = ui::view_in_frame(latest.snapshot, o, pv.view, args.width - static_cast<int>(panel_width),
                                                  args.width, args.height);
      const auto r1 = std::chrono::steady_clock::now();
      const bool panel_changed = !events.empty() || last_actions.popup_open || panel_shows() != panel_shown;
      if (kept_panel.due(panel_changed, args.width, args.height, r1)) {
        renderer.render_into(frame, img, widgets);
        kept_panel.keep(img, last_actions.window, r1);
        panel_shown = panel_shows();  // after the widgets ran: what they drew
      } else {
        renderer.render_into(frame, img);
        kept_panel.paste(img);
      }
      ++rendered;
      if (debug && rendered % 30 == 0)
        std::fprintf(stderr, "serve: draw lists %.1f ms, render %.1f ms\n",
                     std::chrono::duration<double, std::milli>(r1 - r0).count(),
                     std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r1).count());
    } else {
      renderer.ui_only(args.width, args.height, widgets);  // keeps the panel's widget map current
    }
    const double render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r0).count();
    {
      std::lock_guard<std::mutex> g(status_mutex);
      const scene::Scene& sc = *latest.scene;
      status.t_star = latest.t_star, status.steps = latest.steps, status.frame_index = latest.index;
      status.paused = latest.paused, status.speed = latest.speed;
      status.G = sc.G, status.Re = sc.Re, status.Re_auto = sc.Re_auto, status.theta0_deg = sc.theta0_deg;
      status.bending = sc.bending, status.mesh_level = sc.mesh_level, status.kernel = sc.kernel;
      status.regime = sim::describe(latest.regime);
      status.notice = latest.notice, status.error = latest.error, status.results = out + "/results.h5";
      status.effects.clear();
      for (const sim::EffectInfo& e : sim::effect_table) status.effects.push_back({e.name, sim::has(sc.effects, e.effect)});
      status.stages = latest.stages;
      status.schedule = latest.schedule;
      status.measured_steps_per_second = latest.measured_steps_per_second;
      status.model_seconds_per_tstar = latest.model_seconds_per_tstar;
      view_status(status, pv.view, pv.colour, look.orbit, args, last_actions.window, last_actions.widgets, rendered, encoder,
                  render_ms);
      status.recording = recording, status.last_recording = last_recording;
    }
    // Only a picture that changed goes out.
    if (watched && img.rgba != previous.rgba) {
      std::swap(previous, img);
      encoder.submit(previous);
    }
  }
  // A recording still open is written, whole, before the session stops.
  if (recording) toggle_record();
  std::printf("rbcx serve: stopping (%s); results in %s\n", serve_stop() ? "signal" : "the run ended", out.c_str());
  session.stop();
  return 0;
}

}  // namespace

int cmd_serve(int argc, char** argv) {
  ServeArgs a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError{"serve", arg + " needs a value"};
      return argv[++i];
    };
    auto integer = [&](const std::string& v, int lo, int hi) {
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end || n < lo || n > hi)
        throw UsageError{"serve", arg + " needs a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                                      ", got '" + v + "'"};
      return static_cast<int>(n);
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(serve_usage, stdout);
      return 0;
    } else if (arg == "--port") {
      a.port = integer(value(), 0, 65535);
    } else if (arg == "--host") {
      a.host = value();
    } else if (arg == "--set") {
      a.overrides.push_back(value());
    } else if (arg == "--out") {
      a.out = value();
    } else if (arg == "--threads") {
      a.threads = integer(value(), 0, 1024);
    } else if (arg == "--fps") {
      a.fps = integer(value(), 1, 60);
    } else if (arg == "--size") {
      const std::string v = value();
      const std::size_t x = v.find('x');
      if (x == std::string::npos) throw UsageError{"serve", "--size needs WxH, e.g. 1280x720; got '" + v + "'"};
      a.width = integer(v.substr(0, x), 320, 3840);
      a.height = integer(v.substr(x + 1), 240, 2160);
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"serve", "unknown option '" + arg + "'"};
    } else if (a.path.empty()) {
      a.path = arg;
    } else {
      throw UsageError{"serve", "serves one scene or recording; got a second one, '" + arg + "'"};
    }
  }
  try {
    return serve(a);
  } catch (const ui::RecordingError& e) {
    std::fprintf(stderr, "rbcx serve: %s\n", e.what());
    return 1;
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "rbcx serve: %s\n", e.what());
    return 1;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "rbcx serve: %s\n", e.what());
    return 1;
  }
}

}  // namespace rbcx::app
