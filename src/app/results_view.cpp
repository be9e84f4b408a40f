#include "app/results_view.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <stdexcept>

#include "scene/scene.hpp"

namespace rbcx::app {

view::Snapshot load_snapshot(const io::ResultsReader& r, std::size_t k) {
  view::Snapshot s;
  s.t_star = r.snapshot_times().at(k);
  s.G = r.attribute("G");
  s.C = r.attribute("C");
  const int n = r.nodes();
  const std::vector<double> x = r.positions(k);
  s.positions = Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, n);
  s.reference = Eigen::Map<const Eigen::Matrix3Xd>(r.reference().data(), 3, n);
  s.triangles = r.triangles();
  const double marker = r.has_attribute("marker_node") ? r.attribute("marker_node") : -1.0;
  s.marker = marker >= 0 && marker < n ? static_cast<int>(marker) : -1;
  const double R = r.attribute("R_lattice");
  s.box = R > 0 ? r.lattice_edge() / R : 10.0;
  // Diagnostics at the snapshot's time: the series row with the nearest t*.
  const std::vector<double>& t = r.series("t_star");
  const std::vector<double>& d = r.series("D_xy");
  const std::vector<double>& th = r.series("theta_deg");
  std::size_t best = 0;
  for (std::size_t i = 0; i < t.size() && i < d.size() && i < th.size(); ++i)
    if (std::abs(t[i] - s.t_star) < std::abs(t[best] - s.t_star)) best = i;
  if (best < d.size() && best < th.size()) {
    s.D_xy = d[best];
    s.theta_deg = th[best];
  }
  if (r.has_slices()) {
    s.flow.nx = r.slice_nx();
    s.flow.ny = r.slice_ny();
    s.flow.x0 = s.flow.y0 = r.slice_x0();
    s.flow.h = r.slice_spacing();
    s.flow.u = r.slice(k);
  }
  return s;
}

void load_series(const io::ResultsReader& r, const std::string& label, view::Rgba colour, std::vector<view::Series>& d_xy,
                 std::vector<view::Series>& theta) {
  const std::vector<double> t = r.series("t_star");
  d_xy.push_back({label, t, r.series("D_xy"), colour, false});
  theta.push_back({label, t, r.series("theta_deg"), colour, false});
}

void load_reference_csv(const std::string& path, std::vector<view::Series>& d_xy, std::vector<view::Series>& theta) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the reference CSV");
  auto split = [](const std::string& line) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) {
      const auto a = c.find_first_not_of(" \t\r"), b = c.find_last_not_of(" \t\r");
      cols.push_back(a == std::string::npos ? "" : c.substr(a, b - a + 1));
    }
    return cols;
  };
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty; expected a header 't_star,D_xy' or 't_star,theta_deg'");
  const std::vector<std::string> head = split(line);
  if (head.size() < 2 || head[0] != "t_star")
    throw std::runtime_error(path + ":1: the header must be t_star followed by D_xy and/or theta_deg");
  if (head.size() > 16) throw std::runtime_error(path + ":1: at most 15 value columns");
  // One reference series per value column, named after the file.
  const std::string name = std::filesystem::path(path).stem().string();
  std::vector<view::Series> cols;
  for (std::size_t c = 1; c < head.size(); ++c) {
    if (head[c] != "D_xy" && head[c] != "theta_deg")
      throw std::runtime_error(path + ":1: unknown column '" + head[c] + "': allowed are D_xy, theta_deg");
    cols.push_back({name, {}, {}, view::Rgba{0.15f, 0.15f, 0.15f, 1}, true});
  }
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> v = split(line);
    if (v.size() != head.size())
      throw std::runtime_error(path + ":" + std::to_string(n) + ": expected " + std::to_string(head.size()) + " values");
    double num[16];
    for (std::size_t c = 0; c < v.size() && c < 16; ++c) {
      char* end = nullptr;
      num[c] = std::strtod(v[c].c_str(), &end);
      if (v[c].empty() || *end) throw std::runtime_error(path + ":" + std::to_string(n) + ": '" + v[c] + "' is not a number");
    }
    for (std::size_t c = 1; c < v.size(); ++c) {
      cols[c - 1].x.push_back(num[0]);
      cols[c - 1].y.push_back(num[c]);
    }
  }
  for (std::size_t c = 1; c < head.size(); ++c) (head[c] == "D_xy" ? d_xy : theta).push_back(cols[c - 1]);
}

namespace {
std::size_t snapshot_index(const io::ResultsReader& r, const std::vector<double>& times) {
  if (!times.empty()) return r.snapshot_at(times.front());
  if (r.snapshot_times().empty()) throw std::runtime_error(r.path() + ": no snapshots to show");
  return r.snapshot_times().size() - 1;
}

// What tells overlaid runs apart, in the order a legend names it: G first, then the mesh, the
// resolution, the kernel, the box and tau, and the model. The scene stored with the run has all of them; a file
// without one (or with one this version cannot read) still has the numeric attributes.
std::vector<view::Trait> run_traits(const io::ResultsReader& r) {
  auto num = [](const char* fmt, double v) {
    char b[48];
    std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  std::vector<view::Trait> t = {{"G =", num("%.4g", r.attribute("G"))}};
  if (r.has_attribute("mesh_level")) t.push_back({"level", num("%.0f", r.attribute("mesh_level"))});
  if (r.has_attribute("R_lattice")) t.push_back({"R =", num("%.3g", r.attribute("R_lattice"))});
  try {
    const scene::Scene s = scene::parse(r.text_attribute("scene_toml"), r.path());
    t.push_back({"", s.kernel});
    t.push_back({"box", num("%g", s.box) + " R"});
    t.push_back({"tau =", num("%g", s.tau)});
    t.push_back({"", s.law});
    t.push_back({"C =", num("%g", s.C)});
    t.push_back({"bending", num("%g", s.bending)});
    t.push_back({"theta0 =", num("%g", s.theta0_deg)});
    t.push_back({"Re =", num("%.3g", s.Re)});
  } catch (const std::exception&) {
    if (r.has_attribute("theta0_deg")) t.push_back({"theta0 =", num("%g", r.attribute("theta0_deg"))});
  }
  return t;
}
}  // namespace

view::Frame figure_frame(const std::vector<const io::ResultsReader*>& runs, const FigureSpec& f) {
  // Only overlays are labelled: a single run's frames (a movie's) read no scene for it.
  std::vector<std::vector<view::Trait>> traits;
  if (runs.size() > 1)
    for (const io::ResultsReader* run : runs) traits.push_back(run_traits(*run));
  const std::vector<std::string> told = view::overlay_labels(traits);
  auto label = [&](std::size_t k) {
    if (k < f.labels.size() && !f.labels[k].empty()) return f.labels[k];
    return runs.size() > 1 ? told[k] : std::string();
  };
  const io::ResultsReader& r = *runs.front();
  if (f.view == "plot") {
    view::PlotOptions po;
    po.width = f.options.width;
    po.height = f.options.height;
    if (f.times.size() == 2) po.x_min = f.times[0], po.x_max = f.times[1];
    std::vector<view::Series> d, th;
    for (std::size_t k = 0; k < runs.size(); ++k) load_series(*runs[k], label(k), view::series_colour(static_cast<int>(k)), d, th);
    for (const std::string& c : f.references) load_reference_csv(c, d, th);
    return view::view_plot(d, th, po);
  }
  if (f.view == "montage") {
    std::vector<view::Snapshot> shots;
    if (runs.size() > 1) {
      for (const io::ResultsReader* run : runs) shots.push_back(load_snapshot(*run, snapshot_index(*run, f.times)));
    } else if (f.times.empty()) {
      const std::size_t n = r.snapshot_times().size();
      if (n == 0) throw std::runtime_error(r.path() + ": no snapshots to show");
      for (int k = 0; k < 4; ++k) shots.push_back(load_snapshot(r, static_cast<std::size_t>(std::lround(k * (n - 1) / 3.0))));
    } else {
      for (double t : f.times) shots.push_back(load_snapshot(r, r.snapshot_at(t)));
    }
    view::Frame frame = view::view_montage(shots, f.options, f.montage_3d);
    if (runs.size() > 1)
      for (std::size_t k = 0; k < frame.panels.size(); ++k) {
        std::string& title = frame.panels[k].overlay.texts.back().text;
        title = label(k) + "   " + title;
      }
    return frame;
  }
  const view::Snapshot s = load_snapshot(r, snapshot_index(r, f.times));
  return f.view == "profile" ? view::view_profile(s, f.options) : view::view_3d(s, f.options);
}

}  // namespace rbcx::app
