#include "run/runner.hpp"

#include <exception>

#include <algorithm>
#include <cmath>

#include "sim/orientation.hpp"

namespace rbcx::run {

namespace {
// A snapshot falls at the first output at or after its time (outputs are at most a step late).
constexpr double snapshot_slack = 1e-9;

sim::RunSetup setup_of(const scene::Scene& sc, int threads) {
  sim::RunSetup s = scene::run_setup(sc);
  s.threads = threads;
  return s;
}
}  // namespace

Runner::Runner(const scene::Scene& sc, int threads)
    : scene_(std::make_shared<const scene::Scene>(sc)),
      threads_(threads),
      sim_(std::make_unique<sim::Simulation>(setup_of(sc, threads))),
      follow_normal_(sc.shape != "sphere") {}

void Runner::resume(const sim::SavedState& s, long samples, long snapshots, Series so_far) {
  sim_->restore(s);
  next_output_ = samples;
  next_snapshot_ = snapshots;
  series_ = std::move(so_far);
  // The checkpoint may have been written a little after its last output row was.
  for (auto* v : {&series_.t, &series_.theta, &series_.marker, &series_.D, &series_.axis})
    v->resize(std::min<std::size_t>(v->size(), static_cast<std::size_t>(samples)));
  // The normal goes on from the last row's axis (the closest principal axis to it).
  if (follow_normal_ && !series_.axis.empty()) normal_ = sim::normal_of_axis(series_.axis.back());
  resumed_ = true;
  segment_steps_ = 0;
  segment_t_ = 0;
}

void Runner::start_segment() {
  segment_steps_ = sim_->steps();
  segment_t_ = sim_->t_star();
}

long Runner::steps_at(double t) const {
  return segment_steps_ +
         static_cast<long>(std::ceil((t - segment_t_) * sim_->units().steps_per_tstar - 1e-9));
}

void Runner::begin() {
  for (Observer* o : observers_) o->begin(*this);
  if (!resumed_) output(scene_->snapshot_every > 0);
}

void Runner::output(bool snapshot) {
  sim::Diagnostics d = sim_->diagnostics();
  if (follow_normal_) {
    normal_ = sim::follow_normal(sim::shape_axes(sim_->positions()), normal_);
    d.axis_deg = sim::disc_axis_deg(normal_);
  } else {
    d.axis_deg = d.section.theta_deg;
  }
  series_.axis.push_back(d.axis_deg);
  series_.t.push_back(d.t_star);
  series_.theta.push_back(d.section.theta_deg);
  series_.marker.push_back(d.marker_angle_deg);
  series_.D.push_back(d.section.D_xy);
  ++next_output_;
  if (snapshot) ++next_snapshot_;
  for (Observer* o : observers_) o->output(*this, d, snapshot);
}

std::optional<sim::Alarm> Runner::step() {
  try {
    sim_->step();
  } catch (const sim::Instability& e) {
    return sim::alarm_of(sim_->model(), e);
  }
  if (sim_->steps() < steps_at(next_output_ * scene_->output_every)) return std::nullopt;
  // The watchdog at every output: a failed check stops the run with the reason.
  if (auto alarm = sim::inspect(sim_->model(), sim_->state())) return alarm;
  const double every = scene_->snapshot_every;
  output(every > 0 && sim_->t_star() >= next_snapshot_ * every - snapshot_slack);
  return std::nullopt;
}

Outcome Runner::run_until(long stop_steps, const std::atomic<int>* stop) {
  const long first = sim_->steps();
  bool on_output = true;
  while (sim_->steps() < stop_steps) {
    if (stop && stop->load()) return {End::stopped, ""};
    const long before = next_output_;
    if (const auto alarm = step()) return {End::failed, alarm->message()};
    on_output = next_output_ > before;
  }
  const bool at_end = sim_->steps() >= end_steps();
  if (sim_->steps() > first && !on_output) {
    // Stopped between outputs: check the state here too, and give t_end its row.
    if (auto alarm = sim::inspect(sim_->model(), sim_->state())) return {End::failed, alarm->message()};
    if (at_end) {
      const double every = scene_->snapshot_every;
      output(every > 0 && sim_->t_star() >= next_snapshot_ * every - snapshot_slack);
    }
  }
  return {at_end ? End::done : End::until, ""};
}

// Every observer ends, even when one before it throws (a results file that cannot be renamed
// must not cost the checkpoint); the first failure is passed on after all of them ran.
void Runner::end(const Outcome& o) {
  std::exception_ptr first;
  for (Observer* obs : observers_) {
    try {
      obs->end(*this, o);
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

void Runner::retune(const scene::Scene& sc) {
  const sim::RunSetup next = setup_of(sc, threads_);
  const bool same = sim::same_dynamics(sim_->model().setup, next);
  sim_->retune(next);  // throws, and changes nothing, if it cannot
  if (!same) regime_since_ = sim_->t_star();
  scene_ = std::make_shared<const scene::Scene>(sc);
  start_segment();
}

void Runner::restart(const scene::Scene& sc) {
  auto fresh = std::make_unique<sim::Simulation>(setup_of(sc, threads_));  // throws before anything changes
  end({End::stopped, "restarted"});
  sim_ = std::move(fresh);
  scene_ = std::make_shared<const scene::Scene>(sc);
  series_ = {};
  regime_since_ = 0;
  follow_normal_ = sc.shape != "sphere";
  normal_ = Eigen::Vector3d::Zero();
  next_output_ = next_snapshot_ = 0;
  resumed_ = false;
  start_segment();
  begin();
}

sim::Regime Runner::regime() const {
  const std::vector<double>& t = series_.t;
  const auto from = static_cast<std::ptrdiff_t>(std::lower_bound(t.begin(), t.end(), regime_since_ - 1e-9) - t.begin());
  auto tail = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + std::min<std::ptrdiff_t>(from, static_cast<std::ptrdiff_t>(v.size())), v.end());
  };
  sim::Regime r = sim::classify(tail(t), tail(series_.axis), tail(series_.marker), tail(series_.D));
  r.since_t = regime_since_;
  return r;
}

}  // namespace rbcx::run
