#include "app/bench_commands.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "app/commands.hpp"

namespace rbcx::app {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<int> int_list(const char* flag, const std::string& s, int lo, int hi) {
  std::vector<int> v;
  for (const std::string& item : split(s)) {
    char* end = nullptr;
    const long x = std::strtol(item.c_str(), &end, 10);
    if (*end != '\0' || x < lo || x > hi)
      throw UsageError{"bench", std::string(flag) + " takes integers in [" + std::to_string(lo) + ", " +
                                    std::to_string(hi) + "], got '" + item + "'"};
    v.push_back(static_cast<int>(x));
  }
  if (v.empty()) throw UsageError{"bench", std::string(flag) + " needs at least one value"};
  return v;
}

double seconds_arg(const std::string& v) {
  char* end = nullptr;
  const double s = std::strtod(v.c_str(), &end);
  if (*end != '\0' || !(s > 0.0) || s > 600.0)
    throw UsageError{"bench", "--seconds takes a number in (0, 600], got '" + v + "'"};
  return s;
}

bool BenchArgs::next() {
  if (help_ || ++a_ >= argc_) return false;
  arg_ = argv_[a_];
  if (arg_ == "--help" || arg_ == "-h") {
    std::fputs(usage_, stdout);
    help_ = true;
    return false;
  }
  return true;
}

std::string BenchArgs::value() {
  if (a_ + 1 >= argc_) throw UsageError{"bench", arg_ + " needs a value"};
  return argv_[++a_];
}

void BenchArgs::unknown() const {
  throw UsageError{"bench", "unknown option '" + arg_ + "' for `bench " + name_ + "`"};
}

}  // namespace rbcx::app
