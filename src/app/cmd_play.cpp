// `rbcx play RECORDING.toml [--out DIR] [--preset NAME]`, `rbcx play --list`, and `rbcx` with no
// arguments: a recording played headless into frames, a movie and results files.
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/folder_lock.hpp"
#include "app/results_view.hpp"
#include "app/run_output.hpp"
#include "render/movie.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "ui/panel.hpp"
#include "ui/recording.hpp"
#include "run/session.hpp"
#include "scene/validity.hpp"
#include "view/views.hpp"

namespace rbcx::app {

namespace fs = std::filesystem;

namespace {

const char* play_usage =
    "usage: rbcx play RECORDING.toml [--out DIR] [--preset NAME]\n"
    "       rbcx play --list\n"
    "Plays a recording headless: the scene is simulated on a solver thread while every frame time's\n"
    "snapshot is rendered with the panel, into DIR/frames/*.png, DIR/movie.mp4 and DIR/results.h5\n"
    "(DIR defaults to rbcx-out/NAME). Frames are lossless and deterministic: the same recording\n"
    "gives the same frames on any machine. --preset picks one of the recording's presets (e.g.\n"
    "quick: coarse meshes, minutes; full: the paper's resolution). --list describes recordings/.\n";

std::atomic<int> play_signal{0};
extern "C" void on_play_signal(int sig) { play_signal = sig; }

// Where the shipped recordings are: ./recordings, else the source tree's.
fs::path recordings_dir() {
  if (fs::is_directory("recordings")) return "recordings";
  return fs::path(RBCX_SOURCE_DIR) / "recordings";
}

int list_recordings() {
  const fs::path dir = recordings_dir();
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::printf("recordings in %s:\n", dir.string().c_str());
  for (const fs::path& p : files) {
    try {
      const ui::Recording r = ui::load_recording(p.string());
      std::string presets;
      for (const std::string& s : r.presets) presets += (presets.empty() ? "" : ", ") + s;
      std::printf("  %-40s %s%s\n", fs::relative(p, dir).string().c_str(), r.description.c_str(),
                  presets.empty() ? "" : (" [presets: " + presets + "]").c_str());
    } catch (const std::exception& e) {
      std::printf("  %-40s (invalid: %s)\n", fs::relative(p, dir).string().c_str(), e.what());
    }
  }
  return 0;
}

// What the renderer shows, changed by the timeline's view entries at frame times.
struct Look {
  view::ViewOptions options;
  std::string view = "3d";
  bool panel = true;
};

void apply_look(const ui::Change& c, Look& l) {
  if (c.view) l.view = *c.view;
  if (c.colour) l.options.colour = view::parse_node_scalar(*c.colour);
  if (c.flow) l.options.flow = view::parse_flow(*c.flow);
  if (c.azimuth) l.options.orbit.azimuth_deg = *c.azimuth;
  if (c.elevation) l.options.orbit.elevation_deg = *c.elevation;
  if (c.distance) l.options.orbit.distance = *c.distance;
  if (c.panel) l.panel = *c.panel;
}

}  // namespace

void yield_to_solver() {
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
}

int play(const std::string& path, std::string out, const std::string& preset) {
  // Everything is parsed and checked before any simulation starts.
  const ui::Recording rec = ui::load_recording(path, preset);
  if (out.empty()) out = (fs::path("rbcx-out") / fs::path(path).stem()).string();
  std::vector<ui::Variant> variants = rec.variants;
  if (variants.empty()) variants.push_back({"", {}});
  const int n = static_cast<int>(variants.size());

  // The timeline: cell changes go to the sessions (applied by the solver at their t*); view
  // changes are applied here, at the first frame at or after their t*.
  const std::vector<run::Command> cell_changes = ui::cell_commands(rec.timeline);

  // Frames need velocity slices only if some view shows streamlines: the look at the first frame
  // (after the timeline's t* = 0 entries) or any later change to a streamline mode.
  bool frame_slices = false;
  {
    Look l;
    for (const ui::Change& c : rec.timeline)
      if (c.t <= 0) apply_look(c, l);
    frame_slices = l.options.flow != view::Flow::off;
    for (const ui::Change& c : rec.timeline)
      if (c.t > 0 && c.flow && view::parse_flow(*c.flow) != view::Flow::off) frame_slices = true;
  }

  std::optional<FolderLock> writer;  // outlives the sessions and their outputs
  std::vector<std::unique_ptr<run::Session>> sessions;
  std::vector<std::unique_ptr<ResultsObserver>> outputs;
  for (int k = 0; k < n; ++k) {
    std::vector<std::string> ov = rec.overrides;
    ov.insert(ov.end(), variants[k].overrides.begin(), variants[k].overrides.end());
    run::SessionOptions so;
    so.frame_every = rec.every;
    so.t_end = rec.t_end;
    so.lossless = true;
    so.threads = n > 1 ? 1 : 0;
    so.timeline = cell_changes;
    so.frame_slices = frame_slices;
    if (rec.results) {
      // results.h5 (results_2.h5, ... for more variants); a restarted cell (new mesh or theta0)
      // continues in results_restart1.h5, ...
      outputs.push_back(std::make_unique<ResultsObserver>(
          [out, k](int cell) {
            std::string name = k == 0 ? "results" : "results_" + std::to_string(k + 1);
            if (cell > 0) name += "_restart" + std::to_string(cell);
            return out + "/" + name + ".h5";
          },
          true));
      so.observers.push_back(outputs.back().get());
    }
    sessions.push_back(std::make_unique<run::Session>(rec.scene_path, ov, so));
  }
  // Every scene parsed: only now is anything written, by this process alone.
  writer.emplace(out, "play");
  // The same warnings as `rbcx check` gives for each cell's scene.
  for (int k = 0; k < n; ++k)
    for (const std::string& w : scene::warnings(sessions[static_cast<std::size_t>(k)]->initial_scene()))
      std::fprintf(stderr, "warning: %s%s\n", n > 1 && !variants[k].label.empty() ? (variants[k].label + ": ").c_str() : "",
                   w.c_str());

  const double t_end = rec.t_end > 0 ? rec.t_end : sessions.front()->initial_scene().t_end;
  const long expected = static_cast<long>(std::floor(t_end / rec.every + 1e-9)) + 1;
  std::printf("rbcx play %s: %d cell%s, t* = 0 to %g, a frame every %g t* (%ld frames), %dx%d -> %s\n", path.c_str(), n,
              n > 1 ? "s side by side" : "", t_end, rec.every, expected, rec.width, rec.height, out.c_str());
  std::fflush(stdout);

  // The solver threads start first, at normal priority; then this (rendering) thread steps back,
  // and what it starts after (llvmpipe's threads, the PNG writer, ffmpeg) inherits that, so on a
  // busy machine frames yield to the solver rather than the other way round.
  for (auto& s : sessions) s->start();
  yield_to_solver();
  render::Renderer renderer;
  std::unique_ptr<render::MovieWriter> movie;
  if (rec.movie) movie = std::make_unique<render::MovieWriter>(out + "/movie.mp4", rec.width, rec.height,
                                                                rec.tstar_per_second / rec.every);
  if (rec.frames) fs::create_directories(out + "/frames");
  render::AsyncPngWriter pngs(rec.png_small ? render::png_small : render::png_fast);
  std::signal(SIGINT, on_play_signal);
  std::signal(SIGTERM, on_play_signal);

  Look look;
  look.options.width = rec.width;
  look.options.height = rec.height;
  std::size_t next_change = 0;
  long frames = 0;
  std::string error;
  std::vector<run::Frame> fr(static_cast<std::size_t>(n));
  for (bool more = true; more && !play_signal;) {
    for (int k = 0; k < n; ++k) more = sessions[k]->next(fr[static_cast<std::size_t>(k)]) && more;
    if (!more) break;
    for (const run::Frame& f : fr)
      if (!f.error.empty()) error = f.error;
    if (!error.empty()) break;
    while (next_change < rec.timeline.size() && rec.timeline[next_change].t <= fr[0].t_star + 1e-9)
      apply_look(rec.timeline[next_change++], look);
    // The frame: one cell with the panel beside it, or the variants side by side.
    view::Frame frame;
    std::function<void()> widgets;
    if (n == 1) {
      view::ViewOptions o = look.options;
      const run::Frame& f = fr[0];
      frame = look.view == "profile" ? view::view_profile(f.snapshot, o) : view::view_3d(f.snapshot, o);
      if (look.panel) {
        // The panel takes the right of the frame: draw the cell in the rest.
        const float pw = std::max(260.0f, 0.27f * rec.width) + 16;
        view::ViewOptions narrow = o;
        narrow.width = rec.width - static_cast<int>(pw);
        view::Frame left = look.view == "profile" ? view::view_profile(f.snapshot, narrow) : view::view_3d(f.snapshot, narrow);
        frame.panels = left.panels;
        ui::PanelView pv;
        pv.view = look.view;
        pv.colour = view::name(look.options.colour);
        widgets = [&f, pv, &rec] { ui::draw_panel(f, pv, rec.width, rec.height); };
      }
    } else {
      std::vector<view::Snapshot> shots;
      for (const run::Frame& f : fr) shots.push_back(f.snapshot);
      frame = view::view_montage(shots, look.options, look.view != "profile");
      for (int k = 0; k < n; ++k) {
        view::Panel& p = frame.panels[static_cast<std::size_t>(k)];
        p.overlay.texts.back().text = variants[k].label.empty() ? p.overlay.texts.back().text
                                                                : variants[k].label + "   " + p.overlay.texts.back().text;
      }
    }
    render::Image img = renderer.render(frame, widgets);
    if (movie) movie->add(img);
    if (rec.frames) {
      char name[40];
      std::snprintf(name, sizeof name, "/frames/frame_%05ld.png", frames);
      pngs.write(out + name, std::move(img));
    }
    ++frames;
    if (fr[0].last) break;
  }
  for (auto& s : sessions) s->stop();
  pngs.flush();
  if (!error.empty() || play_signal) {
    movie.reset();  // an unfinished movie is not left behind
    std::fprintf(stderr, "rbcx play: %s after %ld frames; results so far are in %s\n",
                 error.empty() ? "interrupted" : ("stopped: " + error).c_str(), frames, out.c_str());
    return error.empty() ? 128 + play_signal : 3;
  }
  if (movie) movie->finish();
  std::printf("done: %ld frames%s%s%s\n", frames, rec.frames ? ", frames/" : "", rec.movie ? ", movie.mp4" : "",
              rec.results ? ", results.h5" : "");
  // What the views and outputs asked for: slices for streamlines in frames, and in snapshots.
  long slices_frames = 0, slices_results = 0;
  for (const auto& s : sessions) slices_frames += s->frame_slices();
  for (const auto& o : outputs) slices_results += o->slices();
  std::printf("velocity slices: %ld for frames, %ld for results snapshots\n", slices_frames, slices_results);
  // The figures, drawn from the results files just written (the first file of each variant).
  if (!rec.figures.empty()) {
    std::vector<std::unique_ptr<io::ResultsReader>> files;
    std::vector<const io::ResultsReader*> all;
    std::vector<std::string> labels;
    for (int k = 0; k < n; ++k) {
      files.push_back(std::make_unique<io::ResultsReader>(out + "/" + (k == 0 ? "results" : "results_" + std::to_string(k + 1)) + ".h5"));
      all.push_back(files.back().get());
      labels.push_back(variants[k].label);
    }
    for (const ui::Figure& fig : rec.figures) {
      FigureSpec spec;
      spec.view = fig.view;
      spec.times = fig.times;
      spec.options.width = rec.width;
      spec.options.height = rec.height;
      spec.options.colour = view::parse_node_scalar(fig.colour);
      spec.options.flow = view::parse_flow(fig.flow);
      spec.montage_3d = fig.montage_3d;
      spec.labels = labels;
      const std::vector<const io::ResultsReader*> runs = fig.all_runs ? all : std::vector<const io::ResultsReader*>{all.front()};
      const std::string png = out + "/" + fig.name + ".png";
      render::write_png(png, renderer.render(figure_frame(runs, spec)), render::png_small);
      std::printf("wrote %s\n", png.c_str());
    }
  }
  return 0;
}

int cmd_play(int argc, char** argv) {
  std::string path, out, preset;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw UsageError{"play", arg + " needs a value"};
      return argv[++a];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(play_usage, stdout);
      return 0;
    } else if (arg == "--list") {
      return list_recordings();
    } else if (arg == "--out") {
      out = value();
    } else if (arg == "--preset") {
      preset = value();
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"play", "unknown option '" + arg + "'"};
    } else if (path.empty()) {
      path = arg;
    } else {
      throw UsageError{"play", "plays one recording; got a second one, '" + arg + "'"};
    }
  }
  if (path.empty()) throw UsageError{"play", "needs a recording (rbcx play --list shows them)"};
  try {
    return play(path, out, preset);
  } catch (const ui::RecordingError& e) {
    std::fprintf(stderr, "rbcx play: %s\n", e.what());
    return 1;
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "rbcx play: %s\n", e.what());
    return 1;
  }
}

// `rbcx` alone: the default recording at its quick preset into ./rbcx-out/.
int cmd_default() {
  const std::string rec = (recordings_dir() / "default.toml").string();
  std::printf("rbcx: playing %s (quick preset) into rbcx-out/ -- `rbcx --help` lists the commands\n", rec.c_str());
  try {
    return play(rec, "rbcx-out", "quick");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rbcx: %s\n", e.what());
    return 1;
  }
}

}  // namespace rbcx::app
