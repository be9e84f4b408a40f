#pragma once
// A check of TOML text before toml++ reads it. TOML 1.0 allows non-ASCII characters only inside
// strings and comments; toml++ 3.3 (Debian 12) tests such a character elsewhere against its
// non-ASCII whitespace table, whose lookup reaches __builtin_unreachable for most code points
// (U+00A1-U+0499 among them: an 'é' after a value), undefined behaviour found by fuzzing
// (scripts/fuzz). So the scene and recording loaders refuse them first, with line and column.
#include <optional>
#include <string>

namespace rbcx::scene {

struct TextProblem {
  int line = 0, column = 0;
  std::string what;
};

// The first non-ASCII byte outside a string or comment, or a NUL byte anywhere.
std::optional<TextProblem> check_toml_text(const std::string& text);

}  // namespace rbcx::scene
