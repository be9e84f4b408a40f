#include "serve/protocol.hpp"

#include <charconv>
#include <cmath>
#include <random>

namespace rbcx::serve {

namespace {

// Splits on single spaces into at most `n` fields; false if there are more.
template <std::size_t N>
bool split(std::string_view s, std::array<std::string_view, N>& f, std::size_t& count) {
  count = 0;
  std::size_t i = 0;
  while (i <= s.size()) {
    const std::size_t j = s.find(' ', i);
    const std::string_view part = s.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i);
    if (count == N) return false;
    f[count++] = part;
    if (j == std::string_view::npos) break;
    i = j + 1;
  }
  return true;
}

bool number(std::string_view s, float& v) {
  if (s.empty() || s.size() > 12) return false;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  return ec == std::errc() && p == end && std::isfinite(v);
}

std::optional<InputEvent> fail(std::string* why, const char* w) {
  if (why) *why = w;
  return std::nullopt;
}

}  // namespace

std::optional<InputEvent> parse_message(std::string_view msg, int width, int height, std::string* why) {
  if (msg.empty()) return fail(why, "empty message");
  if (msg.size() > max_message_bytes) return fail(why, "message longer than 64 bytes");
  InputEvent e;
  // Text is the one kind whose payload may hold spaces.
  if (msg.rfind("t ", 0) == 0) {
    e.kind = InputEvent::Kind::text;
    e.text = std::string(msg.substr(2));
    if (e.text.empty() || e.text.size() > 32) return fail(why, "text must be 1 to 32 bytes");
    for (unsigned char ch : e.text)
      if (ch < 0x20 || ch == 0x7f) return fail(why, "text holds a control character");
    return e;
  }
  std::array<std::string_view, 4> f;
  std::size_t n = 0;
  if (!split(msg, f, n)) return fail(why, "too many fields");
  // Drags may leave the frame a little; anything further is not a pointer on this frame.
  const float margin = 64;
  auto point = [&](std::string_view xs, std::string_view ys) {
    return number(xs, e.x) && number(ys, e.y) && e.x >= -margin && e.y >= -margin && e.x <= width + margin &&
           e.y <= height + margin;
  };
  if (f[0] == "m") {
    if (n != 3 || !point(f[1], f[2])) return fail(why, "m needs X Y within the frame");
    e.kind = InputEvent::Kind::move;
    return e;
  }
  if (f[0] == "d" || f[0] == "u") {
    if (n != 4 || !point(f[1], f[2]) || f[3].size() != 1 || f[3][0] < '0' || f[3][0] > '2')
      return fail(why, "d and u need X Y within the frame and a button 0, 1 or 2");
    e.kind = f[0] == "d" ? InputEvent::Kind::down : InputEvent::Kind::up;
    e.button = f[3][0] - '0';
    return e;
  }
  if (f[0] == "w") {
    if (n != 2 || !number(f[1], e.wheel) || std::fabs(e.wheel) > 100) return fail(why, "w needs DY, at most 100 notches");
    e.kind = InputEvent::Kind::wheel;
    return e;
  }
  if (f[0] == "k") {
    if (n != 3 || (f[2] != "0" && f[2] != "1")) return fail(why, "k needs a key name and 1 or 0");
    for (std::size_t k = 0; k < key_names.size(); ++k)
      if (f[1] == key_names[k]) {
        e.kind = InputEvent::Kind::key;
        e.key = static_cast<Key>(k);
        e.pressed = f[2] == "1";
        return e;
      }
    return fail(why, "unknown key name");
  }
  return fail(why, "unknown message kind (allowed: m, d, u, w, k, t)");
}

std::string new_token() {
  std::random_device rd;
  static const char hex[] = "0123456789abcdef";
  std::string t;
  for (int i = 0; i < 4; ++i) {
    std::uint32_t v = rd();
    for (int k = 0; k < 8; ++k, v >>= 4) t += hex[v & 15];
  }
  return t;
}

bool token_matches(std::string_view given, std::string_view token) {
  if (given.size() != token.size()) return false;
  unsigned diff = 0;
  for (std::size_t i = 0; i < token.size(); ++i) diff |= static_cast<unsigned char>(given[i] ^ token[i]);
  return diff == 0;
}

}  // namespace rbcx::serve
