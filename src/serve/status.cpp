#include "serve/status.hpp"

#include <cmath>
#include <cstdio>

namespace rbcx::serve {

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (unsigned char ch : s) {
    if (ch == '"' || ch == '\\') {
      o += '\\';
      o += static_cast<char>(ch);
    } else if (ch < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", ch);
      o += b;
    } else {
      o += static_cast<char>(ch);
    }
  }
  return o + "\"";
}

namespace {
// Numbers as JSON allows them: a non-finite value is null.
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
// Built by appending: operator+ chains with literals trip GCC 12's -Wrestrict false positive.
std::string rect(const std::array<float, 4>& r) {
  std::string o = "[";
  for (int i = 0; i < 4; ++i) {
    if (i) o += ',';
    o += num(r[static_cast<std::size_t>(i)]);
  }
  o += ']';
  return o;
}
// A JSON list or object body from items, comma-separated.
template <class C, class F>
std::string joined(const C& items, char open, char close, F item) {
  std::string o(1, open);
  for (const auto& x : items) {
    if (o.size() > 1) o += ',';
    o += item(x);
  }
  o += close;
  return o;
}
}  // namespace

std::string to_json(const LiveStatus& s) {
  std::string j = "{";
  auto field = [&](const char* k, const std::string& v) {
    if (j.size() > 1) j += ',';
    j += json_string(k);
    j += ':';
    j += v;
  };
  auto b = [](bool v) { return std::string(v ? "true" : "false"); };
  field("mode", json_string(s.mode));
  field("snapshot", std::to_string(s.snapshot));
  field("snapshots", std::to_string(s.snapshots));
  field("last_export", json_string(s.last_export));
  field("t_star", num(s.t_star));
  field("steps", std::to_string(s.steps));
  field("frame_index", std::to_string(s.frame_index));
  field("paused", b(s.paused));
  field("G", num(s.G));
  field("Re", num(s.Re));
  field("Re_auto", b(s.Re_auto));
  field("theta0_deg", num(s.theta0_deg));
  field("mesh_level", std::to_string(s.mesh_level));
  field("bending", num(s.bending));
  field("kernel", json_string(s.kernel));
  field("speed", num(s.speed));
  field("effects", joined(s.effects, '{', '}', [&](const auto& e) { return json_string(e.first) + ':' + b(e.second); }));
  field("stages", joined(s.stages, '[', ']', [](const std::string& n) { return json_string(n); }));
  field("schedule", json_string(s.schedule));
  field("regime", json_string(s.regime));
  field("notice", json_string(s.notice));
  field("error", json_string(s.error));
  field("results", json_string(s.results));
  field("measured_steps_per_second", num(s.measured_steps_per_second));
  field("model_seconds_per_tstar", num(s.model_seconds_per_tstar));
  field("view", json_string(s.view));
  field("colour", json_string(s.colour));
  field("camera", "{\"azimuth_deg\":" + num(s.azimuth_deg) + ",\"elevation_deg\":" + num(s.elevation_deg) +
                      ",\"distance\":" + num(s.distance) + "}");
  field("frame", "{\"width\":" + std::to_string(s.width) + ",\"height\":" + std::to_string(s.height) + "}");
  std::string panel = "{\"window\":";
  panel += rect(s.panel);
  panel += ",\"widgets\":";
  panel += joined(s.widgets, '{', '}', [](const auto& w) { return json_string(w.first) + ':' + rect(w.second); });
  panel += '}';
  field("panel", panel);
  field("frames_rendered", std::to_string(s.frames_rendered));
  field("frames_encoded", std::to_string(s.frames_encoded));
  field("render_ms", num(s.render_ms));
  field("recording", b(s.recording));
  field("last_recording", json_string(s.last_recording));
  field("last_frame_bytes", std::to_string(s.last_frame_bytes));
  field("clients", std::to_string(s.clients));
  field("frames_sent", std::to_string(s.frames_sent));
  field("bytes_sent", std::to_string(s.bytes_sent));
  field("bad_messages", std::to_string(s.bad_messages));
  return j + "}";
}

}  // namespace rbcx::serve
