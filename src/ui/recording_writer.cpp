#include "ui/recording_writer.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace rbcx::ui {

namespace {

// Enough digits that a double reads back as the same double.
std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  std::string s = b;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\';
    o += ch;
  }
  return o + "\"";
}

// A --set value as TOML: as written when it parses as a TOML value, else as a string (as
// --set itself takes a bare word).
std::string toml_value(const std::string& v) {
  try {
    (void)toml::parse("v = " + v);
    return v;
  } catch (const toml::parse_error&) {
    return quoted(v);
  }
}

template <class T>
void merge(std::optional<T>& into, const std::optional<T>& from) {
  if (from) into = from;
}

std::string list(const std::vector<std::string>& v) {
  std::string s = "[";
  for (const std::string& x : v) {
    if (s.size() > 1) s += ", ";
    s += quoted(x);
  }
  return s + "]";
}

}  // namespace

void LiveRecording::add(const Change& c) {
  if (!timeline.empty() && c.t < timeline.back().t)
    throw std::invalid_argument("a recording's changes must come in t* order");
  if (timeline.empty() || c.t > timeline.back().t) {
    timeline.push_back(c);
    return;
  }
  Change& l = timeline.back();
  merge(l.G, c.G), merge(l.theta0_deg, c.theta0_deg), merge(l.bending, c.bending), merge(l.Re, c.Re);
  merge(l.mesh_level, c.mesh_level), merge(l.kernel, c.kernel), merge(l.view, c.view), merge(l.colour, c.colour);
  merge(l.flow, c.flow), merge(l.azimuth, c.azimuth), merge(l.elevation, c.elevation), merge(l.distance, c.distance);
  merge(l.panel, c.panel);
  // An effect switched twice at one t*: the later switch wins.
  for (const std::string& e : c.enable) {
    std::erase(l.disable, e);
    if (std::find(l.enable.begin(), l.enable.end(), e) == l.enable.end()) l.enable.push_back(e);
  }
  for (const std::string& e : c.disable) {
    std::erase(l.enable, e);
    if (std::find(l.disable.begin(), l.disable.end(), e) == l.disable.end()) l.disable.push_back(e);
  }
}

std::string recording_text(const LiveRecording& r) {
  std::string o = "# Recorded live by `rbcx serve`; `rbcx play` replays it step for step.\n";
  o += "description = " + quoted(r.description) + "\n";
  o += "scene = " + quoted(r.scene_path) + "\n";
  o += "\n[overrides]\n";
  for (const std::string& kv : r.overrides) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos) continue;
    o += kv.substr(0, eq) + " = " + toml_value(kv.substr(eq + 1)) + "\n";
  }
  o += "\n# The paper's resolution, unless the timeline changes the mesh.\n[preset.full]\ncell.mesh_level = 4\n";
  o += "\n[capture]\nevery = " + exact(r.every) + "\nt_end = " + exact(r.t_end) + "\nsize = \"" + std::to_string(r.width) +
       "x" + std::to_string(r.height) + "\"\n";
  for (const Change& c : r.timeline) {
    o += "\n[[set]]\nt = " + exact(c.t) + "\n";
    if (c.G) o += "G = " + exact(*c.G) + "\n";
    if (c.theta0_deg) o += "theta0_deg = " + exact(*c.theta0_deg) + "\n";
    if (c.mesh_level) o += "mesh_level = " + std::to_string(*c.mesh_level) + "\n";
    if (c.bending) o += "bending = " + exact(*c.bending) + "\n";
    if (c.Re) o += "Re = " + (*c.Re == 0 ? std::string("\"auto\"") : exact(*c.Re)) + "\n";
    if (c.kernel) o += "kernel = " + quoted(*c.kernel) + "\n";
    if (!c.enable.empty()) o += "enable = " + list(c.enable) + "\n";
    if (!c.disable.empty()) o += "disable = " + list(c.disable) + "\n";
    if (c.view) o += "view = " + quoted(*c.view) + "\n";
    if (c.colour) o += "colour = " + quoted(*c.colour) + "\n";
    if (c.flow) o += "flow = " + quoted(*c.flow) + "\n";
    if (c.azimuth) o += "azimuth = " + exact(*c.azimuth) + "\n";
    if (c.elevation) o += "elevation = " + exact(*c.elevation) + "\n";
    if (c.distance) o += "distance = " + exact(*c.distance) + "\n";
    if (c.panel) o += std::string("panel = ") + (*c.panel ? "true" : "false") + "\n";
  }
  return o;
}

}  // namespace rbcx::ui
