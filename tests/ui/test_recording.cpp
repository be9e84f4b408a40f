// Recording files: every shipped one loads; bad ones fail before anything runs, naming the file,
// the line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ui/recording.hpp"

using namespace rbcx;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

TEST(Recording, EveryShippedRecordingLoadsWithEachPreset) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(RBCX_SOURCE_DIR) + "/recordings")) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    const ui::Recording r = ui::load_recording(e.path().string());
    EXPECT_FALSE(r.description.empty()) << e.path();
    for (const std::string& p : r.presets) EXPECT_NO_THROW(ui::load_recording(e.path().string(), p)) << e.path() << " " << p;
  }
  EXPECT_GE(n, 6);
}

namespace {
std::string error_of(const std::string& text, const std::string& preset = "") {
  const fs::path dir = fs::temp_directory_path() / "rbcx_recording_test";
  fs::create_directories(dir);
  std::ofstream(dir / "scene.toml") << "[flow]\nG = 0.1\n";
  const fs::path p = dir / "rec.toml";
  std::ofstream(p) << text;
  try {
    ui::load_recording(p.string(), preset);
  } catch (const ui::RecordingError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Recording, BadInputNamesFileLineAndKey) {
  const std::string ok = "description = \"x\"\nscene = \"scene.toml\"\n";
  EXPECT_EQ(error_of(ok + "[[set]]\nt = 0\nG = 0.2\n"), "");
  EXPECT_THAT(error_of(ok + "[capture]\nfps = 3\n"), HasSubstr("rec.toml:4:1: capture.fps is not a key here; allowed: every"));
  EXPECT_THAT(error_of(ok + "[[set]]\nt = 2\n[[set]]\nt = 1\n"), HasSubstr("rec.toml:6:5: set.t must increase"));
  EXPECT_THAT(error_of(ok + "[[set]]\nt = 0\nview = \"top\"\n"), HasSubstr(":5:8: set.view is \"top\"; allowed: \"3d\", \"profile\""));
  EXPECT_THAT(error_of(ok + "[[set]]\nG = 0.2\n"), HasSubstr("set.t is missing"));
  EXPECT_THAT(error_of(ok + "[[set]]\nt = 0\nmesh_level = 7\n"), HasSubstr("set.mesh_level must be an integer 0..5"));
  EXPECT_THAT(error_of(ok + "[capture]\nsize = \"1281x720\"\n"), HasSubstr("capture.size must be \"WIDTHxHEIGHT\", even"));
  EXPECT_THAT(error_of("scene = \"nowhere.toml\"\n"), HasSubstr("scene names"));
  EXPECT_THAT(error_of(ok, "fast"), HasSubstr("no preset 'fast' (it defines none)"));
  EXPECT_THAT(error_of(ok + "[preset.quick]\ncell.mesh_level = 2\n", "full"), HasSubstr("it defines quick"));
  EXPECT_THAT(error_of("scene = 3 4\n"), HasSubstr("rec.toml:1:"));
  // A plot's t is its t* window: two increasing numbers.
  const std::string plot = ok + "[[figure]]\nname = \"p\"\nview = \"plot\"\n";
  EXPECT_EQ(error_of(plot + "t = [0, 8]\n"), "");
  EXPECT_THAT(error_of(plot + "t = 8\n"), HasSubstr("rec.toml:6:5: figure.t for view = \"plot\" is the t* window [from, to]"));
  EXPECT_THAT(error_of(plot + "t = [8, 2]\n"), HasSubstr("figure.t for view = \"plot\" is the t* window"));
}

TEST(Recording, OverridesBecomeSceneSettings) {
  const fs::path dir = fs::temp_directory_path() / "rbcx_recording_ov";
  fs::create_directories(dir);
  std::ofstream(dir / "scene.toml") << "[flow]\nG = 0.1\n";
  std::ofstream(dir / "rec.toml") << "description = \"d\"\nscene = \"scene.toml\"\n[overrides]\nflow.G = 0.3\n"
                                     "[preset.quick]\ncell.mesh_level = 2\ndomain.kernel = \"2-point\"\n"
                                     "[[variant]]\nlabel = \"a\"\n[variant.overrides]\ncell.theta0_deg = 0\n";
  const ui::Recording r = ui::load_recording((dir / "rec.toml").string(), "quick");
  EXPECT_EQ(r.overrides, (std::vector<std::string>{"flow.G=0.29999999999999999", "cell.mesh_level=2", "domain.kernel=\"2-point\""}));
  ASSERT_EQ(r.variants.size(), 1u);
  EXPECT_EQ(r.variants[0].overrides, std::vector<std::string>{"cell.theta0_deg=0"});
}
