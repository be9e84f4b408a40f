#pragma once
// Running rbcx itself as a child process, so each run of a study has its own memory (its peak
// resident size is the run's own) and its own OpenMP team, with its output in a log file.
#include <string>
#include <vector>

namespace rbcx::app {

struct ChildResult {
  int exit_code = -1;   // the child's exit status, or 128 + signal if a signal ended it
  double wall_seconds = 0;
  double peak_rss_mb = 0;  // the child's peak resident set size
};

// Runs this executable (/proc/self/exe) with `args` (without argv[0]), stdout and stderr into
// `log_path`; waits for it. SIGINT/SIGTERM reach the child (same process group), which stops
// cleanly; the caller sees its exit code. Throws std::runtime_error if it cannot start.
ChildResult run_self(const std::vector<std::string>& args, const std::string& log_path);

}  // namespace rbcx::app
