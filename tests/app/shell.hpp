#pragma once
// Running commands from the CLI tests: exit code and the output (stdout and stderr together).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace cli_test {

struct Result {
  int code;
  std::string out;
};

inline Result shell(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

// The rbcx under test (RBCX_BINARY, set by CMake) with arguments.
inline Result rbcx(const std::string& args) { return shell(std::string(RBCX_BINARY) + " " + args); }

}  // namespace cli_test
