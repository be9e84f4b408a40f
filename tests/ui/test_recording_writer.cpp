// A live session written as a recording reads back to the same content: the scene, overrides,
// every change at its exact t* (doubles to the last bit), merged where two fall at one t*.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "ui/recording.hpp"
#include "ui/recording_writer.hpp"

using namespace rbcx;
namespace fs = std::filesystem;

TEST(RecordingWriter, ALiveSessionReadsBackExactly) {
  const fs::path dir = fs::temp_directory_path() / ("rbcx_recwriter" + std::to_string(getpid()));
  fs::create_directories(dir);
  ui::LiveRecording r;
  r.description = "a \"quoted\" description";
  r.scene_path = (fs::path(RBCX_SOURCE_DIR) / "assets/scenes/validation_G0.2.toml").string();
  r.overrides = {"cell.mesh_level=3", "domain.box=8"};
  r.t_end = 0.36023116173166048;
  ui::Change a;
  a.t = 0, a.G = 0.3;
  r.add(a);
  ui::Change b;
  b.t = 0, b.G = 0.1 + 0.2;  // a later value at the same t* wins
  b.disable = {"area_constraint"};
  r.add(b);
  ui::Change c;
  c.t = 0.17957792241548609, c.enable = {"area_constraint"}, c.Re = 0.0, c.kernel = "3-point";
  c.azimuth = -110.4f;
  r.add(c);
  ui::Change early;
  early.t = 0.1;
  EXPECT_THROW(r.add(early), std::invalid_argument);
  ASSERT_EQ(r.timeline.size(), 2u);

  const fs::path p = dir / "live.toml";
  std::ofstream(p) << ui::recording_text(r);
  const ui::Recording back = ui::load_recording(p.string());
  EXPECT_EQ(back.description, r.description);
  EXPECT_EQ(fs::path(back.scene_path), fs::path(r.scene_path));
  ASSERT_EQ(back.overrides.size(), 2u);
  EXPECT_EQ(back.overrides[0], "cell.mesh_level=3");
  EXPECT_EQ(back.t_end, r.t_end);
  ASSERT_EQ(back.timeline.size(), 2u);
  EXPECT_EQ(back.timeline[0].t, 0.0);
  EXPECT_EQ(*back.timeline[0].G, 0.1 + 0.2);
  EXPECT_EQ(back.timeline[0].disable, std::vector<std::string>{"area_constraint"});
  EXPECT_EQ(back.timeline[1].t, 0.17957792241548609);
  EXPECT_EQ(back.timeline[1].enable, std::vector<std::string>{"area_constraint"});
  EXPECT_EQ(*back.timeline[1].Re, 0.0);
  EXPECT_EQ(*back.timeline[1].kernel, "3-point");
  EXPECT_EQ(*back.timeline[1].azimuth, -110.4f);
  // The full preset raises the mesh to the paper's level 4.
  const ui::Recording full = ui::load_recording(p.string(), "full");
  EXPECT_EQ(full.overrides.back(), "cell.mesh_level=4");
  fs::remove_all(dir);
}

TEST(RecordingWriter, NewSetKeysAreCheckedLikeTheOthers) {
  const fs::path dir = fs::temp_directory_path() / ("rbcx_recwriter_bad" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string scene = (fs::path(RBCX_SOURCE_DIR) / "assets/scenes/validation_G0.2.toml").string();
  for (const char* bad : {"kernel = \"5-point\"", "enable = [\"gravity\"]", "disable = \"marker\"", "Re = \"fast\"",
                          "bending = -1"}) {
    const fs::path p = dir / "bad.toml";
    std::ofstream(p) << "scene = \"" << scene << "\"\n[[set]]\nt = 0\n" << bad << "\n";
    try {
      ui::load_recording(p.string());
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ui::RecordingError& e) {
      EXPECT_NE(std::string(e.what()).find("set."), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}
