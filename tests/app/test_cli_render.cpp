// `rbcx render` end to end: figures, frames and a movie from a real (tiny) run, and clear
// errors without output for bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shell.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using ::testing::HasSubstr;
using namespace cli_test;
namespace fs = std::filesystem;

namespace {

// One small run shared by the tests: 5 snapshots of a level-2 sphere.
class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Per process: ctest runs each test in its own process, in parallel.
    dir_ = fs::temp_directory_path() / ("rbcx_cli_render_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    const Result r = rbcx("run " + std::string(RBCX_SOURCE_DIR) +
                          "/assets/scenes/capsule_skalak_G0.01.toml --set cell.mesh_level=2 --set domain.resolution=4 "
                          "--set run.t_end=0.2 --set run.snapshot_every=0.05 --out " + dir_.string());
    ASSERT_EQ(r.code, 0) << r.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string h5() { return (dir_ / "results.h5").string(); }
  static fs::path dir_;
};
fs::path Render::dir_;
}  // namespace

TEST_F(Render, EveryViewWritesAFigure) {
  for (const char* v : {"3d", "profile", "montage", "plot"}) {
    const fs::path out = dir_ / (std::string("fig_") + v + ".png");
    const Result r = rbcx("render " + h5() + " --view " + v + " --size 320x240 --out " + out.string());
    EXPECT_EQ(r.code, 0) << v << ": " << r.out;
    ASSERT_TRUE(fs::exists(out)) << v;
    EXPECT_GT(fs::file_size(out), 1000u) << v;
  }
}

TEST_F(Render, FramesAndMovieCoverEverySnapshot) {
  const fs::path frames = dir_ / "frames", movie = dir_ / "movie.mp4";
  const Result r = rbcx("render " + h5() + " --size 320x240 --frames " + frames.string() + " --movie " + movie.string() +
                        " --tstar-per-second 0.5");
  ASSERT_EQ(r.code, 0) << r.out;
  int n = 0;
  for (const auto& e : fs::directory_iterator(frames)) n += e.path().extension() == ".png";
  EXPECT_EQ(n, 5);
  // 5 snapshots 0.05 apart at 0.5 t* per second: 10 frames per second, 0.5 s.
  const Result p = shell("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                         "stream=codec_name,width,height,pix_fmt,nb_read_frames,r_frame_rate -of default=nw=1 " +
                         movie.string());
  ASSERT_EQ(p.code, 0) << p.out;
  EXPECT_THAT(p.out, HasSubstr("codec_name=h264"));
  EXPECT_THAT(p.out, HasSubstr("width=320"));
  EXPECT_THAT(p.out, HasSubstr("height=240"));
  EXPECT_THAT(p.out, HasSubstr("pix_fmt=yuv420p"));
  EXPECT_THAT(p.out, HasSubstr("nb_read_frames=5"));
  EXPECT_THAT(p.out, HasSubstr("r_frame_rate=10/1"));
  EXPECT_FALSE(fs::exists(dir_ / "movie.mp4.partial.mp4"));
}

TEST_F(Render, PlotOverlaysRunsAndReferenceCurves) {
  const fs::path csv = dir_ / "published.csv", out = dir_ / "overlay.png";
  std::ofstream(csv) << "t_star,D_xy\n0,0\n0.1,0.03\n0.2,0.05\n";
  const Result r = rbcx("render " + h5() + " " + h5() + " --view plot --reference " + csv.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(out));
  std::ofstream(csv) << "t_star,pressure\n0,1\n";
  const Result bad = rbcx("render " + h5() + " --view plot --reference " + csv.string() + " --out " + out.string());
  EXPECT_EQ(bad.code, 1);
  EXPECT_THAT(bad.out, HasSubstr("unknown column 'pressure': allowed are D_xy, theta_deg"));
}

// A plot's --t is its t* window: the whole run's window draws the default figure, a shorter one
// another (the curves cut at its end, the axis rescaled).
TEST_F(Render, PlotWindowSetsTheTimeAxis) {
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const fs::path all = dir_ / "plot_all.png", whole = dir_ / "plot_whole.png", part = dir_ / "plot_part.png";
  ASSERT_EQ(rbcx("render " + h5() + " --view plot --size 320x240 --out " + all.string()).code, 0);
  ASSERT_EQ(rbcx("render " + h5() + " --view plot --t 0,0.2 --size 320x240 --out " + whole.string()).code, 0);
  ASSERT_EQ(rbcx("render " + h5() + " --view plot --t 0,0.1 --size 320x240 --out " + part.string()).code, 0);
  EXPECT_EQ(bytes(all), bytes(whole));
  EXPECT_NE(bytes(all), bytes(part));
}

// Bad input: a clear message, a non-zero exit, and no file written (an old figure stays whole).
TEST_F(Render, BadInputIsAClearErrorAndWritesNothing) {
  const fs::path out = dir_ / "keep.png";
  std::ofstream(out) << "old figure";
  const fs::path foreign = dir_ / "foreign.h5";
  std::ofstream(foreign) << "not hdf5";
  struct Case {
    std::string args, message;
    int code;
  };
  const Case cases[] = {
      {"/no/such/results.h5", "missing, or not an HDF5 file", 1},
      {foreign.string(), "missing, or not an HDF5 file", 1},
      {h5() + " --t 7.5", "t* = 7.5 is outside the snapshots, which run from t* = 0 to 0.2", 1},
      {h5() + " --view sideways", "--view takes 3d, profile, montage or plot", 2},
      {h5() + " --size 100000x100000", "--size 100000x100000 is too large", 2},
      {h5() + " --size big", "--size takes WIDTHxHEIGHT", 2},
      {h5() + " --colour pressure", "allowed are none, tension, area, height", 2},
      {h5() + " --view plot --t 0.1", "--t for --view plot is the t* window FROM,TO", 2},
      {h5() + " --view plot --t 0.2,0.1", "--t for --view plot is the t* window FROM,TO", 2},
  };
  for (const Case& c : cases) {
    const Result r = rbcx("render " + c.args + " --out " + out.string());
    EXPECT_EQ(r.code, c.code) << c.args << ": " << r.out;
    EXPECT_THAT(r.out, HasSubstr(c.message)) << c.args;
    std::ifstream in(out);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "old figure") << c.args;
  }
}
