#pragma once
// The live session's state as JSON, for GET /status: what the solver has in force (from the
// latest frame), what the viewer shows, and what the server delivered. Field names are a promise
// to scripts: add, never rename.
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace rbcx::serve {

struct LiveStatus {
  std::string mode = "live";  // "live" (a scene) or "results" (a saved run)
  int snapshot = -1, snapshots = 0;  // results: the snapshot shown, of how many
  std::string last_export;  // results: the latest PNG or movie written
  // The solver (the latest frame's values).
  double t_star = 0;
  long steps = 0, frame_index = -1;
  bool paused = true;
  double G = 0, Re = 0, theta0_deg = 0, bending = 0, speed = 0;
  bool Re_auto = false;
  int mesh_level = 0;
  std::string kernel, regime, notice, error, results;
  std::vector<std::pair<std::string, bool>> effects;
  std::vector<std::string> stages;
  std::string schedule;  // sim::Simulation::kept_schedule, by name
  double measured_steps_per_second = 0, model_seconds_per_tstar = 0;
  // The viewer.
  std::string view, colour;
  double azimuth_deg = 0, elevation_deg = 0, distance = 0;
  int width = 0, height = 0;
  std::array<float, 4> panel{};
  std::vector<std::pair<std::string, std::array<float, 4>>> widgets;
  long frames_rendered = 0, frames_encoded = 0, last_frame_bytes = 0;
  double render_ms = 0;
  bool recording = false;
  std::string last_recording;  // the latest recording written (path), "" before one  // the latest frame's rendering (draw lists, GL, read-back)
  // The server.
  int clients = 0;
  long frames_sent = 0, bytes_sent = 0, bad_messages = 0;
};

std::string to_json(const LiveStatus& s);
// A JSON string literal (quotes, backslashes and control characters escaped).
std::string json_string(const std::string& s);

}  // namespace rbcx::serve
