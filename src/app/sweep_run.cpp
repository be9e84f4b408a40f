#include "app/sweep_run.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "io/results_reader.hpp"
#include "io/table.hpp"

namespace rbcx::app {

std::atomic<int> sweep_signal{0};
std::atomic<int> sweep_child_pid{-1};

namespace {

extern "C" void on_sweep_signal(int sig) {
  sweep_signal = sig;
  const int pid = sweep_child_pid;
  if (pid > 0) kill(pid, SIGTERM);  // the run stops cleanly, its checkpoint written
}

std::string outcome_path(const SweepPlan& p, int k) { return p.run_dir(k) + "/outcome.toml"; }

// The last non-empty line of a log: what a run that could not start said.
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

void write_outcome(const std::string& path, const std::string& status, const std::string& reason, const ChildResult& r) {
  toml::table t{{"status", status},
                {"reason", reason},
                {"exit_code", r.exit_code},
                {"wall_seconds", r.wall_seconds},
                {"peak_rss_mb", r.peak_rss_mb}};
  const std::string tmp = path + ".partial";
  {
    std::ofstream o(tmp);
    o << t << "\n";
    if (!o) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace

void install_sweep_signals() {
  struct sigaction a {};
  a.sa_handler = on_sweep_signal;
  sigemptyset(&a.sa_mask);
  sigaction(SIGINT, &a, nullptr);
  sigaction(SIGTERM, &a, nullptr);
}

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

int mpi_rank_from_environment() {
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK", "SLURM_PROCID"})
    if (const char* r = std::getenv(v)) return std::atoi(r);
  return -1;
}

bool SweepPlan::ended(int k) const { return std::filesystem::exists(outcome_path(*this, k)); }

PointRun::PointRun(const SweepPlan& plan, int k) : plan_(plan), k_(k) {
  const std::string dir = plan.run_dir(k);
  std::filesystem::create_directories(dir);
  lock_ = open((dir + "/.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_ < 0) throw std::runtime_error(dir + "/.lock: cannot open");
  // Blocking: an orphaned run of a killed sweep holds it until it has stopped and checkpointed.
  while (flock(lock_, LOCK_EX) != 0)
    if (errno != EINTR) throw std::runtime_error(dir + "/.lock: cannot lock");
  if (plan.ended(k) || sweep_signal) return;
  std::vector<std::string> args;
  if (std::filesystem::exists(dir + "/checkpoint.h5")) {
    args = {"run", "--resume", dir};
  } else {
    args = {"run", plan.scene_path};
    for (const std::string& s : plan.set) args.insert(args.end(), {"--set", s});
    for (const auto& [key, text] : plan.points[k].set) args.insert(args.end(), {"--set", key + "=" + text});
    args.insert(args.end(), {"--out", dir});
  }
  child_ = spawn_self(args, dir + "/run.log", lock_, plan.threads);
  sweep_child_pid = child_.pid;
  running_ = true;
}

PointRun::~PointRun() {
  if (running_) {
    kill(child_.pid, SIGTERM);
    ChildResult r;
    child_ended(child_, true, r);
  }
  if (sweep_child_pid == child_.pid) sweep_child_pid = -1;
  if (lock_ >= 0) close(lock_);
}

bool PointRun::poll(bool block) {
  if (!running_) return true;
  ChildResult r;
  if (!child_ended(child_, block, r)) return false;
  running_ = false;
  sweep_child_pid = -1;
  finish(r);
  return true;
}

void PointRun::finish(const ChildResult& r) {
  const std::string dir = plan_.run_dir(k_);
  // Stopped by a signal (this sweep's, or its own): not an outcome; the same command resumes it.
  if (r.exit_code == 128 + SIGINT || r.exit_code == 128 + SIGTERM || r.exit_code == 128 + SIGKILL) {
    end_ = PointEnd::interrupted;
    return;
  }
  std::string reason;
  if (r.exit_code != 0) {
    try {
      const io::ResultsReader res(dir + "/results.h5");
      reason = res.text_attribute("status_reason");
    } catch (const std::exception&) {
    }
    if (reason.empty()) reason = last_line(dir + "/run.log");
    if (reason.empty()) reason = "exit code " + std::to_string(r.exit_code);
  }
  end_ = r.exit_code == 0 ? PointEnd::done : PointEnd::failed;
  write_outcome(outcome_path(plan_, k_), r.exit_code == 0 ? "done" : "failed", reason, r);
}

PointEnd run_point(const SweepPlan& plan, int k) {
  PointRun p(plan, k);
  p.poll(true);
  return p.end();
}

sim::Regime regime_of(const io::ResultsReader& r) {
  return sim::classify(r.series("t_star"), r.series(r.has("/timeseries/axis_deg") ? "axis_deg" : "theta_deg"),
                       r.series("marker_angle_deg"), r.series("D_xy"));
}

void collect(const SweepPlan& plan) {
  const std::size_t n = plan.points.size();
  auto nan = std::nan("");
  std::vector<io::Column> cols;
  std::vector<double> index(n);
  std::vector<std::string> name(n);
  for (std::size_t k = 0; k < n; ++k) index[k] = static_cast<double>(k), name[k] = plan.points[k].name;
  cols.push_back({"index", index});
  cols.push_back({"name", name});
  // The varied values: numbers where every value is one.
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    bool numeric = true;
    for (double v : plan.axes[a].values) numeric = numeric && std::isfinite(v);
    std::vector<double> num(n);
    std::vector<std::string> text(n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::string& t = plan.points[k].set[a].second;
      text[k] = t;
      num[k] = std::strtod(t.c_str(), nullptr);
    }
    if (numeric) cols.push_back({plan.axes[a].key, num});
    else cols.push_back({plan.axes[a].key, text});
  }
  static const char* numbers[] = {"regime_period", "regime_amplitude_deg", "tank_treading_period", "mean_inclination_deg",
                                  "D_mean", "D_amplitude", "volume_drift", "area_drift", "t_star", "steps",
                                  "wall_seconds", "peak_rss_mb", "predicted_seconds", "cycles", "cycle_period_sd",
                                  "cycle_D_amplitude_mean", "cycle_D_amplitude_sd"};
  constexpr std::size_t nn = sizeof numbers / sizeof *numbers;
  std::vector<std::vector<double>> num(nn, std::vector<double>(n, nan));
  std::vector<std::string> status(n, "pending"), reason(n), regime(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string dir = plan.run_dir(static_cast<int>(k));
    num[12][k] = plan.predicted[k];
    if (plan.ended(static_cast<int>(k))) {
      try {
        const toml::table t = toml::parse_file(outcome_path(plan, static_cast<int>(k)));
        status[k] = t["status"].value_or(std::string("failed"));
        reason[k] = t["reason"].value_or(std::string());
        num[10][k] = t["wall_seconds"].value_or(nan);
        num[11][k] = t["peak_rss_mb"].value_or(nan);
      } catch (const std::exception& e) {
        status[k] = "failed";
        reason[k] = std::string("outcome.toml unreadable: ") + e.what();
      }
    } else if (std::filesystem::exists(dir + "/checkpoint.h5")) {
      status[k] = "started";
    }
    const std::string h5 = dir + "/results.h5";
    if (status[k] == "pending" || !std::filesystem::exists(h5)) continue;
    try {
      const io::ResultsReader r(h5);
      const sim::Regime g = regime_of(r);
      regime[k] = sim::name(g.motion);
      num[0][k] = g.period, num[1][k] = g.amplitude_deg, num[2][k] = g.tank_treading_period, num[3][k] = g.mean_deg;
      // The cycles' scatter (sim::Cycle): how many, the periods' and D amplitudes' spread.
      const sim::CycleSpread c = sim::spread(g.cycles);
      num[13][k] = static_cast<double>(c.count), num[14][k] = c.period_sd;
      num[15][k] = c.D_amplitude_mean, num[16][k] = c.D_amplitude_sd;
      // D over the second half of the run (whatever the regime): its mean and half its range.
      const std::vector<double>& D = r.series("D_xy");
      const std::vector<double>& tt = r.series("t_star");
      double sum = 0, lo = INFINITY, hi = -INFINITY;
      int m = 0;
      for (std::size_t i = 0; i < D.size() && i < tt.size(); ++i)
        if (tt[i] >= 0.5 * tt.back()) sum += D[i], lo = std::min(lo, D[i]), hi = std::max(hi, D[i]), ++m;
      if (m) num[4][k] = sum / m, num[5][k] = 0.5 * (hi - lo);
      const std::vector<double>& v = r.series("volume_rel");
      const std::vector<double>& ar = r.series("area_rel");
      const std::vector<double>& t = r.series("t_star");
      if (!v.empty()) num[6][k] = v.back() - 1.0;
      if (!ar.empty()) num[7][k] = ar.back() - 1.0;
      if (!t.empty()) num[8][k] = t.back();
      num[9][k] = r.attribute("steps");
    } catch (const std::exception& e) {
      if (reason[k].empty()) reason[k] = std::string("results.h5 unreadable: ") + e.what();
    }
  }
  cols.push_back({"status", status});
  cols.push_back({"reason", reason});
  cols.push_back({"regime", regime});
  for (std::size_t j = 0; j < nn; ++j) cols.push_back({numbers[j], num[j]});
  std::string keys;
  for (const sweep::Axis& a : plan.axes) keys += (keys.empty() ? "" : ",") + a.key;
  io::write_table(plan.out + "/sweep.h5", cols,
                  {{"scene", plan.scene_path}, {"varied", keys}, {"rbcx_version", RBCX_VERSION},
                   {"threads_per_point", std::to_string(plan.threads)}});
  io::write_csv(plan.out + "/sweep.csv", cols);
}

}  // namespace rbcx::app
