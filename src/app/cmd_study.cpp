// `rbcx study cost SCENE ...`: what accuracy costs in time. Runs a ladder of resolutions of one
// scene (mesh level with its matched lattice, lattice resolution, delta kernel) to a common t*,
// each as its own `rbcx run` child (own memory, own OpenMP team), then tabulates seconds per
// step and per t*, total time, peak memory and the errors of D_xy and theta against the finest
// run and a published value where there is one; draws error against cost with the Pareto front;
// fits the cost model (sim/cost.hpp) and judges it on each run it was not fitted on.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "app/child_process.hpp"
#include "app/commands.hpp"
#include "app/cost_model_file.hpp"
#include "app/study_rows.hpp"
#include "coupling/delta.hpp"
#include "io/results_reader.hpp"
#include "membrane/mesh.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "study/cost_fit.hpp"
#include "study/pareto.hpp"
#include "study/published.hpp"
#include "view/chart.hpp"

namespace rbcx::app {

namespace {
const char* study_usage =
    "usage: rbcx study cost SCENE [--set section.key=value]... [--levels 2,3,4] [--resolutions match,...]\n"
    "                             [--kernels 2,4] [--precisions double,single] [--t T] [--out DIR]\n"
    "                             [--size WxH]\n"
    "Runs every combination of mesh level, lattice resolution, delta kernel and precision on SCENE up to\n"
    "t* = T, one `rbcx run` each (DIR/runs/NAME/), and writes to DIR:\n"
    "  cost.md, cost.csv   seconds per step and per t*, total seconds, peak memory, D_xy and theta\n"
    "                      at T, their errors against the finest run (and a published D where the\n"
    "                      notes have one), the cost model's prediction of each run\n"
    "  cost.png            max |D_xy error| against seconds per t*, log-log, Pareto front marked\n"
    "  cost_model.toml     the fitted cost model, for `rbcx check --cost-model`\n"
    "  --levels L,...        mesh levels 0-5 (default 2,3,4), each with its matched lattice\n"
    "  --resolutions R,...   R in lattice units, or match (default: match)\n"
    "  --kernels K,...       delta kernels 2, 3, 4 (default: the scene's)\n"
    "  --precisions P,...    double, single: the populations' precision (default: the scene's)\n"
    "  --t T                 compare at t* = T (default: the scene's t_end, at most 2)\n"
    "  --out DIR             default study-cost\n"
    "The finest run is the one with the most membrane nodes, then lattice cells, then kernel\n"
    "points, then double precision. Exit 0 when every run finished, 1 when one failed (its row says why).\n";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string x; std::getline(in, x, ',');)
    if (!x.empty()) out.push_back(x);
  return out;
}

std::string format(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void write_whole(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out.flush()) throw std::runtime_error(path + ": cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": cannot write");
}

struct Options {
  std::string scene_path, out = "study-cost";
  std::vector<std::string> sets, levels{"2", "3", "4"}, resolutions{"match"}, kernels, precisions;
  double t = 0;
  int width = 1280, height = 720;
};

Options parse_options(int argc, char** argv) {
  Options o;
  auto value = [&](int& a, const char* flag) -> std::string {
    if (a + 1 >= argc) throw UsageError{"study", std::string(flag) + " needs a value"};
    return argv[++a];
  };
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--set") o.sets.push_back(value(a, "--set"));
    else if (arg == "--levels") o.levels = split(value(a, "--levels"));
    else if (arg == "--resolutions") o.resolutions = split(value(a, "--resolutions"));
    else if (arg == "--kernels") o.kernels = split(value(a, "--kernels"));
    else if (arg == "--precisions") o.precisions = split(value(a, "--precisions"));
    else if (arg == "--out") o.out = value(a, "--out");
    else if (arg == "--t") {
      const std::string v = value(a, "--t");
      char* end = nullptr;
      o.t = std::strtod(v.c_str(), &end);
      if (*end || !(o.t > 0)) throw UsageError{"study", "--t must be a positive t*, got '" + v + "'"};
    } else if (arg == "--size") {
      const std::string v = value(a, "--size");
      if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 320 || o.height < 240 ||
          o.width > 8192 || o.height > 8192)
        throw UsageError{"study", "--size must be WxH between 320x240 and 8192x8192, got '" + v + "'"};
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"study", "unknown option '" + arg +
                                    "' (options: --set, --levels, --resolutions, --kernels, --precisions, --t, --out, --size)"};
    } else if (o.scene_path.empty()) {
      o.scene_path = arg;
    } else {
      throw UsageError{"study", "one scene file only (got '" + o.scene_path + "' and '" + arg + "')"};
    }
  }
  if (o.scene_path.empty()) throw UsageError{"study", "needs a scene file, e.g. assets/scenes/validation_G0.2.toml"};
  if (o.levels.empty() || o.resolutions.empty()) throw UsageError{"study", "--levels and --resolutions need values"};
  for (const std::string& l : o.levels)
    if (l.size() != 1 || l[0] < '0' || l[0] > '5')
      throw UsageError{"study", "--levels takes mesh levels 0-5 separated by commas, got '" + l + "'"};
  for (const std::string& p : o.precisions)
    if (p != "double" && p != "single")
      throw UsageError{"study", "--precisions takes double and single, got '" + p + "'"};
  for (std::string& k : o.kernels) {
    if (k == "2" || k == "3" || k == "4") k += "-point";
    if (!find_name(coupling::kernel_names, k))
      throw UsageError{"study", "--kernels takes 2, 3 and 4 (points of the delta kernel), got '" + k + "'"};
  }
  for (const std::string& r : o.resolutions) {
    char* end = nullptr;
    const double v = std::strtod(r.c_str(), &end);
    if (r != "match" && (*end || !(v > 0)))
      throw UsageError{"study", "--resolutions takes R in lattice units or match, got '" + r + "'"};
  }
  return o;
}

// The ladder: every level x resolution x kernel x precision, each a valid scene (checked before
// anything runs).
std::vector<Rung> ladder(const Options& o, const scene::Scene& base, double T) {
  std::vector<Rung> rungs;
  const std::vector<std::string> kernels = o.kernels.empty() ? std::vector<std::string>{base.kernel} : o.kernels;
  const std::vector<std::string> precisions =
      o.precisions.empty() ? std::vector<std::string>{base.precision} : o.precisions;
  for (const std::string& l : o.levels)
    for (const std::string& r : o.resolutions)
      for (const std::string& k : kernels)
      for (const std::string& prec : precisions) {
        Rung g;
        g.level = l[0] - '0';
        g.resolution = r;
        g.kernel = k;
        g.single = prec == "single";
        g.sets = o.sets;
        for (const std::string& s : std::vector<std::string>{"cell.mesh_level=" + l, "domain.resolution=" + (r == "match" ? "\"match\"" : r),
                              "domain.kernel=\"" + k + "\"", "domain.precision=\"" + prec + "\"", "run.t_end=" + format("%.17g", T),
                              "run.output_every=" + format("%.17g", std::min(base.output_every, T / 20)),
                              std::string("run.snapshot_every=0")})
          g.sets.push_back(s);
        const scene::Scene s = scene::load(o.scene_path, g.sets);  // throws SceneError
        const sim::RunSetup setup = scene::run_setup(s);
        const sim::LatticeUnits u = sim::derive(setup.flow);
        g.R = s.resolution;
        g.n = u.n;
        g.nodes = membrane::icosphere_nodes(g.level);
        g.points = sim::kernel_points(coupling::width(setup.kernel));
        g.steps_per_tstar = u.steps_per_tstar;
        g.predicted = sim::default_cost_model.seconds_per_step(std::pow(double(u.n), 3), g.nodes, g.points) *
                      std::ceil(T * u.steps_per_tstar);
        g.label = "L" + l + " R" + format("%.3g", g.R) + " " + k + (g.single ? " single" : "");
        g.name = "L" + l + "_R" + format("%.3g", g.R) + "_" + k.substr(0, 1) + "pt" + (g.single ? "_single" : "");
        rungs.push_back(g);
      }
  std::sort(rungs.begin(), rungs.end(), [](const Rung& a, const Rung& b) { return a.predicted < b.predicted; });
  return rungs;
}

void measure(Rung& g, const Options& o, const std::string& dir) {
  std::vector<std::string> args{"run", o.scene_path};
  for (const std::string& s : g.sets) args.insert(args.end(), {"--set", s});
  args.insert(args.end(), {"--out", dir});
  const ChildResult c = run_self(args, dir + "/log.txt");
  g.exit_code = c.exit_code;
  g.total = c.wall_seconds;
  g.peak_mb = c.peak_rss_mb;
  if (!g.ok()) {
    // The run's own last line says why (watchdog, signal, bad input).
    std::ifstream log(dir + "/log.txt");
    for (std::string line; std::getline(log, line);)
      if (!line.empty()) g.failure = line;
    return;
  }
  const io::ResultsReader r(dir + "/results.h5");
  g.t = r.series("t_star");
  // Time per step from the wall clock between the first output after t* = 0 and the last: the
  // steps and the per-output diagnostics a run pays, without its start-up (mesh, lattice set-up,
  // first touch of memory), which `total` keeps.
  const std::vector<double>& wall = r.series("wall_seconds");
  const std::size_t last = std::min(wall.size(), g.t.size()) - 1;
  if (last >= 2) {
    g.seconds_per_tstar = (wall[last] - wall[1]) / (g.t[last] - g.t[1]);
  } else {
    g.seconds_per_tstar = r.attribute("wall_seconds") / std::max(g.t.back(), 1e-12);
  }
  g.seconds_per_step = g.seconds_per_tstar / g.steps_per_tstar;
  g.D = r.series("D_xy");
  g.theta = r.series("theta_deg");
}

int study_cost(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  scene::Scene base;
  std::vector<Rung> rungs;
  double T = 0;
  try {
    base = scene::load(o.scene_path, o.sets);
    T = o.t > 0 ? o.t : std::min(base.t_end, 2.0);
    rungs = ladder(o, base, T);
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "rbcx study: %s\n", e.what());
    return 1;
  }
  mkdir(o.out.c_str(), 0755);
  mkdir((o.out + "/runs").c_str(), 0755);
  double predicted = 0;
  for (const Rung& g : rungs) predicted += g.predicted;
  std::printf("study cost: %s, %zu runs to t* = %g, ~%.3g s predicted (built-in cost model)\n", o.scene_path.c_str(),
              rungs.size(), T, predicted);

  for (std::size_t k = 0; k < rungs.size(); ++k) {
    Rung& g = rungs[k];
    const std::string dir = o.out + "/runs/" + g.name;
    mkdir(dir.c_str(), 0755);
    std::printf("[%zu/%zu] %s: %d nodes, %d^3 cells, ~%.3g s predicted ... ", k + 1, rungs.size(), g.label.c_str(),
                g.nodes, g.n, g.predicted);
    std::fflush(stdout);
    measure(g, o, dir);
    if (g.ok())
      std::printf("%.3g s (%.3g ms/step, %.0f MB)\n", g.total, 1e3 * g.seconds_per_step, g.peak_mb);
    else
      std::printf("failed (exit %d): %s\n", g.exit_code, g.failure.c_str());
    std::fflush(stdout);
    if (g.exit_code == 130 || g.exit_code == 143) {  // Ctrl-C / SIGTERM: stop the study here
      rungs.resize(k + 1);
      break;
    }
  }

  // The finest finished run is the reference of the errors.
  const Rung* fine = nullptr;
  for (const Rung& g : rungs)
    if (g.ok() && (!fine || std::make_tuple(g.nodes, g.n, g.points, !g.single) >
                                std::make_tuple(fine->nodes, fine->n, fine->points, !fine->single)))
      fine = &g;
  if (fine) compare(rungs, *fine, T);

  // The cost model, fitted on every finished run, and judged on each with the others' fit. It
  // has no term for the precision: with both in the ladder it is fitted on the double runs (the
  // built-in model's), and the single ones are shown against it.
  bool any_double = false;
  for (const Rung& g : rungs) any_double = any_double || (g.ok() && !g.single);
  std::vector<study::Measurement> m;
  std::vector<Rung*> measured;
  for (Rung& g : rungs)
    if (g.ok() && g.seconds_per_step > 0 && (!any_double || !g.single)) {
      m.push_back({std::pow(double(g.n), 3), double(g.nodes), g.points, g.seconds_per_step});
      measured.push_back(&g);
    }
  std::optional<sim::CostModel> model;
  if (m.size() >= 2) {
    model = study::fit_cost(m);
    const std::vector<double> loo = study::leave_one_out(m);
    for (std::size_t k = 0; k < measured.size(); ++k) {
      measured[k]->model = model->seconds_per_step(m[k].cells, m[k].nodes, m[k].kernel_points);
      measured[k]->loo = loo[k];
    }
    for (Rung& g : rungs)  // the runs it was not fitted on (single precision beside double)
      if (g.ok() && std::isnan(g.model)) g.model = model->seconds_per_step(std::pow(double(g.n), 3), g.nodes, g.points);
  }

  const std::optional<study::Published> pub = study::published_steady_D(base.shape, base.law, base.C, base.bending, base.G);
  std::ostringstream md;
  md << "# rbcx study cost: " << o.scene_path << ", t* = " << T << "\n\n";
  md << "`rbcx study cost " << o.scene_path;
  for (const std::string& s : o.sets) md << " --set " << s;
  md << " --levels ";
  for (std::size_t k = 0; k < o.levels.size(); ++k) md << (k ? "," : "") << o.levels[k];
  md << " --resolutions ";
  for (std::size_t k = 0; k < o.resolutions.size(); ++k) md << (k ? "," : "") << o.resolutions[k];
  if (!o.kernels.empty()) {
    md << " --kernels ";
    for (std::size_t k = 0; k < o.kernels.size(); ++k) md << (k ? "," : "") << o.kernels[k].substr(0, 1);
  }
  if (!o.precisions.empty()) {
    md << " --precisions ";
    for (std::size_t k = 0; k < o.precisions.size(); ++k) md << (k ? "," : "") << o.precisions[k];
  }
  md << " --t " << T << "` on " << std::thread::hardware_concurrency() << " hardware threads.\n\n";
  md << table_markdown(rungs, fine, T, pub) << "\n";
  md << "Errors are absolute, against the finest run; `max err D` is the largest |D_xy - D_xy(finest)| over "
        "0 <= t* <= "
     << T << ". The model column is the fitted cost model's time per step, with in brackets the error of the model "
             "fitted on the other runs only.\n";
  if (pub)
    md << "\nPublished steady D = " << format("%.4g", pub->D) << (pub->spread > 0 ? format(" +- %.3g", pub->spread) : "")
       << " (" << pub->source << "); compare at a t* where the run has settled.\n";
  if (model)
    md << "\nCost model: " << format("%.4g", model->per_cell) << " s per cell + (" << format("%.4g", model->per_node)
       << " + " << format("%.4g", model->per_node_point) << " x kernel points) s per node, per step.\n";

  // Recommendations: the cheapest run within 10% ("quick look") and 2% ("figure quality") of the
  // finest run's largest |D_xy|, measured as the largest difference over the run.
  if (fine) {
    double peak = 0;
    for (double d : fine->D) peak = std::max(peak, std::abs(d));
    auto cheapest_within = [&](double frac) -> const Rung* {
      const Rung* best = nullptr;
      for (const Rung& g : rungs)
        if (g.ok() && g.max_err_D <= frac * peak && (!best || g.seconds_per_tstar < best->seconds_per_tstar)) best = &g;
      return best;
    };
    const Rung* quick = cheapest_within(0.10);
    const Rung* figure = cheapest_within(0.02);
    md << "\nRecommended: quick look (D_xy within 10% of its peak " << format("%.3g", peak)
       << "): " << (quick ? quick->label : "-") << "; figure quality (within 2%): " << (figure ? figure->label : "-")
       << (figure == fine ? " (the finest run: add a finer level to know its own error)" : "") << ".\n";
  }
  write_whole(o.out + "/cost.md", md.str());
  write_whole(o.out + "/cost.csv", table_csv(rungs, fine));
  if (model) {
    std::time_t now = std::time(nullptr);
    char when[64];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    write_cost_model(o.out + "/cost_model.toml", *model,
                     "fitted by rbcx study cost on " + o.scene_path + ", " + std::to_string(m.size()) + " runs, " +
                         when + "\nuse with: rbcx check SCENE --cost-model " + o.out + "/cost_model.toml");
  }

  // The chart: error against cost, the front joined.
  std::vector<study::CostPoint> pts;
  std::vector<const Rung*> who;
  for (const Rung& g : rungs)
    if (g.ok() && &g != fine && g.max_err_D > 0) {
      pts.push_back({g.seconds_per_tstar, g.max_err_D});
      who.push_back(&g);
    }
  std::vector<view::ChartPoint> chart;
  for (std::size_t k = 0; k < who.size(); ++k) chart.push_back({who[k]->label, pts[k].cost, pts[k].error, false});
  for (int i : study::pareto_front(pts)) chart[static_cast<std::size_t>(i)].on_front = true;
  view::ChartOptions co;
  co.width = o.width;
  co.height = o.height;
  co.title = "What accuracy costs: " + o.scene_path + " to t* = " + format("%g", T);
  co.xlabel = "seconds per unit t* (2 cores)";
  co.ylabel = "max |D_xy - D_xy(finest)|";
  if (fine) {
    co.x_line = fine->seconds_per_tstar;
    co.x_line_label = "finest: " + fine->label;
  }
  render::Renderer renderer;
  render::write_png(o.out + "/cost.png", renderer.render(view::view_loglog_chart(chart, co)), render::png_small);

  std::printf("\n%s\nwrote %s/cost.md, cost.csv, cost.png%s\n", table_markdown(rungs, fine, T, pub).c_str(),
              o.out.c_str(), model ? ", cost_model.toml" : "");
  for (const Rung& g : rungs)
    if (!g.ok()) return 1;
  return 0;
}
}  // namespace

int cmd_study(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(study_usage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "cost")) {
    if (argc >= 3 && (!std::strcmp(argv[2], "--help") || !std::strcmp(argv[2], "-h"))) {
      std::fputs(study_usage, stdout);
      return 0;
    }
    return study_cost(argc, argv);
  }
  throw UsageError{"study", std::string("unknown study '") + argv[1] + "'; studies: cost"};
}

}  // namespace rbcx::app
