// `rbcx study cost`: a tiny ladder runs, writes its table, CSV, chart and cost model, and the
// cost model is what `rbcx check --cost-model` then uses; bad input is refused before any run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shell.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

using ::testing::HasSubstr;
using namespace cli_test;
namespace fs = std::filesystem;

namespace {
const std::string scene = std::string(RBCX_SOURCE_DIR) + "/assets/scenes/capsule_skalak_G0.01.toml";
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(Study, TinyLadderWritesTableChartAndCostModel) {
  const fs::path dir = fs::temp_directory_path() / ("rbcx_study_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const Result r = rbcx("study cost " + scene + " --set domain.box=5 --levels 0,1 --kernels 2,4 --t 0.1 --size 640x360 --out " +
                        dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"cost.md", "cost.csv", "cost.png", "cost_model.toml"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "cost.md.partial"));
  // Four runs, one finest (level 1, 4-point), each with its own results.
  const std::string csv = slurp(dir / "cost.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_THAT(csv, HasSubstr("L1_R"));
  EXPECT_TRUE(fs::exists(dir / "runs"));
  int results = 0;
  for (const auto& e : fs::directory_iterator(dir / "runs")) results += fs::exists(e.path() / "results.h5");
  EXPECT_EQ(results, 4);
  const std::string md = slurp(dir / "cost.md");
  EXPECT_THAT(md, HasSubstr("(finest)"));
  EXPECT_THAT(md, HasSubstr("Published steady D"));  // a Skalak sphere at G = 0.01: small-deformation theory
  EXPECT_THAT(md, HasSubstr("Cost model:"));
  // The fitted model is what check uses when asked.
  const Result c = rbcx("check " + scene + " --cost-model " + (dir / "cost_model.toml").string());
  EXPECT_EQ(c.code, 0) << c.out;
  EXPECT_THAT(c.out, HasSubstr((dir / "cost_model.toml").string()));
  fs::remove_all(dir);
}

TEST(Study, BadInputIsRefusedBeforeAnythingRuns) {
  const fs::path dir = fs::temp_directory_path() / ("rbcx_study_bad_" + std::to_string(getpid()));
  fs::remove_all(dir);
  Result r = rbcx("study cost " + scene + " --levels 2,7 --out " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("--levels takes mesh levels 0-5"));
  r = rbcx("study cost " + scene + " --kernels 5 --out " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("--kernels takes 2, 3 and 4"));
  r = rbcx("study cost " + scene + " --set cell.mesh_levl=2 --out " + dir.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("cell.mesh_levl"));
  r = rbcx("study speed " + scene);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("studies: cost"));
  EXPECT_FALSE(fs::exists(dir));  // nothing written
  // A cost model file with a wrong key names it.
  const fs::path bad = fs::temp_directory_path() / ("rbcx_bad_model_" + std::to_string(getpid()) + ".toml");
  std::ofstream(bad) << "per_cell = 1e-8\nper_nodes = 2\n";
  r = rbcx("check " + scene + " --cost-model " + bad.string());
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("per_nodes"));
  fs::remove(bad);
}
