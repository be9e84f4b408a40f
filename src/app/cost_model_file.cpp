#include "app/cost_model_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include <fstream>
#include <sstream>

#include "scene/toml_text.hpp"

namespace rbcx::app {

sim::CostModel read_cost_model(const std::string& path) {
  toml::table t;
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the cost model");
  std::stringstream text;
  text << in.rdbuf();
  if (const auto bad = scene::check_toml_text(text.str()))
    throw std::runtime_error(path + ":" + std::to_string(bad->line) + ":" + std::to_string(bad->column) + ": " + bad->what);
  try {
    t = toml::parse(text.str(), path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw std::runtime_error(m.str());
  }
  auto coefficient = [&](const char* key) {
    const std::optional<double> v = t[key].value<double>();
    if (!v || !(*v >= 0.0) || !std::isfinite(*v))
      throw std::runtime_error(path + ": " + key + " must be a number >= 0 (seconds; written by rbcx study cost)");
    return *v;
  };
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    if (key != "per_cell" && key != "per_node" && key != "per_node_point")
      throw std::runtime_error(path + ": unknown key " + key + "; the keys are per_cell, per_node, per_node_point");
  }
  return sim::CostModel{coefficient("per_cell"), coefficient("per_node"), coefficient("per_node_point")};
}

void write_cost_model(const std::string& path, const sim::CostModel& m, const std::string& comment) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp);
    std::istringstream lines(comment);
    for (std::string l; std::getline(lines, l);) out << "# " << l << "\n";
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "per_cell = %.6g        # seconds per lattice cell update\n"
                  "per_node = %.6g        # seconds per membrane node (forces, update)\n"
                  "per_node_point = %.6g  # seconds per node and delta-kernel point (spread, interpolate)\n",
                  m.per_cell, m.per_node, m.per_node_point);
    out << buf;
    if (!out.flush()) throw std::runtime_error(path + ": cannot write the cost model");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": cannot write the cost model");
}

}  // namespace rbcx::app
