#pragma once
// A live session written down as a recording (the format recording.hpp reads), so that `rbcx
// play` replays it: the scene and overrides it started from, every change the solver applied at
// the t* it applied it, and the view and camera changes at the frames where they were made.
#include <string>
#include <vector>

#include "ui/recording.hpp"

namespace rbcx::ui {

struct LiveRecording {
  std::string description, scene_path;  // scene_path absolute (a recording's is relative to it)
  std::vector<std::string> overrides;   // "key=value", as --set takes them
  double every = 0.1, t_end = 0;
  int width = 1280, height = 720;
  std::vector<Change> timeline;         // t increasing; add() keeps it so
  // Adds a change at c.t: merged into the last entry when that has the same t (a later value
  // for the same field wins), else appended. Throws std::invalid_argument for a t before the last.
  void add(const Change& c);
};

// The recording's TOML text; load_recording() reads it back to the same content.
std::string recording_text(const LiveRecording& r);

}  // namespace rbcx::ui
