#include "scene/toml_text.hpp"

namespace rbcx::scene {

std::optional<TextProblem> check_toml_text(const std::string& t) {
  enum class In { code, comment, basic, literal, multi_basic, multi_literal };
  In in = In::code;
  int line = 1, column = 0;
  auto at = [&](std::size_t i, const char* q) { return t.compare(i, 3, q) == 0; };
  for (std::size_t i = 0; i < t.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(t[i]);
    ++column;
    if (c == 0) return TextProblem{line, column, "a NUL byte (not a text file?)"};
    if (c == '\n') {
      ++line, column = 0;
      if (in == In::comment || in == In::basic || in == In::literal) in = In::code;  // one-line forms end
      continue;
    }
    switch (in) {
      case In::code:
        if (c >= 0x80) return TextProblem{line, column, "a non-ASCII character outside a string or comment"};
        if (c == '#') in = In::comment;
        else if (at(i, "\"\"\"")) in = In::multi_basic, i += 2, column += 2;
        else if (at(i, "'''")) in = In::multi_literal, i += 2, column += 2;
        else if (c == '"') in = In::basic;
        else if (c == '\'') in = In::literal;
        break;
      case In::comment: break;
      case In::basic:
        if (c == '\\' && i + 1 < t.size() && t[i + 1] != '\n') ++i, ++column;
        else if (c == '"') in = In::code;
        break;
      case In::literal:
        if (c == '\'') in = In::code;
        break;
      case In::multi_basic:
        if (c == '\\' && i + 1 < t.size() && t[i + 1] != '\n') ++i, ++column;
        else if (at(i, "\"\"\"")) in = In::code, i += 2, column += 2;
        break;
      case In::multi_literal:
        if (at(i, "'''")) in = In::code, i += 2, column += 2;
        break;
    }
  }
  return std::nullopt;
}

}  // namespace rbcx::scene
