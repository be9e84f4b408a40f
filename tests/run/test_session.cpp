// The solver thread: frames at their t*, commands applied between steps, live changes that take
// effect at exactly their step, refused changes that leave the run as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include <unistd.h>

#include "tiny_scene.hpp"
#include "membrane/shapes.hpp"
#include "run/session.hpp"

using namespace rbcx;
namespace fs = std::filesystem;

namespace {
fs::path temp(const char* name) { return fs::temp_directory_path() / (std::string(name) + std::to_string(getpid())); }
}  // namespace

TEST(Session, PublishesEveryFrameInRecordingMode) {
  const fixtures::ScratchDir scratch("rbcx_session_frames");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::SessionOptions o;
  o.frame_every = 0.1;
  o.t_end = 0.5;
  run::Session s(scene, {}, o);
  s.start();
  std::vector<run::Frame> frames;
  run::Frame f;
  while (s.next(f)) {
    ASSERT_TRUE(f.error.empty()) << f.error;
    frames.push_back(f);
  }
  ASSERT_EQ(frames.size(), 6u);  // t* = 0, 0.1, ..., 0.5
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].index, static_cast<long>(k));
    EXPECT_GE(frames[k].t_star, 0.1 * k - 1e-9);
    EXPECT_LT(frames[k].t_star, 0.1 * k + 0.01);
    EXPECT_EQ(frames[k].snapshot.positions.cols(), 162);
    EXPECT_FALSE(frames[k].snapshot.flow.empty());
  }
  EXPECT_TRUE(frames.back().last);
  EXPECT_EQ(s.dropped_frames(), 0);
  EXPECT_EQ(s.frame_slices(), 6);
  // The plot history is shared, not copied: every frame points at the same one and sees its
  // first k + 1 points, each frame's own t* among them (read here while nothing appends; the
  // solver thread appended while earlier frames were out, which TSan watches).
  for (std::size_t k = 0; k < frames.size(); ++k) {
    ASSERT_EQ(frames[k].history.points, frames[0].history.points);
    ASSERT_EQ(frames[k].history.size, k + 1);
    EXPECT_EQ(frames[k].history.back().t_star, static_cast<float>(frames[k].t_star));
  }
}

TEST(PlotHistory, KeepsEveryPointAcrossChunks) {
  run::PlotHistory h;
  const std::size_t n = 2 * run::PlotHistory::chunk_points + 3;
  for (std::size_t i = 0; i < n; ++i) h.append({static_cast<float>(i), 0.5f, -static_cast<float>(i)});
  ASSERT_EQ(h.size(), n);
  for (std::size_t i : {std::size_t{0}, run::PlotHistory::chunk_points - 1, run::PlotHistory::chunk_points, n - 1}) {
    EXPECT_EQ(h[i].t_star, static_cast<float>(i));
    EXPECT_EQ(h[i].theta_deg, -static_cast<float>(i));
  }
}

// Frames carry velocity slices only when a view asks for streamlines.
TEST(Session, FramesWithoutStreamlineViewsComputeNoSlices) {
  const fixtures::ScratchDir scratch("rbcx_session_noslices");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::SessionOptions o;
  o.frame_every = 0.1;
  o.t_end = 0.3;
  o.frame_slices = false;
  run::Session s(scene, {}, o);
  s.start();
  run::Frame f;
  int frames = 0;
  while (s.next(f)) {
    ASSERT_TRUE(f.error.empty()) << f.error;
    EXPECT_TRUE(f.snapshot.flow.empty());
    ++frames;
  }
  EXPECT_EQ(frames, 4);
  EXPECT_EQ(s.frame_slices(), 0);
}

// A timeline `G` at t* = 1: with Re = "auto" below its ceiling the shear rate follows G, so the
// wall speed doubles, from the first step that starts at t* >= 1 and not one step earlier.
TEST(Session, TimelineGChangesTheWallSpeedFromExactlyThatStep) {
  const fixtures::ScratchDir scratch("rbcx_session_G");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::SessionOptions o;
  o.frame_every = 0.5;
  o.t_end = 1.2;
  o.timeline.push_back({run::Command::Kind::set_G, 0.002, "", true, 1.0});
  std::vector<std::pair<double, double>> steps;  // (t* at the start of the step, wall speed)
  double t_before = 0;
  o.after_step = [&](const sim::Simulation& sim) {
    steps.emplace_back(t_before, sim.wall_speed());
    t_before = sim.t_star();
  };
  run::Session s(scene, {}, o);
  s.start();
  run::Frame f;
  std::string notice;
  while (s.next(f)) {
    ASSERT_TRUE(f.error.empty()) << f.error;
    if (!f.notice.empty()) notice = f.notice;
  }
  ASSERT_GT(steps.size(), 100u);
  const double u0 = steps.front().second;
  std::size_t changed_at = steps.size();
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (steps[k].second != u0) {
      changed_at = k;
      break;
    }
  ASSERT_LT(changed_at, steps.size());
  EXPECT_GE(steps[changed_at].first, 1.0 - 1e-9);
  EXPECT_LT(steps[changed_at - 1].first, 1.0 - 1e-9);
  EXPECT_NEAR(steps[changed_at].second / u0, 2.0, 1e-12);
  for (std::size_t k = changed_at; k < steps.size(); ++k) EXPECT_EQ(steps[k].second, steps[changed_at].second);
  EXPECT_THAT(notice, ::testing::HasSubstr("G changed live"));
}

// A live G change touches no file and builds no mesh: the scene file is gone before the change
// applies, and the count of meshes built stays where the start left it.
TEST(Session, ALiveGChangeReadsNoFileAndBuildsNoMesh) {
  const fs::path dir = temp("rbcx_session_live");
  const std::string scene = fixtures::write_tiny_scene(dir);
  run::SessionOptions o;
  o.frame_every = 0.1;
  o.t_end = 0.4;
  o.timeline.push_back({run::Command::Kind::set_G, 0.002, "", true, 0.2});
  run::Session s(scene, {}, o);
  s.start();
  fs::remove_all(dir);  // nothing may read it again
  const long built = membrane::cells_built(), terms = membrane::membranes_built();
  run::Frame f;
  std::string notice;
  double G = 0;
  while (s.next(f)) {
    ASSERT_TRUE(f.error.empty()) << f.error;
    notice = f.notice;
    G = f.scene->G;
  }
  EXPECT_THAT(notice, ::testing::HasSubstr("G changed live"));
  EXPECT_DOUBLE_EQ(G, 0.002);
  EXPECT_EQ(membrane::cells_built(), built);
  EXPECT_EQ(membrane::membranes_built(), terms);  // the moduli changed in place (Membrane::retune)
}

// Commands from another thread while the solver runs (TSan watches this one); a change the
// solver cannot take is refused with the reason and the run goes on as it was.
TEST(Session, QueuedCommandsApplyBetweenStepsAndBadOnesAreRefused) {
  const fixtures::ScratchDir scratch("rbcx_session_cmd");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::SessionOptions o;
  o.frame_every = 0.05;
  o.t_end = 0.4;
  run::Session s(scene, {}, o);
  s.start();
  run::Frame f;
  ASSERT_TRUE(s.next(f));
  const double Re0 = f.scene->Re;
  s.post({run::Command::Kind::set_Re, 1000.0, "", false, -1});  // wall Mach far above the limit
  s.post({run::Command::Kind::pause, 0, "", true, -1});
  s.post({run::Command::Kind::resume, 0, "", true, -1});
  s.post({run::Command::Kind::set_effect, 0, "marker", false, -1});
  std::string refused;
  bool marker_off = false;
  while (s.next(f)) {
    ASSERT_TRUE(f.error.empty()) << f.error;
    for (const std::string& e : f.events)
      if (e.rfind("refused", 0) == 0) refused = e;
    EXPECT_DOUBLE_EQ(f.scene->Re, Re0);
    marker_off = marker_off || f.snapshot.marker < 0;
  }
  EXPECT_THAT(refused, ::testing::HasSubstr("Mach"));
  EXPECT_TRUE(marker_off);
}

// theta0 restarts the cell (the clock runs on) and says so.
TEST(Session, Theta0RestartsTheCell) {
  const fixtures::ScratchDir scratch("rbcx_session_restart");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::SessionOptions o;
  o.frame_every = 0.1;
  o.t_end = 0.3;
  o.timeline.push_back({run::Command::Kind::set_theta0, 30.0, "", true, 0.15});
  struct Begins : run::Observer {
    int n = 0;
    void begin(const run::Runner&) override { ++n; }
  } begins_seen;
  o.observers.push_back(&begins_seen);
  run::Session s(scene, {}, o);
  s.start();
  run::Frame f;
  std::vector<run::Frame> fs_;
  while (s.next(f)) fs_.push_back(f);
  ASSERT_EQ(fs_.size(), 4u);
  EXPECT_EQ(begins_seen.n, 2);
  EXPECT_THAT(fs_.back().notice, ::testing::HasSubstr("cell restarted: theta0"));
  EXPECT_DOUBLE_EQ(fs_.back().scene->theta0_deg, 30.0);
  EXPECT_GE(fs_.back().t_star, 0.3 - 1e-9);
}

// Live exploration (rbcx serve): the session starts paused at t* = 0 with a frame to show,
// publishes a frame after each change while paused, and Step runs exactly to the next frame.
TEST(Session, StartsPausedShowsChangesAndSteps) {
  const fixtures::ScratchDir scratch("rbcx_session_paused");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::SessionOptions o;
  o.frame_every = 0.05;
  o.lossless = false;
  o.start_paused = true;
  o.open_ended = true;
  run::Session s(scene, {}, o);
  s.start();
  run::Frame f;
  ASSERT_TRUE(s.next(f));
  EXPECT_TRUE(f.paused);
  EXPECT_EQ(f.steps, 0);
  s.post({run::Command::Kind::set_G, 0.002, "", true, -1});
  ASSERT_TRUE(s.next(f));
  EXPECT_TRUE(f.paused);
  EXPECT_EQ(f.steps, 0);
  EXPECT_DOUBLE_EQ(f.scene->G, 0.002);
  s.post({run::Command::Kind::step, 0, "", true, -1});
  ASSERT_TRUE(s.next(f));
  EXPECT_TRUE(f.paused);
  EXPECT_GT(f.steps, 0);
  EXPECT_NEAR(f.t_star, 0.05, 0.01);
  EXPECT_THAT(f.stages, ::testing::Contains("lattice+shear"));
  s.stop();
}

// Open-ended, a session runs past the scene's t_end and its frames are never the last.
TEST(Session, OpenEndedRunsPastTheEnd) {
  const fixtures::ScratchDir scratch("rbcx_session_open");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::SessionOptions o;
  o.frame_every = 0.1;
  o.t_end = 0.2;
  o.lossless = true;
  o.open_ended = true;
  run::Session s(scene, {}, o);
  s.start();
  run::Frame f;
  do {
    ASSERT_TRUE(s.next(f));
    ASSERT_FALSE(f.last);
  } while (f.t_star < 0.35);
  s.stop();
}

// A speed limit holds the solver to t* per wall second (here 1 t*/s: 0.3 t* take >= 0.3 s).
TEST(Session, SpeedLimitHoldsTheSolverBack) {
  const fixtures::ScratchDir scratch("rbcx_session_speed");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::SessionOptions o;
  o.frame_every = 0.1;
  o.t_end = 0.3;
  o.timeline.push_back({run::Command::Kind::set_speed, 1.0, "", true, 0.0});
  run::Session s(scene, {}, o);
  const auto t0 = std::chrono::steady_clock::now();
  s.start();
  run::Frame f;
  while (s.next(f)) ASSERT_TRUE(f.error.empty()) << f.error;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(wall, 0.29);
}

// Live, a blow-up does not end the session: the cell stops with the watchdog's reason, the
// session pauses, and a reset brings back a cell at t* = 0 that runs.
TEST(Session, ALiveBlowUpPausesWithTheReasonAndResetGoesOn) {
  // As Runner.ABlowUpEndsTheRunWithTheReason: Es dt/(mu dx) = 250, far above the limit.
  const fixtures::ScratchDir scratch("rbcx_session_blowup");
  const std::string scene = fixtures::write_tiny_scene(scratch.path(), 0.000002);
  run::SessionOptions o;
  o.frame_every = 0.05;
  o.lossless = true;
  o.open_ended = true;
  run::Session s(scene, {"flow.Re=0.009", "cell.shape=\"biconcave\""}, o);
  s.start();
  run::Frame f;
  std::string stopped;
  for (int k = 0; k < 2000 && stopped.empty(); ++k) {
    ASSERT_TRUE(s.next(f));
    ASSERT_TRUE(f.error.empty()) << f.error;
    for (const std::string& e : f.events)
      if (e.rfind("stopped: ", 0) == 0) stopped = e;
  }
  ASSERT_FALSE(stopped.empty()) << "the blow-up was never reported";
  EXPECT_TRUE(f.paused);
  EXPECT_THAT(stopped, ::testing::HasSubstr("reset"));
  // Back to a workable cell: the membrane 500 times softer again, then a reset.
  const run::HistoryView before = f.history;
  s.post({run::Command::Kind::set_Re, 0, "", true, -1});
  s.post({run::Command::Kind::set_G, 0.001, "", true, -1});
  s.post({run::Command::Kind::reset, 0, "", true, -1});
  s.post({run::Command::Kind::resume, 0, "", true, -1});
  do {
    ASSERT_TRUE(s.next(f));
    ASSERT_TRUE(f.error.empty()) << f.error;
  } while (f.t_star < 0.1);
  EXPECT_FALSE(f.paused);
  // The reset began a new plot history; a frame from before keeps its own.
  EXPECT_NE(f.history.points, before.points);
  for (std::size_t i = 1; i < f.history.size; ++i)  // one clock, from the reset on
    EXPECT_GE((*f.history.points)[i].t_star, (*f.history.points)[i - 1].t_star);
  EXPECT_EQ(f.history.back().t_star, static_cast<float>(f.t_star));
  EXPECT_GT(before.back().t_star, 0.0f);
  s.stop();
}

// An observer whose end throws (its file cannot be finished) takes neither the process nor the
// other observers' ends with it: the session's last frame carries the reason.
TEST(Session, AFailureToFinishAFileEndsTheSessionWithItsReason) {
  const fixtures::ScratchDir scratch("rbcx_session_end_fails");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::SessionOptions o;
  o.frame_every = 0.1;
  o.t_end = 0.1;
  struct Fails : run::Observer {
    void end(const run::Runner&, const run::Outcome&) override { throw std::runtime_error("disk full"); }
  } fails;
  struct Ends : run::Observer {
    int n = 0;
    void end(const run::Runner&, const run::Outcome&) override { ++n; }
  } ends;
  o.observers = {&fails, &ends};
  run::Session s(scene, {}, o);
  s.start();
  run::Frame f;
  std::string error;
  while (s.next(f)) error = f.error.empty() ? error : f.error;
  EXPECT_THAT(error, ::testing::HasSubstr("disk full"));
  EXPECT_EQ(ends.n, 1);
}
