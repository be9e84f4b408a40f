#pragma once
// What the browser page sends over its WebSocket: one input event per text message, in a small
// line format that is checked strictly, so a malformed message is dropped, never half applied.
//   m X Y          pointer moved to frame pixel (X, Y) (origin top left, y down)
//   d X Y B        button B (0 left, 1 right, 2 middle) pressed at (X, Y)
//   u X Y B        button B released at (X, Y)
//   w DY           wheel turned by DY notches (positive: towards the user, zoom out)
//   k NAME 1|0     key pressed (1) or released (0); NAME from key_names
//   t TEXT         characters typed (UTF-8, at most 32 bytes)
// Coordinates must lie within the frame (a small margin allowed for drags that leave it).
// No GL, no ImGui, no network: the pure part, unit-tested and fuzzed.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace rbcx::serve {

enum class Key { tab, left, right, up, down, home, end, del, backspace, enter, escape, ctrl, shift, alt, a, c, v, x, z };
inline constexpr std::array<const char*, 19> key_names = {"Tab",    "ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown",
                                                         "Home",   "End",       "Delete",     "Backspace", "Enter",
                                                         "Escape", "Control",   "Shift",      "Alt",     "a",
                                                         "c",      "v",         "x",          "z"};

struct InputEvent {
  enum class Kind { move, down, up, wheel, key, text };
  Kind kind = Kind::move;
  float x = 0, y = 0;
  int button = 0;
  float wheel = 0;
  Key key = Key::tab;
  bool pressed = false;
  std::string text;
};

constexpr std::size_t max_message_bytes = 64;

// The event a message carries, or nullopt with `why` set when it is malformed, oversized or
// unknown. `width`/`height` is the frame size the coordinates refer to.
std::optional<InputEvent> parse_message(std::string_view msg, int width, int height, std::string* why = nullptr);

// A random token of 32 hex digits from the kernel's random source (std::random_device).
std::string new_token();
// Whether `given` equals `token`, in time that does not depend on where they differ.
bool token_matches(std::string_view given, std::string_view token);

}  // namespace rbcx::serve
