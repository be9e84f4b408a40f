#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>

namespace rbcx::sim {

Simulation::Simulation(const RunSetup& s) : model_(compile(s)), state_(initial_state(model_)), work_(model_) {
  threads_ = visit_lattice([](const auto& l) { return l.threads(); });
  set_schedule(Schedule::measure);
}

StepTimes Simulation::times() const {
  StepTimes t;
  t.step = step_seconds_;
  for (std::size_t i = 0; i < model_.stages.size(); ++i) {
    const double sec = work_.stage_seconds[i];
    switch (model_.stages[i].kind) {
      case StageKind::triangle_terms:
      case StageKind::bending: t.membrane += sec; break;
      case StageKind::spread: t.spread += sec; break;
      case StageKind::lattice: t.lattice += sec; break;
      case StageKind::interpolate: t.interpolate += sec; break;
      case StageKind::move: t.move += sec; break;
    }
  }
  return t;
}

namespace {
// The measurement of Schedule::measure: warm-up steps, then batches taking the three in turn,
// trial_rounds batches of each. A schedule's time is the median of its batches: on a shared
// machine one batch in a few is held up (a live viewer's frame, another process), and a sum over
// them let one such batch decide.
constexpr long trial_warmup = 16, trial_batch = 8, trial_end = trial_warmup + 3 * Simulation::trial_rounds * trial_batch;
constexpr Simulation::Schedule trial_order[3] = {Simulation::Schedule::in_sequence, Simulation::Schedule::overlapped,
                                                 Simulation::Schedule::pipelined};
// Which of trial_order a measured step (past the warm-up) belongs to.
constexpr int trial_slot(long step) { return static_cast<int>((step - trial_warmup) / trial_batch % 3); }
// Which of that schedule's batches.
constexpr int trial_round(long step) { return static_cast<int>((step - trial_warmup) / trial_batch / 3); }
}  // namespace

void Simulation::set_schedule(Schedule s) {
  can_overlap_ = threads_ > 1;
  schedule_ = s;
  measuring_ = s == Schedule::measure;
  trial_step_ = 0;
  for (auto& batches : trial_seconds_) batches.fill(0.0);
}

Simulation::Schedule Simulation::next_schedule() const {
  if (!can_overlap_) return Schedule::in_sequence;
  if (schedule_ != Schedule::measure) return schedule_;
  if (trial_step_ < trial_warmup) return Schedule::in_sequence;
  return trial_order[trial_slot(trial_step_)];
}

void Simulation::step() {
  const int n = std::max(1, threads_ - lent_);
  std::visit(
      [n](auto& l) {
        if (l.threads() != n) l.set_threads(n);
      },
      state_.fluid);
  const bool lending = n < threads_;
  const Schedule how = lending ? Schedule::in_sequence : next_schedule();
  const auto t0 = std::chrono::steady_clock::now();
  switch (how) {
    case Schedule::overlapped: step_overlapped(model_, state_, work_); break;
    case Schedule::pipelined: step_pipelined(model_, state_, work_); break;
    default: step_in_sequence(model_, state_, work_); break;
  }
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  step_seconds_ += dt;
  if (schedule_ == Schedule::measure && can_overlap_ && !lending) {
    if (trial_step_ >= trial_warmup) trial_seconds_[trial_slot(trial_step_)][trial_round(trial_step_)] += dt;
    if (++trial_step_ == trial_end) {
      double median[3];
      for (int k = 0; k < 3; ++k) {
        auto b = trial_seconds_[k];
        std::nth_element(b.begin(), b.begin() + Simulation::trial_rounds / 2, b.end());
        median[k] = b[Simulation::trial_rounds / 2];
      }
      int best = 0;
      for (int k = 1; k < 3; ++k)
        if (median[k] < median[best]) best = k;
      schedule_ = trial_order[best];
    }
  }
}

void Simulation::run_to(double t) {
  while (state_.t_star < t - 1e-9 * model_.units.gammadot) step();
}

void Simulation::retune(const RunSetup& s) {
  sim::retune(model_, state_, work_, s);
  if (measuring_) set_schedule(Schedule::measure);  // other terms, another balance
}

}  // namespace rbcx::sim
