#pragma once
// The `rbcx bench ...` commands (cmd_bench_*.cpp) and the argument parsing they share
// (bench_args.cpp).
#include <string>
#include <vector>

namespace rbcx::app {

// "a,b,c" -> {"a", "b", "c"} (empty items dropped).
std::vector<std::string> split(const std::string& s);
// A comma-separated list of integers in [lo, hi]; UsageError naming `flag` otherwise.
std::vector<int> int_list(const char* flag, const std::string& s, int lo, int hi);
// --seconds: the minimum measuring time per configuration, in (0, 600].
double seconds_arg(const std::string& v);

// Walks a benchmark's options: `while (args.next())` gives each in arg(); value() takes its
// argument (UsageError if there is none), unknown() refuses it naming the benchmark. --help or
// -h prints the usage and ends the walk with help() true.
class BenchArgs {
 public:
  BenchArgs(int argc, char** argv, const char* name, const char* usage)
      : argc_(argc), argv_(argv), name_(name), usage_(usage) {}
  bool next();
  const std::string& arg() const { return arg_; }
  std::string value();
  [[noreturn]] void unknown() const;
  bool help() const { return help_; }

 private:
  int argc_;
  char** argv_;
  const char* name_;
  const char* usage_;
  int a_ = 0;
  std::string arg_;
  bool help_ = false;
};

// The benchmarks, each with argv[0] its own name (cmd_bench dispatches).
int bench_lattice_cmd(int argc, char** argv);
int bench_serve_cmd(int argc, char** argv);
int bench_step_cmd(int argc, char** argv);
int bench_render_cmd(int argc, char** argv);
int bench_play_cmd(int argc, char** argv);

}  // namespace rbcx::app
