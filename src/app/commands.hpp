#pragma once
#include <string>
// The subcommands of `rbcx`, one function each; main() only dispatches.

namespace rbcx::app {

// Each returns the process exit code; argv[0] is the subcommand's name.
int cmd_bench(int argc, char** argv);
int cmd_check(int argc, char** argv);
int cmd_run(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_play(int argc, char** argv);
int cmd_study(int argc, char** argv);
int cmd_sweep(int argc, char** argv);
int cmd_serve(int argc, char** argv);
int cmd_default();  // `rbcx` with no arguments

// Lowers the calling thread's scheduling priority (nice 10): rendering yields to the solver.
void yield_to_solver();

// Thrown for bad command-line input; main() prints it with the usage hint and exits 2.
struct UsageError {
  const char* command;
  std::string message;
};

}  // namespace rbcx::app
