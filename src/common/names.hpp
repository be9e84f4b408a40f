#pragma once
// One table per enum: the value, its name (what scene files, flags, results files and messages
// use), a label for the panel and a line of help. Parsing, printing, the lists in error
// messages and the panel's choices all read the same table, so no name is typed twice.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rbcx {

template <class E>
struct Name {
  E value;
  const char* name;
  const char* label;
  const char* help;
};

template <class E, std::size_t N>
std::optional<E> find_name(const Name<E> (&table)[N], std::string_view s) {
  for (const Name<E>& n : table)
    if (s == n.name) return n.value;
  return std::nullopt;
}

template <class E, std::size_t N>
const Name<E>& entry(const Name<E> (&table)[N], E v) {
  for (const Name<E>& n : table)
    if (n.value == v) return n;
  return table[0];
}

template <class E, std::size_t N>
const char* name_of(const Name<E> (&table)[N], E v) {
  return entry(table, v).name;
}

// The allowed names, for messages: "\"a\", \"b\", \"c\"" (quoted, as scene values are
// written) or "a, b, c" (as flags take them).
template <class E, std::size_t N>
std::string name_list(const Name<E> (&table)[N], bool quoted = true) {
  std::string s;
  for (const Name<E>& n : table) {
    if (!s.empty()) s += ", ";
    if (quoted) s += '"';
    s += n.name;
    if (quoted) s += '"';
  }
  return s;
}

template <class E, std::size_t N>
std::vector<std::string> names(const Name<E> (&table)[N]) {
  std::vector<std::string> v;
  for (const Name<E>& n : table) v.emplace_back(n.name);
  return v;
}

}  // namespace rbcx
