#include "sim/simulation.hpp"

#include <chrono>

namespace rbcx::sim {

Simulation::Simulation(const RunSetup& s) : model_(compile(s)), state_(initial_state(model_)), work_(model_) {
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
// The measurement of Schedule::measure: warm-up steps, then batches alternating between the two.
constexpr long trial_warmup = 16, trial_batch = 8, trial_end = trial_warmup + 8 * trial_batch;
}  // namespace

void Simulation::set_schedule(Schedule s) {
  can_overlap_ = visit_lattice([](const auto& l) { return l.threads(); }) > 1;
  schedule_ = s;
  measuring_ = s == Schedule::measure;
  trial_step_ = 0;
  trial_seconds_[0] = trial_seconds_[1] = 0.0;
}

bool Simulation::overlapped() const {
  if (!can_overlap_) return false;
  if (schedule_ != Schedule::measure) return schedule_ == Schedule::overlapped;
  return trial_step_ >= trial_warmup && (trial_step_ - trial_warmup) / trial_batch % 2 == 1;
}

void Simulation::step() {
  const bool over = overlapped();
  const auto t0 = std::chrono::steady_clock::now();
  if (over) step_overlapped(model_, state_, work_);
  else step_in_sequence(model_, state_, work_);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  step_seconds_ += dt;
  if (schedule_ == Schedule::measure && can_overlap_) {
    if (trial_step_ >= trial_warmup) trial_seconds_[over ? 1 : 0] += dt;
    if (++trial_step_ == trial_end)
      schedule_ = trial_seconds_[1] < trial_seconds_[0] ? Schedule::overlapped : Schedule::in_sequence;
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
