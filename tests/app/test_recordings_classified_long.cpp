// Every shipped recording runs long enough to be classified (issue 15; label `long`, on demand:
// about 35 minutes on one core, frames and movies included). Each recording plays at its quick
// preset, as `rbcx play` would, and every cell it writes (results.h5, results_2.h5, ... for side
// by side variants) must end with the regime the recording is made to show. The quick preset is
// the one a user plays first; the full ones run the same timeline on finer meshes (hours).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "io/results_reader.hpp"
#include "shell.hpp"

namespace {
namespace fs = std::filesystem;

// What each recording shows, by its path under recordings/. A new recording needs an entry.
const std::map<std::string, std::string> expected = {
    {"default", "swinging"},
    {"initial_angles", "tumbling"},
    {"mesh_resolution", "tumbling"},
    {"sweep_G", "swinging"},  // classified since its last change, G = 0.2 at t* = 32
    {"swinging_G0.87", "swinging"},
    {"tumbling_G0.001", "tumbling"},
    {"validation_G0.2", "swinging"},
    {"paper/fig06_mesh_resolution", "tumbling"},
    {"paper/fig07_09_validation", "swinging"},
    {"paper/fig10_12_tumbling", "tumbling"},
    {"paper/fig13_14_swinging", "swinging"},
    {"paper/fig15_16_orientation", "tumbling"},
};

std::vector<std::string> recordings() {
  const fs::path root = fs::path(RBCX_SOURCE_DIR) / "recordings";
  std::vector<std::string> v;
  for (const auto& f : fs::recursive_directory_iterator(root))
    if (f.path().extension() == ".toml") v.push_back(fs::relative(f.path(), root).replace_extension().generic_string());
  std::sort(v.begin(), v.end());
  return v;
}

class ShippedRecording : public ::testing::TestWithParam<std::string> {};
}  // namespace

TEST(ShippedRecordings, EachHasAnExpectedRegime) {
  for (const std::string& r : recordings()) EXPECT_TRUE(expected.count(r)) << r << " has no expected regime here";
}

TEST_P(ShippedRecording, PlaysLongEnoughToBeClassified) {
  const std::string& name = GetParam();
  const auto e = expected.find(name);
  ASSERT_NE(e, expected.end());
  std::string flat = name;
  std::replace(flat.begin(), flat.end(), '/', '_');
  const fs::path dir = fs::temp_directory_path() / ("rbcx_recording_" + flat + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const cli_test::Result r = cli_test::rbcx("play " + std::string(RBCX_SOURCE_DIR) + "/recordings/" + name +
                                            ".toml --preset quick --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  int cells = 0;
  for (const auto& f : fs::directory_iterator(dir)) {
    const std::string file = f.path().filename().string();
    if (file.rfind("results", 0) != 0 || f.path().extension() != ".h5") continue;
    ++cells;
    const rbcx::io::ResultsReader res(f.path().string());
    EXPECT_EQ(res.text_attribute("regime"), e->second) << file << ": " << res.text_attribute("regime_why");
    std::printf("%s %s: %s, period %.3g t*, tank-treading period %.3g t*, since t* = %g\n", name.c_str(), file.c_str(),
                res.text_attribute("regime").c_str(), res.attribute("regime_period"), res.attribute("tank_treading_period"),
                res.attribute("regime_since_t_star"));
  }
  EXPECT_GE(cells, 1) << "no results file in " << dir;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Recordings, ShippedRecording, ::testing::ValuesIn(recordings()), [](const auto& p) {
  std::string s = p.param;
  for (char& c : s)
    if (c == '.' || c == '/') c = '_';
  return s;
});
