#pragma once
// A recording: a TOML timeline that plays a scene headless, changing the panel's state at given
// t* and capturing frames, a movie and the results file. Parsed and checked completely before
// anything runs; errors carry file:line:column and the key.
//
//   description = "..."                      shown by `rbcx play --list`
//   scene = "../assets/scenes/x.toml"        relative to the recording file
//   [overrides]  cell.mesh_level = 3 ...     scene keys, as `--set` would give them
//   [preset.quick] / [preset.full]           more overrides, picked by `--preset`
//   [capture]    every (t*), t_end (t*), size = "WxH", outputs = ["frames", "movie", "results"],
//                tstar_per_second (movie pace), png = "fast" | "small"
//   [[variant]]  label, [variant.overrides]: several cells side by side (up to 4), one solver each
//   [[set]]      t (t*), and any of: G, theta0_deg, mesh_level, bending, Re (a number or "auto"),
//                kernel, enable / disable (lists of effects), view = "3d" | "profile",
//                colour, flow, azimuth, elevation, distance, panel (shown or hidden)
//   [[figure]]   name, view = "3d" | "profile" | "montage" | "plot", t (a t* or a list; for a
//                plot the t* window [from, to], default the whole run), colour,
//                flow, montage_3d, runs = "all" | "first": rendered from the results at the end
//                into DIR/NAME.png (the paper's figures)
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "run/session.hpp"

namespace rbcx::ui {

struct RecordingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One timeline entry: what changes at t*. Unset fields keep their value.
struct Change {
  double t = 0;
  std::optional<double> G, theta0_deg, bending;
  std::optional<double> Re;  // 0: "auto"
  std::optional<int> mesh_level;
  std::optional<std::string> kernel;
  std::vector<std::string> enable, disable;  // effects switched on / off
  std::optional<std::string> view, colour, flow;
  std::optional<float> azimuth, elevation, distance;
  std::optional<bool> panel;
  std::string where;  // file:line for messages
};

struct Figure {
  std::string name, view = "plot", colour = "none", flow = "lab";
  std::vector<double> times;
  bool montage_3d = false, all_runs = true;
};

struct Variant {
  std::string label;
  std::vector<std::string> overrides;  // "key=value"
};

struct Recording {
  std::string path, description, scene_path;
  std::vector<std::string> overrides;  // base overrides, then the preset's
  std::vector<std::string> presets;    // the names defined
  double every = 0.1, t_end = 0;       // t_end 0: the scene's run.t_end
  int width = 1280, height = 720;
  bool frames = true, movie = true, results = true;
  double tstar_per_second = 1.0;
  bool png_small = false;
  std::vector<Variant> variants;       // empty: one cell
  std::vector<Change> timeline;        // sorted by t (checked increasing)
  std::vector<Figure> figures;
};

// Throws RecordingError. `preset` ("" for none) must be one the file defines.
Recording load_recording(const std::string& path, const std::string& preset = "");

// The timeline's changes to the cell as solver commands at their t* (G, theta0, mesh level,
// bending, Re, kernel, effects), in timeline order; views and camera are the renderer's.
std::vector<run::Command> cell_commands(const std::vector<Change>& timeline);

}  // namespace rbcx::ui
