#include "run/session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "run/snapshot_of.hpp"
#include "sim/cost.hpp"
#include "sim/watchdog.hpp"

namespace rbcx::run {


Session::Session(std::string scene_path, std::vector<std::string> overrides, SessionOptions o)
    : opt_(std::move(o)), frames_(opt_.lossless) {
  // Everything is parsed and checked here, on the caller's thread, before any simulation; after
  // this the scene changes only by typed commands.
  initial_ = scene_ = scene::load(scene_path, overrides);
  t_end_ = opt_.t_end > 0 ? opt_.t_end : scene_.t_end;
  paused_ = opt_.start_paused;
  std::stable_sort(opt_.timeline.begin(), opt_.timeline.end(),
                   [](const Command& a, const Command& b) { return a.at_t < b.at_t; });
}

Session::~Session() { stop(); }

void Session::start() {
  runner_ = std::make_unique<Runner>(scene_, opt_.threads);
  for (Observer* o : opt_.observers) runner_->observe(*o);
  thread_ = std::thread([this] { loop(); });
}

void Session::post(const Command& c) {
  {
    std::lock_guard<std::mutex> g(q_mutex_);
    queue_.push_back(c);
  }
  q_cv_.notify_all();
}

void Session::stop() {
  stop_ = true;
  q_cv_.notify_all();
  frames_.close();
  if (thread_.joinable()) thread_.join();
}

// A restart: a fresh cell and fluid from the current scene. The clock keeps running unless
// `reset_clock` (the panel's reset button).
void Session::restart(const std::string& why, bool reset_clock) {
  const double t = runner_->simulation().t_star();
  runner_->restart(scene_);  // throws, changing nothing, if the scene cannot be built
  t_offset_ = reset_clock ? 0.0 : t_offset_ + t;
  if (reset_clock) history_ = std::make_shared<PlotHistory>();  // frames already out keep the old one
  note(why);
}

void Session::apply(const Command& c) {
  using K = Command::Kind;
  if (c.kind == K::pause) {
    paused_ = true;
    return;
  }
  if (c.kind == K::resume) {
    paused_ = false;
    return;
  }
  if (c.kind == K::step) {
    paused_ = false, step_once_ = true;
    return;
  }
  if (c.kind == K::set_speed) {
    if (!(c.value >= 0) || !std::isfinite(c.value))
      note("refused: speed must be a number of t* per second >= 0 (0: no limit)");
    else
      speed_ = c.value;
    return;
  }
  if (c.kind == K::stop) {
    stop_ = true;
    return;
  }
  if (c.kind == K::reset) {
    restart("cell reset to t* = 0", true);
    applied(c);
    return;
  }
  // A typed change of the scene in force (scene.hpp): checked like the file's key, nothing read
  // from disk, no mesh built unless the geometry changes. Then the solver retunes in place, or
  // the cell restarts for what it cannot change in place.
  bool needs_restart = false;
  std::string what;
  try {
    scene::Scene next;
    switch (c.kind) {
      case K::set_G: next = scene::with_G(scene_, c.value), what = "G"; break;
      case K::set_Re: next = scene::with_Re(scene_, c.on ? 0.0 : c.value), what = "Re"; break;
      case K::set_bending: next = scene::with_bending(scene_, c.value), what = "bending"; break;
      case K::set_effect: next = scene::with_effect(scene_, c.text, c.on), what = "effect " + c.text; break;
      case K::set_theta0: next = scene::with_theta0(scene_, c.value), needs_restart = true, what = "theta0"; break;
      case K::set_mesh_level:
        next = scene::with_mesh_level(scene_, static_cast<int>(c.value)), needs_restart = true;
        what = "mesh level " + std::to_string(static_cast<int>(c.value));
        break;
      case K::set_kernel: next = scene::with_kernel(scene_, c.text), needs_restart = true, what = "kernel " + c.text; break;
      default: return;
    }
    if (needs_restart) {
      const scene::Scene saved = scene_;
      scene_ = next;
      const double at = t_offset_ + runner_->simulation().t_star();
      try {
        restart("cell restarted: " + what, false);
      } catch (...) {
        scene_ = saved;
        throw;
      }
      Command done = c;
      done.at_t = at;
      applied(done);
      return;
    }
    runner_->retune(next);
    scene_ = next;
    Command done = c;
    done.at_t = t_offset_ + runner_->simulation().t_star();
    applied(done);
    char b[96];
    std::snprintf(b, sizeof b, " changed live at t* = %.4g", t_offset_ + runner_->simulation().t_star());
    note(what + b);
  } catch (const std::exception& e) {
    // A change the scene or the solver refuses leaves everything as it was, and says why.
    note("refused: " + std::string(e.what()));
  }
}

void Session::applied(Command c) {
  std::lock_guard<std::mutex> g(applied_mutex_);
  applied_.push_back(std::move(c));
}

std::vector<Command> Session::take_applied() {
  std::lock_guard<std::mutex> g(applied_mutex_);
  std::vector<Command> out;
  out.swap(applied_);
  return out;
}

Frame Session::make_frame(long index) {
  const sim::Simulation& sim = runner_->simulation();
  const scene::Scene& sc = runner_->scene();
  Frame f;
  f.index = index;
  f.t_star = t_offset_ + sim.t_star();
  f.t_end = t_end_;
  f.steps = sim.steps();
  const sim::Diagnostics d = sim.frame_diagnostics();  // what a frame shows, no more
  const bool slice = opt_.frame_slices && sim::has(sc.effects, sim::Effect::flow_field);
  if (slice) ++slices_;
  f.snapshot = snapshot_of(sim, sc, d, slice);
  f.snapshot.t_star = f.t_star;  // the session's clock (restarts keep it running)
  f.volume_rel = d.volume_rel;
  f.area_rel = d.area_rel;
  history_->append({static_cast<float>(f.t_star), static_cast<float>(d.section.D_xy),
                    static_cast<float>(d.section.theta_deg)});
  f.history = {history_, history_->size()};
  f.regime = runner_->regime();
  f.scene = runner_->scene_ptr();
  const sim::LatticeUnits& u = sim.units();
  const double cells = std::pow(static_cast<double>(u.n), 3);
  f.model_seconds_per_step = sim::default_cost_model.seconds_per_step(
      cells, sim.cell().mesh.size(), sim::kernel_points(coupling::width(sim.setup().kernel)));
  f.model_seconds_per_tstar = f.model_seconds_per_step * u.steps_per_tstar;
  f.notice = notice_;
  f.events.swap(events_);
  f.paused = paused_;
  f.speed = speed_;
  for (const sim::Stage& st : sim.stages()) f.stages.push_back(st.name);
  f.schedule = sim::Simulation::name(sim.kept_schedule());
  return f;
}

void Session::loop() {
  using clock = std::chrono::steady_clock;
  const double eps = 1e-9;
  std::size_t next_timeline = 0;
  long frame = 0;
  double next_frame = 0;
  Outcome outcome{End::done, ""};
  try {
    runner_->begin();
    auto last_wall = clock::now();
    long last_steps = 0;
    // While paused, a frame shows the state after each batch of changes (and the start).
    bool show_paused = paused_;
    // The speed limit: wall clock and t* when it was last (re)set.
    auto pace_wall = clock::now();
    double pace_t = 0, pace_speed = 0;
    for (;;) {
      const double T = t_offset_ + runner_->simulation().t_star();
      // Timeline commands at their t*, then whatever the UI queued.
      while (next_timeline < opt_.timeline.size() && opt_.timeline[next_timeline].at_t <= T + eps)
        apply(opt_.timeline[next_timeline++]);
      {
        std::unique_lock<std::mutex> l(q_mutex_);
        if (paused_ && queue_.empty() && !stop_ && !show_paused)
          q_cv_.wait(l, [&] { return stop_ || !queue_.empty(); });
        std::vector<Command> q;
        q.swap(queue_);
        l.unlock();
        for (const Command& c : q) apply(c);
        if (!q.empty()) show_paused = true;
      }
      if (stop_) {
        outcome = {End::stopped, "stopped"};
        break;
      }
      if (paused_) {
        if (show_paused) {
          show_paused = false;
          Frame f = make_frame(frame++);
          // This shows the present state: the next frame is a frame interval on.
          const double now = t_offset_ + runner_->simulation().t_star();
          next_frame = std::floor(now / opt_.frame_every + eps) * opt_.frame_every + opt_.frame_every;
          if (!frames_.publish(std::move(f))) {
            outcome = {End::stopped, "no one watches"};
            break;
          }
        }
        pace_speed = -1;  // the pace starts again on resume
        continue;
      }
      show_paused = false;
      const sim::Simulation& sim = runner_->simulation();
      const double now = t_offset_ + sim.t_star();
      // Held to speed_ t* per second: sleep off any lead over the wall clock (in slices short
      // enough that a command or a stop is seen within 50 ms).
      if (speed_ > 0) {
        if (pace_speed != speed_) pace_speed = speed_, pace_wall = clock::now(), pace_t = now;
        const double lead = (now - pace_t) / speed_ - std::chrono::duration<double>(clock::now() - pace_wall).count();
        if (lead > 0) {
          std::unique_lock<std::mutex> l(q_mutex_);
          q_cv_.wait_for(l, std::chrono::duration<double>(std::min(lead, 0.05)), [&] { return stop_ || !queue_.empty(); });
          continue;
        }
      } else {
        pace_speed = 0;
      }
      const bool wall_due = opt_.frame_every_seconds > 0 &&
                            std::chrono::duration<double>(clock::now() - last_wall).count() >= opt_.frame_every_seconds;
      if (now >= next_frame - eps || wall_due) {
        Frame f = make_frame(frame++);
        if (step_once_) f.paused = true;
        const auto w = clock::now();
        const double dt = std::chrono::duration<double>(w - last_wall).count();
        f.measured_steps_per_second = dt > 0 ? (sim.steps() - last_steps) / dt : 0;
        last_wall = w;
        last_steps = sim.steps();
        f.last = !opt_.open_ended && now >= t_end_ - eps;
        if (!frames_.publish(std::move(f))) {
          outcome = {End::stopped, "no one watches"};
          break;
        }
        next_frame = std::floor(now / opt_.frame_every + eps) * opt_.frame_every + opt_.frame_every;
        if (step_once_) step_once_ = false, paused_ = true;
        if (!opt_.open_ended && now >= t_end_ - eps) break;
        if (paused_) continue;
      }
      if (!opt_.open_ended && now >= t_end_ - eps) {
        Frame f = make_frame(frame++);
        f.last = true;
        frames_.publish(std::move(f));
        break;
      }
      if (opt_.loan) runner_->lend_threads(opt_.loan->lent());
      if (const auto alarm = runner_->step()) {
        if (!opt_.open_ended) throw std::runtime_error(alarm->message());
        // Live: the cell stops with the watchdog's reason and the session waits for a reset
        // or a change (a new mesh, theta0 or kernel restarts the cell).
        note("stopped: " + alarm->message() + " (reset, or change the mesh or G, to go on)");
        paused_ = true, show_paused = true;
        continue;
      }
      if (opt_.after_step) opt_.after_step(runner_->simulation());
    }
  } catch (const std::exception& e) {
    outcome = {End::failed, e.what()};
    Frame f;
    f.error = e.what();
    f.last = true;
    frames_.publish(std::move(f));
  }
  // Finishing the files can fail too (a full disk, the folder taken away): the solver thread
  // says so in a last frame instead of taking the process down.
  if (runner_) {
    try {
      runner_->end(outcome);
    } catch (const std::exception& e) {
      Frame f;
      f.error = std::string("the run's files could not be finished: ") + e.what();
      f.last = true;
      frames_.publish(std::move(f));
    }
  }
  frames_.close();
}

}  // namespace rbcx::run
