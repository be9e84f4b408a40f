#include "scene/toml_text.hpp"

namespace rbcx::scene {

std::optional<TextProblem> check_toml_text(const std::string& t) {
  int line = 1, column = 0;
  bool comment_line = false, blank_so_far = true;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(t[i]);
    const bool after_backslash = i > 0 && t[i - 1] == '\\';
    ++column;
    if (c == 0) return TextProblem{line, column, "a NUL byte (not a text file?)"};
    if (c == '\n') {
      ++line, column = 0, comment_line = false, blank_so_far = true;
      continue;
    }
    if (blank_so_far && c != ' ' && c != '\t' && c != '\r') {
      blank_so_far = false;
      comment_line = c == '#';
    }
    // A comment line may be the inside of a multi-line string, where toml++ tests the character
    // after a backslash the same way.
    if (c >= 0x80 && after_backslash) return TextProblem{line, column, "a non-ASCII character after a backslash"};
    if (c >= 0x80 && !comment_line)
      return TextProblem{line, column,
                         "a non-ASCII character (allowed only on a comment line, one starting with '#': the TOML "
                         "reader of Debian 12, toml++ 3.3, misreads them elsewhere)"};
  }
  return std::nullopt;
}

}  // namespace rbcx::scene
