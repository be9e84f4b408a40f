// `rbcx render RESULTS.h5 --view 3d|profile|montage|plot ...`: figures, frame sequences and movies
// from saved results, without simulating.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/results_view.hpp"
#include "io/results_reader.hpp"
#include "render/movie.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "view/views.hpp"

namespace rbcx::app {

namespace {

const char* render_usage =
    "usage: rbcx render RESULTS.h5 [MORE.h5...] [--view 3d|profile|montage|plot] [--t T[,T...]]\n"
    "                   [--size WxH] [--out FIG.png] [--frames DIR] [--movie OUT.mp4]\n"
    "                   [--colour none|tension|area|height] [--wireframe] [--flow lab|disturbance|off]\n"
    "                   [--azimuth DEG] [--elevation DEG] [--distance R] [--montage-3d]\n"
    "                   [--reference CURVES.csv]... [--tstar-per-second S] [--msaa N] [--no-caption]\n"
    "Renders saved results headless (OSMesa), without simulating.\n"
    "  --view      3d (default): the shaded membrane, marker, shear-plane streamlines;\n"
    "              profile: the cross-section with z = 0 and the marker (seed Figs. 11, 14);\n"
    "              montage: profiles (or 3-D views with --montage-3d) at several t*;\n"
    "              plot: D_xy(t*) and theta(t*); further results files and --reference CSVs\n"
    "              (header t_star,D_xy and/or theta_deg) are overlaid.\n"
    "  --t         the snapshot time (default: the last); for montage a list (default: 4 times);\n"
    "              for plot the t* window FROM,TO (default: the whole run)\n"
    "  --out       the figure (default: DIR/VIEW.png next to the results file)\n"
    "  --frames    every snapshot as DIR/frame_00000.png, ... (3d or profile view)\n"
    "  --movie     every snapshot as an H.264 movie; --tstar-per-second (default 1) sets its pace,\n"
    "              so its length depends on t*, not on this machine's speed\n"
    "  --flow      streamlines in the lab frame, of the disturbance (u minus the imposed shear), or none\n";

double number(const std::string& flag, const std::string& v, double lo, double hi) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !(x >= lo && x <= hi)) {
    std::ostringstream m;
    m << flag << " takes a number in [" << lo << ", " << hi << "], got '" << v << "'";
    throw UsageError{"render", m.str()};
  }
  return x;
}

std::vector<double> number_list(const std::string& flag, const std::string& v) {
  std::vector<double> out;
  std::stringstream ss(v);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(number(flag, item, -1e300, 1e300));
  if (out.empty()) throw UsageError{"render", flag + " needs at least one value"};
  return out;
}

// The largest frame accepted: 8192 per edge, and at most 64 Mpixel (with 4x MSAA the
// framebuffers then take about 2.5 GB).
constexpr int max_edge = 8192;
constexpr double max_pixels = 64e6;

void parse_size(const std::string& v, int& w, int& h) {
  const auto x = v.find('x');
  bool ok = x != std::string::npos;
  if (ok) {
    const std::string a = v.substr(0, x), b = v.substr(x + 1);  // alive while strtol's end pointers are
    char* e1 = nullptr;
    char* e2 = nullptr;
    const long lw = std::strtol(a.c_str(), &e1, 10), lh = std::strtol(b.c_str(), &e2, 10);
    ok = !a.empty() && !b.empty() && !*e1 && !*e2 && lw >= 16 && lh >= 16 && lw <= 1000000 && lh <= 1000000;
    w = static_cast<int>(lw);
    h = static_cast<int>(lh);
  }
  if (!ok) throw UsageError{"render", "--size takes WIDTHxHEIGHT, each at least 16, e.g. 1280x720; got '" + v + "'"};
  if (w > max_edge || h > max_edge || static_cast<double>(w) * h > max_pixels)
    throw UsageError{"render", "--size " + v + " is too large: at most " + std::to_string(max_edge) +
                                   " pixels per edge and 64 million pixels in all"};
}

}  // namespace

int cmd_render(int argc, char** argv) {
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::fputs(render_usage, stdout);
    return 0;
  }
  std::vector<std::string> files, references;
  std::string view_name = "3d", out, frames_dir, movie;
  std::vector<double> times;
  view::ViewOptions vo;
  bool montage_3d = false;
  double tstar_per_second = 1.0;
  int msaa = 4;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw UsageError{"render", arg + " needs a value"};
      return argv[++a];
    };
    if (arg == "--view") {
      view_name = value();
      if (view_name != "3d" && view_name != "profile" && view_name != "montage" && view_name != "plot")
        throw UsageError{"render", "--view takes 3d, profile, montage or plot; got '" + view_name + "'"};
    } else if (arg == "--t") {
      times = number_list("--t", value());
    } else if (arg == "--size") {
      parse_size(value(), vo.width, vo.height);
    } else if (arg == "--out") {
      out = value();
    } else if (arg == "--frames") {
      frames_dir = value();
    } else if (arg == "--movie") {
      movie = value();
    } else if (arg == "--colour" || arg == "--color") {
      try {
        vo.colour = view::parse_node_scalar(value());
      } catch (const std::invalid_argument& e) {
        throw UsageError{"render", std::string("--colour: ") + e.what()};
      }
    } else if (arg == "--wireframe") {
      vo.wireframe = true;
    } else if (arg == "--flow") {
      try {
        vo.flow = view::parse_flow(value());
      } catch (const std::invalid_argument& e) {
        throw UsageError{"render", std::string("--flow: ") + e.what()};
      }
    } else if (arg == "--azimuth") {
      vo.orbit.azimuth_deg = static_cast<float>(number(arg, value(), -360, 360));
    } else if (arg == "--elevation") {
      vo.orbit.elevation_deg = static_cast<float>(number(arg, value(), -89, 89));
    } else if (arg == "--distance") {
      vo.orbit.distance = static_cast<float>(number(arg, value(), 1.5, 100));
    } else if (arg == "--montage-3d") {
      montage_3d = true;
    } else if (arg == "--reference") {
      references.push_back(value());
    } else if (arg == "--tstar-per-second") {
      tstar_per_second = number(arg, value(), 1e-3, 1e3);
    } else if (arg == "--msaa") {
      msaa = static_cast<int>(number(arg, value(), 1, 16));
    } else if (arg == "--no-caption") {
      vo.caption = false;
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"render", "unknown option '" + arg + "'"};
    } else {
      files.push_back(arg);
    }
  }
  if (files.empty()) throw UsageError{"render", "needs a results file (e.g. rbcx-out/results.h5)"};
  if (files.size() > 1 && view_name != "plot")
    throw UsageError{"render", "several results files can only be overlaid in --view plot"};
  if ((!frames_dir.empty() || !movie.empty()) && view_name != "3d" && view_name != "profile")
    throw UsageError{"render", "--frames and --movie render every snapshot in --view 3d or profile"};
  if (!references.empty() && view_name != "plot") throw UsageError{"render", "--reference curves go with --view plot"};
  // A plot's --t is its t* window, so a long run can be drawn over a paper's shorter axis.
  if (view_name == "plot" && !times.empty() && (times.size() != 2 || !(times[1] > times[0])))
    throw UsageError{"render", "--t for --view plot is the t* window FROM,TO (two increasing numbers)"};

  // Everything is read and checked before anything is drawn or written.
  std::vector<std::unique_ptr<io::ResultsReader>> runs;
  for (const std::string& f : files) runs.push_back(std::make_unique<io::ResultsReader>(f));
  const io::ResultsReader& r = *runs.front();
  const std::string dir = std::filesystem::path(files.front()).parent_path().string();
  if (out.empty() && frames_dir.empty() && movie.empty()) out = (dir.empty() ? "" : dir + "/") + view_name + ".png";
  if (!out.empty() && std::filesystem::is_directory(out)) throw UsageError{"render", "--out " + out + " is a folder; give a file name"};

  render::Renderer renderer(render::RendererOptions{msaa});
  auto frame_of = [&](std::size_t k) {
    const view::Snapshot s = load_snapshot(r, k);
    return view_name == "profile" ? view::view_profile(s, vo) : view::view_3d(s, vo);
  };
  if (!out.empty()) {
    if ((view_name == "3d" || view_name == "profile") && times.size() > 1)
      throw UsageError{"render", "--t takes one time for --view " + view_name};
    FigureSpec spec;
    spec.view = view_name;
    spec.times = times;
    spec.options = vo;
    spec.montage_3d = montage_3d;
    spec.references = references;
    std::vector<const io::ResultsReader*> rs;
    for (const auto& run : runs) rs.push_back(run.get());
    const view::Frame frame = figure_frame(rs, spec);
    render::write_png(out, renderer.render(frame), render::png_small);
    std::printf("wrote %s (%dx%d)\n", out.c_str(), frame.width, frame.height);
  }
  if (!frames_dir.empty() || !movie.empty()) {
    const std::vector<double>& t = r.snapshot_times();
    if (t.empty()) throw std::runtime_error(files.front() + ": no snapshots to animate");
    const double dt = t.size() > 1 ? (t.back() - t.front()) / (t.size() - 1) : 1.0;
    const double fps = tstar_per_second / dt;
    if (!frames_dir.empty()) std::filesystem::create_directories(frames_dir);
    std::unique_ptr<render::MovieWriter> mw;
    if (!movie.empty()) mw = std::make_unique<render::MovieWriter>(movie, vo.width, vo.height, fps);
    render::AsyncPngWriter pngs;
    for (std::size_t k = 0; k < t.size(); ++k) {
      render::Image img = renderer.render(frame_of(k));
      if (mw) mw->add(img);
      if (!frames_dir.empty()) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%05zu.png", k);
        pngs.write(frames_dir + name, std::move(img));
      }
    }
    pngs.flush();
    if (mw) {
      mw->finish();
      std::printf("wrote %s (%zu frames, %.3g frames/s = %g t* per second)\n", movie.c_str(), t.size(), fps, tstar_per_second);
    }
    if (!frames_dir.empty()) std::printf("wrote %zu frames to %s\n", t.size(), frames_dir.c_str());
  }
  return 0;
}

}  // namespace rbcx::app
