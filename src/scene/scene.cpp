#include "scene/scene.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "membrane/shapes.hpp"
#include "scene/toml_text.hpp"
#include "scene/validity.hpp"

namespace rbcx::scene {

namespace {

// "file:line:col: " for a node or key, or "file: --set " when it has no place in the file.
std::string where(const Scene& s, const toml::source_region& src) {
  std::ostringstream m;
  m << s.source;
  if (src.begin.line > 0)
    m << ":" << src.begin.line << ":" << src.begin.column << ": ";
  else
    m << ": --set ";  // only overrides have no place in the file
  return m.str();
}

[[noreturn]] void fail(const Scene& s, const toml::node& n, const std::string& key, const std::string& what) {
  throw SceneError(where(s, n.source()) + key + " " + what);
}
[[noreturn]] void fail(const Scene& s, const toml::key& k, const std::string& key, const std::string& what) {
  throw SceneError(where(s, k.source()) + key + " " + what);
}

double number(const Scene& s, const toml::node& n, const std::string& key) {
  if (auto v = n.value<double>()) return *v;
  fail(s, n, key, "must be a number");
}

double positive(const Scene& s, const toml::node& n, const std::string& key) {
  const double v = number(s, n, key);
  if (!(v > 0.0) || !std::isfinite(v)) fail(s, n, key, "must be a positive number, got " + std::to_string(v));
  return v;
}

std::string choice(const Scene& s, const toml::node& n, const std::string& key, const std::vector<std::string>& allowed) {
  std::string list;
  for (const auto& a : allowed) list += std::string(list.empty() ? "" : ", ") + "\"" + a + "\"";
  auto v = n.value<std::string>();
  if (!v) fail(s, n, key, "must be one of " + list);
  for (const auto& a : allowed)
    if (*v == a) return *v;
  fail(s, n, key, "is \"" + *v + "\"; allowed: " + list);
}

// The keys of every section, in the order they are documented.
const std::map<std::string, std::vector<std::string>> known = {
    {"cell", {"shape", "aspect", "law", "force_area", "C", "bending", "bending_model", "spontaneous_curvature", "area_modulus", "volume_modulus", "mesh_level", "theta0_deg", "y0"}},
    {"flow", {"G", "Re"}},
    {"domain", {"box", "resolution", "kernel", "collision", "tau", "precision"}},
    {"run", {"t_end", "output_every", "snapshot_every", "checkpoint_every"}},
    {"effects", {"disable"}},
};

std::string list_of(const std::vector<std::string>& keys) {
  std::string l;
  for (const auto& k : keys) l += std::string(l.empty() ? "" : ", ") + k;
  return l;
}

// Puts one "a.b=value" override into the table, replacing what the file said.
void apply_override(toml::table& root, const std::string& o, const Scene& s) {
  const auto eq = o.find('=');
  const auto dot = o.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw SceneError(s.source + ": --set " + o + ": expected section.key=value, e.g. flow.G=0.01");
  const std::string section = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1), value = o.substr(eq + 1);
  toml::table parsed;
  if (const auto bad = check_toml_text(value))
    throw SceneError(s.source + ": --set " + o + ": " + bad->what + " (column " + std::to_string(bad->column) + ")");
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare word: a string
  }
  auto* sec = root[section].as_table();
  if (!sec) {
    root.insert_or_assign(section, toml::table{});
    sec = root[section].as_table();
  }
  sec->insert_or_assign(key, *parsed["v"].node());
}

}  // namespace

// What follows from the keys: the matched resolution (a mesh is built for it only when
// `remesh`: the geometry is new), the effects, the "auto" Re. Shared by parsing and by typed
// live changes, so both give the same scene.
void resolve(Scene& s, bool remesh) {
  // The cell must fit between the walls with a lattice spacing or two to spare.
  if (!(std::abs(s.y0) <= 0.5 * s.box - 1.5))
    throw SceneError(s.source + ": cell.y0 must keep the cell off the walls: |y0| <= box/2 - 1.5 = " +
                     std::to_string(0.5 * s.box - 1.5) + " (in R), got " + std::to_string(s.y0));
  // Resolution matched to the mesh: mean edge = one lattice spacing.
  if (s.resolution_match && remesh) {
    membrane::CellSpec c;
    c.shape = membrane::parse_shape(s.shape);
    c.aspect = s.aspect;
    c.level = s.mesh_level;
    c.radius = 1.0;
    const membrane::Cell cell = membrane::make_cell(c);
    s.resolution = 1.0 / membrane::quality(cell.mesh.nodes, cell.mesh.triangles).mean_edge;
  }
  // "auto" area penalty: the one `rbcx check` recommends, ceil(170 G) Es, where the law's own
  // area modulus would let the area change by more than 2% (scene/validity.hpp), else none. It
  // follows G, so a sweep or a live change of G keeps the area to ~1% without a stiffer (and
  // slower) penalty than the flow needs.
  if (s.area_modulus_auto) {
    const double ks = s.law == "skalak" ? (1.0 + 2.0 * s.C) / 3.0 : 1.0;
    s.area_modulus = area_load_factor * s.G / ks > max_area_change ? std::ceil(area_modulus_per_G * s.G) : 0.0;
  }
  // Effects: derived from the content, then masked.
  using sim::Effect;
  s.effects.reset();
  s.warnings.clear();
  sim::set(s.effects, Effect::shear);
  sim::set(s.effects, Effect::elasticity);
  sim::set(s.effects, Effect::bending, s.bending > 0.0);
  sim::set(s.effects, Effect::area_constraint, s.area_modulus > 0.0);
  sim::set(s.effects, Effect::volume_constraint, s.volume_modulus > 0.0);
  sim::set(s.effects, Effect::marker);
  // Slices go with snapshots: without snapshots there is nothing to store them in.
  sim::set(s.effects, Effect::flow_field, s.snapshot_every > 0.0);
  for (const std::string& d : s.disable) {
    const Effect e = *sim::parse_effect(d);
    // The user's mask wins: a disabled effect is not computed whatever its modulus says.
    if (!sim::has(s.effects, e))
      s.warnings.push_back("effects.disable lists \"" + d + "\", which this scene does not use anyway");
    sim::set(s.effects, e, false);
  }
  // "auto" Re: the largest Re up to the ceiling whose explicit membrane coupling stays within
  // the bound Es dt / (mu dx) = Re nu / (G R) <= max_membrane_stability (a global area penalty
  // stiffens it, sim::area_stiffness; only the penalties that are on count).
  const double area = sim::has(s.effects, sim::Effect::area_constraint) ? s.area_modulus : 0.0;
  const double volume = sim::has(s.effects, sim::Effect::volume_constraint) ? s.volume_modulus : 0.0;
  const double nu = (s.tau - 0.5) / 3.0;
  if (s.Re_auto)
    s.Re = std::min(re_auto_ceiling, max_membrane_stability * s.G * s.resolution / nu /
                                         sim::area_stiffness(sim::breathing_modulus(area, volume), s.resolution));

}

Scene parse(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  Scene s;
  s.source = source;
  toml::table root;
  if (const auto bad = check_toml_text(text))
    throw SceneError(source + ":" + std::to_string(bad->line) + ":" + std::to_string(bad->column) + ": " + bad->what);
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw SceneError(m.str());
  }
  for (const std::string& o : overrides) apply_override(root, o, s);

  // Unknown sections and keys are errors, not ignored.
  for (auto&& [sec_key, sec_node] : root) {
    const std::string sec(sec_key.str());
    auto it = known.find(sec);
    if (it == known.end() || !sec_node.is_table()) {
      std::string secs;
      for (const auto& [k, v] : known) secs += std::string(secs.empty() ? "" : ", ") + "[" + k + "]";
      fail(s, sec_key, sec, "is not a section of a scene; sections are " + secs);
    }
    for (auto&& [key, node] : *sec_node.as_table()) {
      const std::string k(key.str());
      bool ok = false;
      for (const auto& a : it->second) ok = ok || a == k;
      if (!ok) fail(s, key, sec + "." + k, "is not a key of [" + sec + "]; its keys are " + list_of(it->second));
    }
  }

  auto get = [&](const char* sec, const char* key) -> const toml::node* { return root[sec][key].node(); };
  if (auto n = get("cell", "shape")) s.shape = choice(s, *n, "cell.shape", names(membrane::shape_names));
  if (auto n = get("cell", "aspect")) {
    s.aspect = number(s, *n, "cell.aspect");
    if (!(s.aspect > 0.0 && s.aspect <= 1.0)) fail(s, *n, "cell.aspect", "must be in (0, 1], got " + std::to_string(s.aspect));
  }
  if (auto n = get("cell", "law")) s.law = choice(s, *n, "cell.law", names(membrane::law_names));
  if (auto n = get("cell", "force_area"))
    s.force_area = choice(s, *n, "cell.force_area", names(membrane::force_area_names));
  if (auto n = get("cell", "C")) s.C = positive(s, *n, "cell.C");
  if (auto n = get("cell", "bending")) {
    s.bending = number(s, *n, "cell.bending");
    if (!(s.bending >= 0.0)) fail(s, *n, "cell.bending", "must be >= 0 (kappa / (Es R^2)), got " + std::to_string(s.bending));
  }
  if (auto n = get("cell", "bending_model")) {
    s.bending_model = choice(s, *n, "cell.bending_model", names(membrane::bending_models));
  }
  if (auto n = get("cell", "spontaneous_curvature")) {
    s.spontaneous_curvature = number(s, *n, "cell.spontaneous_curvature");
    if (!std::isfinite(s.spontaneous_curvature))
      fail(s, *n, "cell.spontaneous_curvature", "must be a finite number (c0 R; 2 for a sphere's own curvature)");
  }
  if (auto n = get("cell", "area_modulus")) {
    s.area_modulus_auto = n->value<std::string>() && *n->value<std::string>() == "auto";
    if (!s.area_modulus_auto && n->value<std::string>())
      fail(s, *n, "cell.area_modulus", "must be a number >= 0 (kS / Es) or \"auto\"");
    if (!s.area_modulus_auto) s.area_modulus = number(s, *n, "cell.area_modulus");
    if (!(s.area_modulus >= 0.0) || !std::isfinite(s.area_modulus))
      fail(s, *n, "cell.area_modulus", "must be >= 0 (kS / Es; 0: no area penalty), got " + std::to_string(s.area_modulus));
  }
  if (auto n = get("cell", "volume_modulus")) {
    s.volume_modulus = number(s, *n, "cell.volume_modulus");
    if (!(s.volume_modulus >= 0.0) || !std::isfinite(s.volume_modulus))
      fail(s, *n, "cell.volume_modulus",
           "must be >= 0 (kV R / Es; 0: no volume penalty), got " + std::to_string(s.volume_modulus));
  }
  if (auto n = get("cell", "mesh_level")) {
    auto v = n->value<int64_t>();
    if (!v || *v < 0 || *v > membrane::max_level)
      fail(s, *n, "cell.mesh_level", "must be an integer 0..5 (12, 42, 162, 642, 2562, 10242 nodes)");
    s.mesh_level = static_cast<int>(*v);
  }
  if (auto n = get("cell", "theta0_deg")) s.theta0_deg = number(s, *n, "cell.theta0_deg");
  if (auto n = get("cell", "y0")) s.y0 = number(s, *n, "cell.y0");
  if (auto n = get("flow", "G")) s.G = positive(s, *n, "flow.G");
  if (auto n = get("flow", "Re")) {
    if (n->value<std::string>()) {
      if (*n->value<std::string>() != "auto") fail(s, *n, "flow.Re", "must be a positive number or \"auto\"");
      s.Re_auto = true;
    } else {
      s.Re = positive(s, *n, "flow.Re");
      s.Re_auto = false;
    }
  }
  if (auto n = get("domain", "box")) {
    s.box = positive(s, *n, "domain.box");
    if (s.box < 3.0) fail(s, *n, "domain.box", "must be at least 3 (cell radii), got " + std::to_string(s.box));
  }
  if (auto n = get("domain", "resolution")) {
    if (n->value<std::string>()) {
      if (*n->value<std::string>() != "match") fail(s, *n, "domain.resolution", "must be a number (R in lattice units) or \"match\"");
      s.resolution_match = true;
    } else {
      s.resolution = positive(s, *n, "domain.resolution");
      s.resolution_match = false;
    }
  }
  if (auto n = get("domain", "kernel")) s.kernel = choice(s, *n, "domain.kernel", names(coupling::kernel_names));
  if (auto n = get("domain", "collision")) s.collision = choice(s, *n, "domain.collision", names(lattice::collision_names));
  if (auto n = get("domain", "precision")) s.precision = choice(s, *n, "domain.precision", {"double", "single"});
  if (auto n = get("domain", "tau")) {
    s.tau = number(s, *n, "domain.tau");
    if (!(s.tau > 0.5)) fail(s, *n, "domain.tau", "must be > 0.5, got " + std::to_string(s.tau));
  }
  if (auto n = get("run", "t_end")) s.t_end = positive(s, *n, "run.t_end");
  if (auto n = get("run", "output_every")) s.output_every = positive(s, *n, "run.output_every");
  if (auto n = get("run", "snapshot_every")) {
    s.snapshot_every = number(s, *n, "run.snapshot_every");
    if (!(s.snapshot_every >= 0.0)) fail(s, *n, "run.snapshot_every", "must be >= 0 (0: no snapshots)");
  }
  if (auto n = get("run", "checkpoint_every")) {
    s.checkpoint_every = number(s, *n, "run.checkpoint_every");
    if (!(s.checkpoint_every >= 0.0))
      fail(s, *n, "run.checkpoint_every", "must be >= 0 wall-clock minutes (0: only when the run stops)");
  }
  if (auto n = get("effects", "disable")) {
    const toml::array* a = n->as_array();
    if (!a) fail(s, *n, "effects.disable", "must be a list of effect names: " + sim::effect_names());
    for (const toml::node& e : *a) {
      auto v = e.value<std::string>();
      if (!v || !sim::parse_effect(*v))
        fail(s, e, "effects.disable", "entries must be effect names: " + sim::effect_names());
      s.disable.push_back(*v);
    }
  }

  resolve(s, true);
  return s;
}

namespace {
[[noreturn]] void refuse(const Scene& s, const std::string& key, const std::string& what) {
  throw SceneError(s.source + ": " + key + " " + what);
}
}  // namespace

Scene with_G(const Scene& s, double G) {
  if (!(G > 0.0) || !std::isfinite(G)) refuse(s, "flow.G", "must be a positive number, got " + std::to_string(G));
  Scene n = s;
  n.G = G;
  resolve(n, false);
  return n;
}

Scene with_Re(const Scene& s, double Re) {
  if (!std::isfinite(Re)) refuse(s, "flow.Re", "must be a positive number or \"auto\"");
  Scene n = s;
  n.Re_auto = !(Re > 0.0);
  if (!n.Re_auto) n.Re = Re;
  resolve(n, false);
  return n;
}

Scene with_bending(const Scene& s, double bending) {
  if (!(bending >= 0.0) || !std::isfinite(bending))
    refuse(s, "cell.bending", "must be >= 0 (kappa / (Es R^2)), got " + std::to_string(bending));
  Scene n = s;
  n.bending = bending;
  resolve(n, false);
  return n;
}

Scene with_effect(const Scene& s, const std::string& effect, bool on) {
  if (!sim::parse_effect(effect)) refuse(s, "effects.disable", "entries must be effect names: " + sim::effect_names());
  Scene n = s;
  n.disable.erase(std::remove(n.disable.begin(), n.disable.end(), effect), n.disable.end());
  if (!on) n.disable.push_back(effect);
  resolve(n, false);
  return n;
}

Scene with_theta0(const Scene& s, double theta0_deg) {
  if (!std::isfinite(theta0_deg)) refuse(s, "cell.theta0_deg", "must be a finite number of degrees");
  Scene n = s;
  n.theta0_deg = theta0_deg;
  resolve(n, false);
  return n;
}

Scene with_mesh_level(const Scene& s, int level) {
  if (level < 0 || level > membrane::max_level)
    refuse(s, "cell.mesh_level", "must be an integer 0..5 (12, 42, 162, 642, 2562, 10242 nodes)");
  Scene n = s;
  n.mesh_level = level;
  resolve(n, true);
  return n;
}

Scene with_kernel(const Scene& s, const std::string& kernel) {
  if (!find_name(coupling::kernel_names, kernel))
    refuse(s, "domain.kernel", "must be one of " + name_list(coupling::kernel_names) + ", got \"" + kernel + "\"");
  Scene n = s;
  n.kernel = kernel;
  resolve(n, false);
  return n;
}

Scene load(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot read the scene file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path, overrides);
}

std::string to_toml(const Scene& s) {
  toml::array disable;
  for (const auto& d : s.disable) disable.push_back(d);
  toml::table t{
      {"cell", toml::table{{"shape", s.shape},
                           {"aspect", s.aspect},
                           {"law", s.law},
                           {"C", s.C},
                           {"bending", s.bending},
                           {"bending_model", s.bending_model},
                           {"spontaneous_curvature", s.spontaneous_curvature},
                           {"area_modulus", s.area_modulus},
                           {"volume_modulus", s.volume_modulus},
                           {"mesh_level", s.mesh_level},
                           {"theta0_deg", s.theta0_deg},
                           {"y0", s.y0}}},
      {"flow", toml::table{{"G", s.G}, {"Re", s.Re}}},
      {"domain", toml::table{{"box", s.box},
                             {"resolution", s.resolution},
                             {"kernel", s.kernel},
                             {"collision", s.collision},
                             {"tau", s.tau},
                             {"precision", s.precision}}},
      {"run", toml::table{{"t_end", s.t_end},
                          {"output_every", s.output_every},
                          {"snapshot_every", s.snapshot_every},
                          {"checkpoint_every", s.checkpoint_every}}},
      {"effects", toml::table{{"disable", disable}}},
  };
  // Written only when not the default, so that the text of every scene that does not use it
  // stays what it was (results files compare bit for bit across builds: scripts/same-results).
  if (s.force_area != "reference") t["cell"].as_table()->insert("force_area", s.force_area);
  std::ostringstream out;
  out << t << "\n";
  return out.str();
}

sim::RunSetup run_setup(const Scene& s) {
  sim::RunSetup r;
  r.flow.G = s.G;
  r.flow.Re = s.Re;
  r.flow.bending = sim::has(s.effects, sim::Effect::bending) ? s.bending : 0.0;
  r.flow.spontaneous_curvature = s.spontaneous_curvature;
  r.bending_model = membrane::parse_bending_model(s.bending_model);
  r.flow.radius = s.resolution;
  r.flow.box = s.box;
  r.flow.tau = s.tau;
  r.cell.shape = membrane::parse_shape(s.shape);
  r.cell.aspect = s.aspect;
  r.cell.level = s.mesh_level;
  r.cell.theta0_deg = s.theta0_deg;
  r.y0 = s.y0 * s.resolution;
  r.law = s.law;
  r.force_area = *find_name(membrane::force_area_names, s.force_area);
  r.C = s.C;
  r.area_modulus = sim::has(s.effects, sim::Effect::area_constraint) ? s.area_modulus : 0.0;
  r.volume_modulus = sim::has(s.effects, sim::Effect::volume_constraint) ? s.volume_modulus : 0.0;
  r.flow.breathing_modulus = sim::breathing_modulus(r.area_modulus, r.volume_modulus);  // coupling stability
  r.elastic = sim::has(s.effects, sim::Effect::elasticity);
  // Without shear the walls rest and the fluid starts still (a cell relaxing); G keeps setting
  // the membrane modulus through the reference shear rate, which t* still counts.
  r.shear = sim::has(s.effects, sim::Effect::shear);
  r.marker = sim::has(s.effects, sim::Effect::marker);
  r.kernel = coupling::parse_kernel(s.kernel);
  r.collision = *find_name(lattice::collision_names, s.collision);
  r.single = s.precision == "single";
  return r;
}

}  // namespace rbcx::scene
