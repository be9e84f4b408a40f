// results.xdmf opens in ParaView's default reader as a time series of the membrane (issue
// acceptance): pvpython's OpenDataFile on a run with four snapshots gives four time steps, each
// with every node and triangle, and the shape changes between them; a run without snapshots
// opens as the reference cell. Needs python3-paraview (scripts/deps --test installs it).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "../app/shell.hpp"

using ::testing::HasSubstr;
using namespace cli_test;
namespace fs = std::filesystem;

namespace {
const std::string scene = std::string(RBCX_SOURCE_DIR) +
                          "/assets/scenes/capsule_skalak_G0.01.toml --set cell.mesh_level=2 --set domain.box=5";
Result open_in_paraview(const fs::path& xdmf) {
  return shell("/usr/bin/python3 " + std::string(RBCX_SOURCE_DIR) + "/tests/io/paraview_open.py " + xdmf.string() +
               " | grep -E '^(reader|steps|time) '");
}
}  // namespace

TEST(Paraview, ResultsOpenInTheDefaultReaderAsATimeSeries) {
  const fs::path dir = fs::temp_directory_path() / ("rbcx_paraview_" + std::to_string(getpid()));
  fs::remove_all(dir);
  Result r = rbcx("run " + scene + " --set run.t_end=0.3 --set run.snapshot_every=0.1 --out " + (dir / "a").string());
  ASSERT_EQ(r.code, 0) << r.out;
  r = open_in_paraview(dir / "a" / "results.xdmf");
  ASSERT_THAT(r.out, HasSubstr("steps 4")) << r.out;
  std::istringstream lines(r.out);
  std::vector<std::string> xmax;
  for (std::string l; std::getline(lines, l);) {
    if (l.rfind("time ", 0) != 0) continue;
    EXPECT_THAT(l, HasSubstr("points 162 cells 320")) << l;
    xmax.push_back(l.substr(l.find("xmax")));
  }
  ASSERT_EQ(xmax.size(), 4u);
  EXPECT_NE(xmax.front(), xmax.back());  // the membrane moves between the steps
  r = rbcx("run " + scene + " --set run.t_end=0.05 --set run.snapshot_every=0 --out " + (dir / "b").string());
  ASSERT_EQ(r.code, 0) << r.out;
  r = open_in_paraview(dir / "b" / "results.xdmf");
  EXPECT_THAT(r.out, HasSubstr("points 162 cells 320")) << r.out;
  fs::remove_all(dir);
}
