#pragma once
// A check of TOML text before toml++ reads it. toml++ 3.3 (Debian 12) tests characters against
// its table of non-ASCII whitespace in many places (after a value, after a backslash in a
// string, while skipping blanks, in some error paths), and that lookup reaches
// __builtin_unreachable for most non-ASCII code points (U+00A1-U+0499 among them: an 'é'):
// undefined behaviour, found by fuzzing (scripts/fuzz). Mirroring where the library looks would
// be guesswork, so the rule is one that provably keeps it away: non-ASCII characters only on
// whole-line comments (a line whose first non-blank character is '#'), which the library skips
// without that test, and never right after a backslash (such a line may be the inside of a
// multi-line string); anywhere else they are refused with line and column.
#include <optional>
#include <string>

namespace rbcx::scene {

struct TextProblem {
  int line = 0, column = 0;
  std::string what;
};

// The first non-ASCII byte outside a whole-line comment or after a backslash, or a NUL byte.
std::optional<TextProblem> check_toml_text(const std::string& text);

}  // namespace rbcx::scene
