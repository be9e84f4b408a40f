#include "ui/recording.hpp"

#include "coupling/delta.hpp"
#include "scene/toml_text.hpp"
#include "sim/effects.hpp"
#include "view/colour.hpp"
#include "view/views.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace rbcx::ui {

namespace {

struct Ctx {
  std::string file;
  std::string at(const toml::source_region& r) const {
    std::ostringstream m;
    m << file;
    if (r.begin.line > 0) m << ":" << r.begin.line << ":" << r.begin.column;
    return m.str();
  }
  [[noreturn]] void fail(const toml::source_region& r, const std::string& key, const std::string& what) const {
    throw RecordingError(at(r) + ": " + key + " " + what);
  }
};

// Keys a table may hold; anything else is an error naming the allowed ones.
void only(const Ctx& c, const toml::table& t, const std::string& where, const std::vector<std::string>& allowed) {
  for (const auto& [k, v] : t) {
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || k.str() == a;
    if (ok) continue;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    c.fail(k.source(), where + std::string(k.str()), "is not a key here; allowed: " + list);
  }
}

double number(const Ctx& c, const toml::node& n, const std::string& key, double lo, double hi) {
  const auto v = n.value<double>();
  if (!v) c.fail(n.source(), key, "must be a number");
  if (!(*v >= lo && *v <= hi)) {
    std::ostringstream m;
    m << "must be in [" << lo << ", " << hi << "], got " << *v;
    c.fail(n.source(), key, m.str());
  }
  return *v;
}

std::string text(const Ctx& c, const toml::node& n, const std::string& key, const std::vector<std::string>& allowed = {}) {
  const auto v = n.value<std::string>();
  if (!v) c.fail(n.source(), key, "must be a string");
  if (allowed.empty()) return *v;
  std::string list;
  for (const std::string& a : allowed) {
    if (*v == a) return *v;
    list += (list.empty() ? "\"" : ", \"") + a + "\"";
  }
  c.fail(n.source(), key, "is \"" + *v + "\"; allowed: " + list);
}

// A TOML value as the literal `--set` takes.
std::string literal(const Ctx& c, const toml::node& n, const std::string& key) {
  if (auto s = n.value_exact<std::string>()) return "\"" + *s + "\"";
  if (auto i = n.value_exact<int64_t>()) return std::to_string(*i);
  if (auto d = n.value_exact<double>()) {
    std::ostringstream m;
    m.precision(17);
    m << *d;
    std::string s = m.str();
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
  }
  if (auto b = n.value_exact<bool>()) return *b ? "true" : "false";
  if (const toml::array* a = n.as_array()) {
    std::string s = "[";
    for (const toml::node& e : *a) s += (s.size() > 1 ? ", " : "") + literal(c, e, key);
    return s + "]";
  }
  c.fail(n.source(), key, "must be a number, string, boolean or list");
}

// Flattens [overrides]-style tables into "section.key=value" strings.
void overrides(const Ctx& c, const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = v.as_table())
      overrides(c, *sub, key, out);
    else
      out.push_back(key + "=" + literal(c, v, key));
  }
}

// The live changes' names, from the tables the scene parser reads.
std::vector<std::string> effect_names() {
  std::vector<std::string> v;
  for (const sim::EffectInfo& e : sim::effect_table) v.push_back(e.name);
  return v;
}
const std::vector<std::string> kernels = names(coupling::kernel_names), effects = effect_names();
const std::vector<std::string> views = {"3d", "profile"}, colours = names(view::node_scalar_names),
                               flows = names(view::flow_names);

}  // namespace

Recording load_recording(const std::string& path, const std::string& preset) {
  Ctx c{path};
  std::ifstream in(path);
  if (!in) throw RecordingError(path + ": cannot read the recording");
  std::stringstream buf;
  buf << in.rdbuf();
  toml::table root;
  if (const auto bad = scene::check_toml_text(buf.str()))
    throw RecordingError(path + ":" + std::to_string(bad->line) + ":" + std::to_string(bad->column) + ": " + bad->what);
  try {
    root = toml::parse(buf.str(), path);
  } catch (const toml::parse_error& e) {
    throw RecordingError(c.at(e.source()) + ": " + std::string(e.description()));
  }
  Recording r;
  r.path = path;
  only(c, root, "", {"description", "scene", "overrides", "preset", "capture", "variant", "set", "figure"});
  if (auto n = root.get("description")) r.description = text(c, *n, "description");
  const toml::node* scene = root.get("scene");
  if (!scene) throw RecordingError(path + ": scene is missing (the scene file to start from, relative to the recording)");
  const std::filesystem::path sp = std::filesystem::path(path).parent_path() / text(c, *scene, "scene");
  if (!std::filesystem::exists(sp)) c.fail(scene->source(), "scene", "names " + sp.string() + ", which does not exist");
  r.scene_path = sp.lexically_normal().string();
  if (auto n = root.get("overrides")) {
    if (!n->as_table()) c.fail(n->source(), "overrides", "must be a table of scene keys");
    overrides(c, *n->as_table(), "", r.overrides);
  }
  if (auto n = root.get("preset")) {
    if (!n->as_table()) c.fail(n->source(), "preset", "must be a table of presets ([preset.quick], ...)");
    for (const auto& [k, v] : *n->as_table()) {
      r.presets.emplace_back(k.str());
      if (!v.as_table()) c.fail(v.source(), "preset." + std::string(k.str()), "must be a table of scene keys");
      if (k.str() == preset) overrides(c, *v.as_table(), "", r.overrides);
    }
  }
  if (!preset.empty() && std::find(r.presets.begin(), r.presets.end(), preset) == r.presets.end()) {
    std::string list;
    for (const std::string& p : r.presets) list += (list.empty() ? "" : ", ") + p;
    throw RecordingError(path + ": no preset '" + preset + "'" + (list.empty() ? " (it defines none)" : "; it defines " + list));
  }
  if (auto n = root.get("capture")) {
    const toml::table* t = n->as_table();
    if (!t) c.fail(n->source(), "capture", "must be a table");
    only(c, *t, "capture.", {"every", "t_end", "size", "outputs", "tstar_per_second", "png"});
    if (auto v = t->get("every")) r.every = number(c, *v, "capture.every", 1e-4, 1e3);
    if (auto v = t->get("t_end")) r.t_end = number(c, *v, "capture.t_end", 1e-3, 1e5);
    if (auto v = t->get("tstar_per_second")) r.tstar_per_second = number(c, *v, "capture.tstar_per_second", 1e-3, 1e3);
    if (auto v = t->get("png")) r.png_small = text(c, *v, "capture.png", {"fast", "small"}) == "small";
    if (auto v = t->get("size")) {
      const std::string s = text(c, *v, "capture.size");
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192 || w % 2 || h % 2)
        c.fail(v->source(), "capture.size", "must be \"WIDTHxHEIGHT\", even numbers from 16 to 8192; got \"" + s + "\"");
      r.width = w;
      r.height = h;
    }
    if (auto v = t->get("outputs")) {
      const toml::array* a = v->as_array();
      if (!a) c.fail(v->source(), "capture.outputs", "must be a list of \"frames\", \"movie\", \"results\"");
      r.frames = r.movie = r.results = false;
      for (const toml::node& e : *a) {
        const std::string o = text(c, e, "capture.outputs", {"frames", "movie", "results"});
        (o == "frames" ? r.frames : o == "movie" ? r.movie : r.results) = true;
      }
    }
  }
  if (auto n = root.get("variant")) {
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) c.fail(n->source(), "variant", "must be [[variant]] tables");
    for (const toml::node& e : *a) {
      const toml::table& t = *e.as_table();
      only(c, t, "variant.", {"label", "overrides"});
      Variant v;
      if (auto l = t.get("label")) v.label = text(c, *l, "variant.label");
      if (auto o = t.get("overrides")) {
        if (!o->as_table()) c.fail(o->source(), "variant.overrides", "must be a table of scene keys");
        overrides(c, *o->as_table(), "", v.overrides);
      }
      r.variants.push_back(std::move(v));
    }
    if (r.variants.size() > 4) c.fail(n->source(), "variant", "at most 4 variants fit side by side");
  }
  if (auto n = root.get("set")) {
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) c.fail(n->source(), "set", "must be [[set]] tables");
    for (const toml::node& e : *a) {
      const toml::table& t = *e.as_table();
      only(c, t, "set.", {"t", "G", "theta0_deg", "mesh_level", "bending", "Re", "kernel", "enable", "disable", "view",
                          "colour", "flow", "azimuth", "elevation", "distance", "panel"});
      Change ch;
      ch.where = c.at(e.source());
      const toml::node* tn = t.get("t");
      if (!tn) c.fail(e.source(), "set.t", "is missing: every [[set]] needs the t* it applies at");
      ch.t = number(c, *tn, "set.t", 0, 1e5);
      if (!r.timeline.empty() && !(ch.t > r.timeline.back().t))
        c.fail(tn->source(), "set.t", "must increase from one [[set]] to the next (" + std::to_string(ch.t) + " follows " +
                                         std::to_string(r.timeline.back().t) + ")");
      if (auto v = t.get("G")) ch.G = number(c, *v, "set.G", 1e-5, 10);
      if (auto v = t.get("theta0_deg")) ch.theta0_deg = number(c, *v, "set.theta0_deg", -180, 180);
      if (auto v = t.get("mesh_level")) {
        const auto i = v->value_exact<int64_t>();
        if (!i || *i < 0 || *i > 5) c.fail(v->source(), "set.mesh_level", "must be an integer 0..5");
        ch.mesh_level = static_cast<int>(*i);
      }
      if (auto v = t.get("bending")) ch.bending = number(c, *v, "set.bending", 0, 1);
      if (auto v = t.get("Re")) {
        if (v->is_string())
          text(c, *v, "set.Re", {"auto"}), ch.Re = 0.0;
        else
          ch.Re = number(c, *v, "set.Re", 1e-6, 1e4);
      }
      if (auto v = t.get("kernel")) ch.kernel = text(c, *v, "set.kernel", kernels);
      for (const char* k : {"enable", "disable"})
        if (auto v = t.get(k)) {
          const toml::array* names_list = v->as_array();
          const std::string key = std::string("set.") + k;
          if (!names_list) c.fail(v->source(), key, "must be a list of effects");
          for (const toml::node& name : *names_list)
            (k[0] == 'e' ? ch.enable : ch.disable).push_back(text(c, name, key, effects));
        }
      if (auto v = t.get("view")) ch.view = text(c, *v, "set.view", views);
      if (auto v = t.get("colour")) ch.colour = text(c, *v, "set.colour", colours);
      if (auto v = t.get("flow")) ch.flow = text(c, *v, "set.flow", flows);
      if (auto v = t.get("azimuth")) ch.azimuth = static_cast<float>(number(c, *v, "set.azimuth", -360, 360));
      if (auto v = t.get("elevation")) ch.elevation = static_cast<float>(number(c, *v, "set.elevation", -89, 89));
      if (auto v = t.get("distance")) ch.distance = static_cast<float>(number(c, *v, "set.distance", 1.5, 100));
      if (auto v = t.get("panel")) {
        const auto b = v->value_exact<bool>();
        if (!b) c.fail(v->source(), "set.panel", "must be true or false");
        ch.panel = *b;
      }
      r.timeline.push_back(std::move(ch));
    }
  }
  if (auto n = root.get("figure")) {
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) c.fail(n->source(), "figure", "must be [[figure]] tables");
    std::set<std::string> names;
    for (const toml::node& e : *a) {
      const toml::table& t = *e.as_table();
      only(c, t, "figure.", {"name", "view", "t", "colour", "flow", "montage_3d", "runs"});
      Figure f;
      const toml::node* nm = t.get("name");
      if (!nm) c.fail(e.source(), "figure.name", "is missing (the PNG's file name, without .png)");
      f.name = text(c, *nm, "figure.name");
      if (f.name.empty() || f.name.find_first_of("/\\ ") != std::string::npos || !names.insert(f.name).second)
        c.fail(nm->source(), "figure.name", "must be a unique file name without '/', '\\' or spaces");
      if (!r.results) c.fail(e.source(), "figure", "needs \"results\" in capture.outputs (figures are drawn from them)");
      if (auto v = t.get("view")) f.view = text(c, *v, "figure.view", {"3d", "profile", "montage", "plot"});
      if (auto v = t.get("colour")) f.colour = text(c, *v, "figure.colour", colours);
      if (auto v = t.get("flow")) f.flow = text(c, *v, "figure.flow", flows);
      if (auto v = t.get("runs")) f.all_runs = text(c, *v, "figure.runs", {"all", "first"}) == "all";
      if (auto v = t.get("montage_3d")) {
        const auto b = v->value_exact<bool>();
        if (!b) c.fail(v->source(), "figure.montage_3d", "must be true or false");
        f.montage_3d = *b;
      }
      if (auto v = t.get("t")) {
        if (const toml::array* ts = v->as_array()) {
          for (const toml::node& x : *ts) f.times.push_back(number(c, x, "figure.t", 0, 1e5));
        } else {
          f.times.push_back(number(c, *v, "figure.t", 0, 1e5));
        }
        // A plot's t is its window, so a recording can run on to classify its regime while the
        // figure keeps the paper's axis.
        if (f.view == "plot" && (f.times.size() != 2 || !(f.times[1] > f.times[0])))
          c.fail(v->source(), "figure.t", "for view = \"plot\" is the t* window [from, to], two increasing numbers");
      }
      r.figures.push_back(std::move(f));
    }
  }
  return r;
}

std::vector<run::Command> cell_commands(const std::vector<Change>& timeline) {
  using K = run::Command::Kind;
  std::vector<run::Command> out;
  for (const Change& c : timeline) {
    if (c.G) out.push_back({K::set_G, *c.G, "", true, c.t});
    if (c.theta0_deg) out.push_back({K::set_theta0, *c.theta0_deg, "", true, c.t});
    if (c.mesh_level) out.push_back({K::set_mesh_level, static_cast<double>(*c.mesh_level), "", true, c.t});
    if (c.bending) out.push_back({K::set_bending, *c.bending, "", true, c.t});
    if (c.Re) out.push_back({K::set_Re, *c.Re, "", *c.Re == 0, c.t});
    if (c.kernel) out.push_back({K::set_kernel, 0, *c.kernel, true, c.t});
    for (const std::string& e : c.enable) out.push_back({K::set_effect, 0, e, true, c.t});
    for (const std::string& e : c.disable) out.push_back({K::set_effect, 0, e, false, c.t});
  }
  return out;
}

}  // namespace rbcx::ui
