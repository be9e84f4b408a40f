// `rbcx bench serve`: what a browser viewer of `rbcx serve` gets and costs. It runs
// tests/browser/bench_serve.mjs (Playwright in Debian's headless chromium, installed by
// scripts/test) against a fresh `rbcx serve` of a level-3 cell; see that file for what each
// number counts. The baseline is measured in the same run: the solver's steps per second with
// no viewer, alternating with a viewer attached.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/bench_commands.hpp"
#include "app/commands.hpp"

namespace rbcx::app {

namespace fs = std::filesystem;

namespace {
const char* serve_bench_usage =
    "usage: rbcx bench serve [--scene FILE] [--set k=v]... [--seconds S] [--threads T] [--fps N]\n"
    "Drives the page of `rbcx serve` in headless chromium (Playwright from tests/browser; run\n"
    "scripts/test or `npm ci` there once) while the solver runs the scene (default: the validation\n"
    "case at level 3) and prints one JSON line: frames per second in the page at 1280x720, bytes\n"
    "per frame, the latency from a G-slider press to the first frame that shows it (median of 8),\n"
    "and the solver's steps/s with and without a viewer (S seconds each, twice, alternately;\n"
    "default 10) with their ratio; then the same with a remote viewer (`remote_viewer`: frames taken\n"
    "off the socket in a blank page, not decoded or drawn here, as a browser on another machine),\n"
    "and with a socket in the benchmark's own node process once chromium has closed\n"
    "(`socket_viewer`, with `client_cpu`: that process's CPU, as a fraction of one core).\n"
    "--fps N goes to `rbcx serve` (its live frame cap, default 30).\n"
    "Goals (issue 17): >= 20 fps, < 150 ms, ratio > 0.85.\n";
}  // namespace

int bench_serve_cmd(int argc, char** argv) {
  std::string scene = (fs::path(RBCX_SOURCE_DIR) / "assets/scenes/validation_G0.2.toml").string();
  std::vector<std::string> serve_args = {"--set", "cell.mesh_level=3"};
  std::string seconds = "10";
  BenchArgs args(argc, argv, "serve", serve_bench_usage);
  while (args.next()) {
    if (args.arg() == "--scene")
      scene = args.value();
    else if (args.arg() == "--set")
      serve_args.push_back("--set"), serve_args.push_back(args.value());
    else if (args.arg() == "--seconds")
      seconds = std::to_string(seconds_arg(args.value()));
    else if (args.arg() == "--threads")
      serve_args.push_back("--threads"), serve_args.push_back(args.value());
    else if (args.arg() == "--fps")
      serve_args.push_back("--fps"), serve_args.push_back(args.value());
    else
      args.unknown();
  }
  if (args.help()) return 0;
  const fs::path script = fs::path(RBCX_SOURCE_DIR) / "tests/browser/bench_serve.mjs";
  if (!fs::exists(fs::path(RBCX_SOURCE_DIR) / "tests/browser/node_modules/playwright-core")) {
    std::fprintf(stderr, "rbcx bench serve: Playwright is not installed: run `npm ci` in %s/tests/browser (scripts/test does)\n",
                 RBCX_SOURCE_DIR);
    return 1;
  }
  // Node 20 has its WebSocket (the socket viewer's) behind a flag.
  std::vector<std::string> cmd = {"node", "--experimental-websocket", "--disable-warning=ExperimentalWarning", script.string(), fs::read_symlink("/proc/self/exe").string(), scene, seconds};
  cmd.insert(cmd.end(), serve_args.begin(), serve_args.end());
  std::vector<char*> av;
  for (std::string& c : cmd) av.push_back(c.data());
  av.push_back(nullptr);
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("rbcx bench serve: fork");
    return 1;
  }
  if (pid == 0) {
    execvp("node", av.data());
    std::perror("rbcx bench serve: node");
    _exit(127);
  }
  int st = 0;
  while (waitpid(pid, &st, 0) < 0) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

}  // namespace rbcx::app
