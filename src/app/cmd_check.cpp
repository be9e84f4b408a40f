// `rbcx check SCENE [--set key=value]...`: what a scene becomes in lattice units, whether it is
// inside the method's validity, and what it will cost, without running it.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/cost_model_file.hpp"
#include "membrane/shapes.hpp"
#include "scene/scene.hpp"
#include "scene/validity.hpp"
#include "sim/cost.hpp"
#include "sim/units.hpp"
#include "sim/watchdog.hpp"

namespace rbcx::app {

namespace {
const char* check_usage =
    "usage: rbcx check SCENE [--set section.key=value]... [--cost-model FILE]\n"
    "Prints the lattice parameters the scene derives (tau, shear rate, membrane modulus, wall Mach\n"
    "number, steps), the explicit-coupling stability number, the expected run time, and a warning\n"
    "naming the key to change for every input outside the method's validity. Exit 0 when the\n"
    "scene is valid (warnings included), 1 when it cannot run.\n"
    "  --cost-model FILE   predict the run time with the model `rbcx study cost` fitted and wrote\n"
    "                      (DIR/cost_model.toml) instead of the built-in one\n";
}  // namespace

// Parses "SCENE [--set k=v]..." shared by check and run.
scene::Scene scene_from_args(const char* command, int argc, char** argv, int& a) {
  std::string path;
  std::vector<std::string> sets;
  for (; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--set") {
      if (a + 1 >= argc) throw UsageError{command, "--set needs section.key=value"};
      sets.push_back(argv[++a]);
    } else if (arg.rfind("--set=", 0) == 0) {
      sets.push_back(arg.substr(6));
    } else if (!arg.empty() && arg[0] == '-') {
      break;
    } else if (path.empty()) {
      path = arg;
    } else {
      throw UsageError{command, "one scene file only (got '" + path + "' and '" + arg + "')"};
    }
  }
  if (path.empty()) throw UsageError{command, "needs a scene file, e.g. assets/scenes/validation_G0.2.toml"};
  return scene::load(path, sets);
}

int cmd_check(int argc, char** argv) {
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::fputs(check_usage, stdout);
    return 0;
  }
  int a = 1;
  scene::Scene s;
  try {
    s = scene_from_args("check", argc, argv, a);
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "rbcx check: %s\n", e.what());
    return 1;
  }
  sim::CostModel model = sim::default_cost_model;
  std::string model_source = "built-in cost model, sim/cost.hpp";
  for (; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--cost-model" && a + 1 < argc) {
      model_source = argv[++a];
      model = read_cost_model(model_source);  // throws naming the file and key
    } else {
      throw UsageError{"check", "unknown option '" + arg + "' (options: --set, --cost-model FILE)"};
    }
  }

  const sim::RunSetup setup = scene::run_setup(s);
  const sim::LatticeUnits u = sim::derive(setup.flow);
  membrane::CellSpec cs = setup.cell;
  cs.radius = setup.flow.radius;
  const membrane::Cell cell = membrane::make_cell(cs);
  const membrane::MeshQuality q = membrane::quality(cell.mesh.nodes, cell.mesh.triangles);
  const double cells = std::pow(static_cast<double>(u.n), 3);
  const double steps = std::ceil(s.t_end * u.steps_per_tstar);
  const double sec_step =
      model.seconds_per_step(cells, cell.mesh.size(), sim::kernel_points(coupling::width(setup.kernel)));

  std::printf("scene %s\n", s.source.c_str());
  std::printf("  cell      %s, %s law C = %g, bending %g (%s, c0 R = %g), level %d (%d nodes), theta0 %g deg\n",
              s.shape.c_str(), s.law.c_str(), s.C, s.bending, s.bending_model.c_str(), s.spontaneous_curvature,
              s.mesh_level, cell.mesh.size(), s.theta0_deg);
  if (s.force_area != "reference")
    std::printf("  forces    cell.force_area = \"%s\": elastic forces weighted by each triangle's present area, as "
                "Basilisk's front tracking does; not the gradient of the strain energy\n",
                s.force_area.c_str());
  std::printf("  flow      G = %g, Re = %g%s\n", s.G, s.Re, s.Re_auto ? " (auto)" : "");
  std::printf("  lattice   %d^3 cells (box %g R, R = %.3g dx%s), tau = %g (nu = %.4g), %s, kernel %s\n", u.n, s.box,
              s.resolution, s.resolution_match ? ", matched to the mesh" : "", u.tau, u.nu, s.collision.c_str(),
              s.kernel.c_str());
  std::printf("  shear     gammadot = %.4g per step, wall speed %.4g (Mach %.3g)\n", u.gammadot, u.wall_speed, u.wall_mach);
  std::printf("  membrane  Es = %.4g, kappa = %.4g (lattice units); mean edge %.3g dx, min angle %.1f deg\n", u.Es,
              u.kappa, q.mean_edge, q.min_angle_deg);
  std::printf("  coupling  Es dt/(mu dx) = %.3g (explicit membrane coupling; stable below ~%g)\n", u.membrane_stability,
              scene::max_membrane_stability);
  std::printf("  steps     %.0f per t*, %.0f to t_end = %g\n", u.steps_per_tstar, steps, s.t_end);
  std::printf("  cost      ~%.3g ms per step, ~%.3g s per t*, ~%.3g min to t_end (%s)\n", sec_step * 1e3,
              sec_step * u.steps_per_tstar, sec_step * steps / 60.0, model_source.c_str());
  std::string effects;
  for (const sim::EffectInfo& e : sim::effect_table)
    if (sim::has(s.effects, e.effect)) effects += std::string(effects.empty() ? "" : ", ") + e.name;
  std::printf("  effects   %s\n", effects.c_str());

  const std::vector<std::string> warn = scene::warnings(s);
  for (const std::string& w : warn) std::printf("warning: %s\n", w.c_str());
  if (warn.empty()) std::printf("ok: inside the method's validity\n");
  return 0;
}

}  // namespace rbcx::app
