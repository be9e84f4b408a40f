// Every shipped scene runs long enough to be classified (issue 15; label `long`, on demand:
// about an hour on 2 cores). Each scene runs at level 3 at most (`--set cell.mesh_level=3` when
// it asks for more; the regime does not change with it, its numbers do) to its own t_end, and its
// regime must be the one the scene is made to show. A new scene needs an entry here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "../app/shell.hpp"
#include "io/results_reader.hpp"
#include "scene/scene.hpp"

namespace {
namespace fs = std::filesystem;

// What each scene is for. An empty string: not yet long enough, with the reason (issue 15 keeps it open).
const std::map<std::string, std::string> expected = {
    {"capsule_neohookean_G0.05", "tank-treading"},
    {"capsule_neohookean_G0.1", "tank-treading"},
    {"capsule_neohookean_bending_G0.05", "tank-treading"},
    {"capsule_skalak_G0.01", "tank-treading"},
    {"orientation_theta0_0", "tumbling"},
    {"orientation_theta0_45", "tumbling"},
    {"orientation_theta0_90", "tumbling"},
    {"tumbling_G0.0005", "tumbling"},
    {"tumbling_G0.001", "tumbling"},
    {"tumbling_G0.0025", "tumbling"},
    {"tumbling_G0.005", "tumbling"},
    {"swinging_G0.87", "swinging"},
    {"swinging_G1.0", "swinging"},
    {"swinging_G1.5", "swinging"},
    {"swinging_G2.3", "swinging"},
    {"validation_G0.2", "swinging"},  // t* = 60 with bending 0.04 G (the scene says why)
    {"mesh_resolution_G0.025", "tumbling"},
    {"spheroid_jeffery", "tumbling"},
};

std::vector<std::string> scenes() {
  std::vector<std::string> v;
  for (const auto& f : fs::directory_iterator(std::string(RBCX_SOURCE_DIR) + "/assets/scenes"))
    if (f.path().extension() == ".toml") v.push_back(f.path().stem().string());
  std::sort(v.begin(), v.end());
  return v;
}

class ShippedScene : public ::testing::TestWithParam<std::string> {};
}  // namespace

TEST(ShippedScenes, EachHasAnExpectedRegime) {
  for (const std::string& s : scenes()) EXPECT_TRUE(expected.count(s)) << s << " has no expected regime here";
}

TEST_P(ShippedScene, RunsLongEnoughToBeClassified) {
  const std::string& name = GetParam();
  const auto e = expected.find(name);
  ASSERT_NE(e, expected.end());
  if (e->second.empty()) GTEST_SKIP() << name << ": not yet long enough to classify (issue 15)";
  const std::string path = std::string(RBCX_SOURCE_DIR) + "/assets/scenes/" + name + ".toml";
  const int level = rbcx::scene::load(path).mesh_level;
  const fs::path dir = fs::temp_directory_path() / ("rbcx_shipped_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const cli_test::Result r = cli_test::rbcx("run " + path + (level > 3 ? " --set cell.mesh_level=3" : "") +
                                            " --set run.snapshot_every=0 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const rbcx::io::ResultsReader res((dir / "results.h5").string());
  EXPECT_EQ(res.text_attribute("regime"), e->second) << res.text_attribute("regime_why");
  // Its cycles: at least one whole period; a tumble's last is the period reported.
  const std::vector<double> periods = res.column("/regime_cycles/period");
  EXPECT_FALSE(periods.empty());
  if (e->second == "tumbling" && !periods.empty()) {
    EXPECT_DOUBLE_EQ(periods.back(), res.attribute("regime_period"));
  }
  std::printf("%s: %s, period %.3g t*, tank-treading period %.3g t*\n", name.c_str(), res.text_attribute("regime").c_str(),
              res.attribute("regime_period"), res.attribute("tank_treading_period"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene, ::testing::ValuesIn(scenes()), [](const auto& p) {
  std::string s = p.param;
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
});
