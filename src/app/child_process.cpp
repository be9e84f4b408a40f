#include "app/child_process.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace rbcx::app {

ChildResult run_self(const std::vector<std::string>& args, const std::string& log_path) {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) throw std::runtime_error("cannot find this executable (/proc/self/exe)");
  exe[n] = 0;
  const int log = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error(log_path + ": cannot write (" + std::strerror(errno) + ")");
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);

  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    close(log);
    throw std::runtime_error(std::string("cannot start a run: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // The child: log for stdout and stderr, nothing else inherited (HDF5 keeps locks on open
    // descriptors), then the run.
    dup2(log, 1);
    dup2(log, 2);
    const int max_fd = static_cast<int>(sysconf(_SC_OPEN_MAX));
    for (int fd = 3; fd < (max_fd > 0 ? max_fd : 1024); ++fd) close(fd);
    execv(exe, argv.data());
    _exit(127);
  }
  close(log);
  // While the child runs, Ctrl-C is its business: it stops cleanly and we report its code.
  struct sigaction ignore {}, old_int {}, old_term {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGINT, &ignore, &old_int);
  sigaction(SIGTERM, &ignore, &old_term);
  int status = 0;
  struct rusage ru {};
  pid_t w;
  do w = wait4(pid, &status, 0, &ru);
  while (w < 0 && errno == EINTR);
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  ChildResult r;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.peak_rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: kilobytes
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : (WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1);
  return r;
}

}  // namespace rbcx::app
