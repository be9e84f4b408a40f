// `rbcx play` end to end: a short recording played twice gives identical frames and an identical
// results file; the panel shows in the frames and hides when asked; bad recordings fail before
// anything runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shell.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

using ::testing::HasSubstr;
using namespace cli_test;
namespace fs = std::filesystem;

namespace {
std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
// A tiny scene and a recording of it: 4 frames of 320 x 240.
fs::path write_recording(const fs::path& dir, bool panel) {
  fs::create_directories(dir);
  std::ofstream(dir / "tiny.toml") << "[cell]\nshape = \"sphere\"\nC = 1\nmesh_level = 2\n[flow]\nG = 0.05\n"
                                      "[domain]\nbox = 5\nresolution = 3\n[run]\nt_end = 0.3\nsnapshot_every = 0.1\n";
  const fs::path rec = dir / (panel ? "rec.toml" : "rec_nopanel.toml");
  std::ofstream(rec) << "description = \"test\"\nscene = \"tiny.toml\"\n[capture]\nevery = 0.1\nsize = \"320x240\"\n"
                        "outputs = [\"frames\", \"results\", \"movie\"]\n[[set]]\nt = 0\npanel = "
                     << (panel ? "true" : "false") << "\n[[set]]\nt = 0.15\nG = 0.1\n";
  return rec;
}
fs::path temp(const char* name) { return fs::temp_directory_path() / (std::string(name) + std::to_string(getpid())); }
}  // namespace

TEST(Play, SameRecordingGivesIdenticalFramesAndResults) {
  const fs::path dir = temp("rbcx_play_det");
  fs::remove_all(dir);
  const fs::path rec = write_recording(dir, true);
  for (const char* out : {"a", "b"}) {
    const Result r = rbcx("play " + rec.string() + " --out " + (dir / out).string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("done: 4 frames"));
  }
  for (int k = 0; k < 4; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame_%05d.png", k);
    ASSERT_TRUE(fs::exists(dir / "a" / name)) << name;
    EXPECT_EQ(bytes(dir / "a" / name), bytes(dir / "b" / name)) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "a" / "frames" / "frame_00004.png"));
  EXPECT_EQ(bytes(dir / "a" / "results.h5"), bytes(dir / "b" / "results.h5"));
  EXPECT_GT(bytes(dir / "a" / "results.h5").size(), 10000u);
  // The results are complete while ffmpeg runs beside them (it must not hold their lock).
  EXPECT_TRUE(fs::exists(dir / "a" / "results.xdmf"));
  EXPECT_TRUE(fs::exists(dir / "a" / "movie.mp4"));
  fs::remove_all(dir);
}

TEST(Play, PanelShowsInTheFramesAndHidesWhenAsked) {
  const fs::path dir = temp("rbcx_play_panel");
  fs::remove_all(dir);
  auto panel_pixels = [&](bool panel) {
    const fs::path rec = write_recording(dir, panel);
    const fs::path out = dir / (panel ? "on" : "off");
    const Result r = rbcx("play " + rec.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.out;
    int w = 0, h = 0, n = 0;
    unsigned char* img = stbi_load((out / "frames/frame_00002.png").string().c_str(), &w, &h, &n, 4);
    EXPECT_NE(img, nullptr);
    if (!img) return 0.0;
    // The panel's place: the right quarter of the frame.
    long differ = 0, all = 0;
    for (int y = 20; y < h - 20; ++y)
      for (int x = w - w / 4; x < w - 10; ++x, ++all) {
        const unsigned char* p = img + 4 * (static_cast<std::size_t>(y) * w + x);
        differ += p[0] < 250 || p[1] < 250 || p[2] < 250;
      }
    stbi_image_free(img);
    return static_cast<double>(differ) / all;
  };
  EXPECT_GT(panel_pixels(true), 0.9);
  EXPECT_LT(panel_pixels(false), 0.5);
  fs::remove_all(dir);
}

TEST(Play, BadRecordingFailsBeforeAnySimulation) {
  const fs::path dir = temp("rbcx_play_bad");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "s.toml") << "[flow]\nG = 0.1\n";
  std::ofstream(dir / "bad.toml") << "description = \"x\"\nscene = \"s.toml\"\n[[set]]\nt = 1\n[[set]]\nt = 0.5\n";
  Result r = rbcx("play " + (dir / "bad.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("bad.toml:6:5: set.t must increase"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  std::ofstream(dir / "bad2.toml") << "description = \"x\"\nscene = \"s.toml\"\n[overrides]\nflow.G = -1\n";
  r = rbcx("play " + (dir / "bad2.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("flow.G"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  r = rbcx("play /no/such/recording.toml");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("cannot read the recording"));
  EXPECT_EQ(rbcx("play --list").code, 0);
  fs::remove_all(dir);
}

// Velocity slices are computed only where something asks for them: frames whose views show
// streamlines, snapshots of a scene with the flow_field output. Streamlines off in every view and
// flow_field off: none at all; the default views: one per frame.
TEST(Play, SlicesOnlyWhereAViewOrOutputAsksForThem) {
  const fs::path dir = temp("rbcx_play_slices");
  fs::remove_all(dir);
  const fs::path rec = write_recording(dir, false);
  const Result with = rbcx("play " + rec.string() + " --out " + (dir / "with").string());
  ASSERT_EQ(with.code, 0) << with.out;
  EXPECT_THAT(with.out, HasSubstr("velocity slices: 4 for frames, 4 for results snapshots"));
  std::ofstream(dir / "rec_off.toml") << "description = \"no streamlines\"\nscene = \"tiny.toml\"\n"
                                         "[overrides.effects]\ndisable = [\"flow_field\"]\n"
                                         "[capture]\nevery = 0.1\nsize = \"320x240\"\noutputs = [\"frames\", \"results\"]\n"
                                         "[[set]]\nt = 0\nflow = \"off\"\n";
  const Result without = rbcx("play " + (dir / "rec_off.toml").string() + " --out " + (dir / "without").string());
  ASSERT_EQ(without.code, 0) << without.out;
  EXPECT_THAT(without.out, HasSubstr("velocity slices: 0 for frames, 0 for results snapshots"));
  fs::remove_all(dir);
}
