// The rbcx command line, end to end: exit codes, messages and files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shell.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

using ::testing::HasSubstr;
using namespace cli_test;
namespace fs = std::filesystem;

namespace {
const std::string scenes = std::string(RBCX_SOURCE_DIR) + "/assets/scenes/";
}  // namespace

TEST(Cli, HelpListsTheSubcommands) {
  const Result r = rbcx("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* c : {"run", "check", "bench"}) EXPECT_THAT(r.out, HasSubstr(std::string("  ") + c));
}

TEST(Cli, UnknownCommandAndOptionAreUsageErrors) {
  EXPECT_EQ(rbcx("fly").code, 2);
  const Result r = rbcx("check " + scenes + "validation_G0.2.toml --fast");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("unknown option '--fast'"));
}

// Frame-rate and sample-count flags name their range; nothing starts with a value outside it.
TEST(Cli, ServeFpsAndBenchRenderMsaaRefuseValuesOutsideTheirRange) {
  for (const char* v : {"0", "61", "twenty"}) {
    const Result r = rbcx(std::string("serve --fps ") + v);
    EXPECT_EQ(r.code, 2) << v;
    EXPECT_THAT(r.out, HasSubstr("--fps needs a whole number from 1 to 60")) << v;
  }
  for (const char* v : {"0", "17", "4x"}) {
    const Result r = rbcx(std::string("bench render --msaa ") + v);
    EXPECT_EQ(r.code, 2) << v;
    EXPECT_THAT(r.out, HasSubstr("--msaa takes a whole number of samples per pixel, 1 to 16")) << v;
  }
  const Result ok = rbcx("bench render --sizes 64x48 --seconds 0.05 --msaa 1 --json");
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_THAT(ok.out, HasSubstr("\"msaa\": 1"));
}

// `bench render --live` draws what `rbcx serve` draws: its default level-3 cell with the live
// panel, single-sampled, and reports the CPU time per frame with the panel drawn and kept.
TEST(Cli, BenchRenderLiveDrawsTheServedFrame) {
  const Result r = rbcx("bench render --live --sizes 320x180 --seconds 0.05 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("\"live\": true"));
  EXPECT_THAT(r.out, HasSubstr("\"msaa\": 1"));
  EXPECT_THAT(r.out, HasSubstr("\"nodes\": 642"));
  EXPECT_THAT(r.out, HasSubstr("\"kept_panel_cpu_ms\": "));
  EXPECT_THAT(r.out, HasSubstr("\"jpeg_ms\": "));
  const Result plain = rbcx("bench render --sizes 64x48 --seconds 0.05 --json");
  ASSERT_EQ(plain.code, 0) << plain.out;
  EXPECT_THAT(plain.out, HasSubstr("\"live\": false"));
  EXPECT_THAT(plain.out, HasSubstr("\"msaa\": 4"));
  EXPECT_THAT(plain.out, HasSubstr("\"kept_panel_cpu_ms\": 0.000"));
}

TEST(Cli, CheckPrintsLatticeParametersAndWarnsWithTheKeyToChange) {
  Result r = rbcx("check " + scenes + "validation_G0.2.toml");
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("tau = 1"));
  EXPECT_THAT(r.out, HasSubstr("Es dt/(mu dx)"));
  EXPECT_THAT(r.out, HasSubstr("per t*"));
  EXPECT_THAT(r.out, HasSubstr("ok: inside the method's validity"));
  r = rbcx("check " + scenes + "validation_G0.2.toml --set cell.mesh_level=2");
  EXPECT_THAT(r.out, HasSubstr("warning: R = 2.78 lattice spacings"));
  EXPECT_THAT(r.out, HasSubstr("domain.resolution >= 8"));
  r = rbcx("check " + scenes + "tumbling_G0.0005.toml --set flow.Re=0.1");
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("warning: flow.Re = 0.1 makes Es dt/(mu dx)"));
  EXPECT_THAT(r.out, HasSubstr("flow.Re = \"auto\""));
  // A long tank-treading run without the bending that keeps it from folding (issue 15) is told
  // so; the shipped swinging scenes carry it.
  r = rbcx("check " + scenes + "validation_G0.2.toml --set cell.bending=0 --set run.t_end=60");
  EXPECT_THAT(r.out, HasSubstr("warning: cell.bending = 0 at G = 0.2"));
  EXPECT_THAT(r.out, HasSubstr("set cell.bending = 0.008"));
  r = rbcx("check " + scenes + "validation_G0.2.toml");  // its own t* = 60 carries the bending
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("cell.bending =")));
  for (const char* G : {"0.87", "1.0", "1.5", "2.3"}) {
    r = rbcx("check " + scenes + "swinging_G" + G + ".toml");
    EXPECT_EQ(r.code, 0) << G;
    EXPECT_THAT(r.out, ::testing::Not(HasSubstr("cell.bending ="))) << G;
  }
}

// `rbcx run` and `rbcx play` print the warnings `rbcx check` prints for the same scene: the same
// lines, from one place (scene/validity.hpp).
TEST(Cli, RunAndPlayPrintTheWarningsCheckPrints) {
  const fs::path dir = fs::temp_directory_path() / "rbcx_cli_warnings";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // R = 3 (below the quantitative resolution) and tau = 0.52 (close to 1/2): two warnings.
  std::ofstream(dir / "warn.toml") << "[cell]\nshape = \"sphere\"\nC = 1\nmesh_level = 2\n[flow]\nG = 0.05\n"
                                      "[domain]\nbox = 5\nresolution = 3\ntau = 0.52\n[run]\nt_end = 0.05\n";
  std::ofstream(dir / "rec.toml") << "description = \"warnings\"\nscene = \"warn.toml\"\n[capture]\nevery = 0.05\n"
                                     "size = \"160x120\"\noutputs = [\"results\"]\n";
  auto warnings = [](const std::string& out) {
    std::set<std::string> w;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("warning: ", 0) == 0) w.insert(line);
    return w;
  };
  const Result check = rbcx("check " + (dir / "warn.toml").string());
  const Result run = rbcx("run " + (dir / "warn.toml").string() + " --out " + (dir / "run").string());
  const Result play = rbcx("play " + (dir / "rec.toml").string() + " --out " + (dir / "play").string());
  ASSERT_EQ(check.code, 0) << check.out;
  ASSERT_EQ(run.code, 0) << run.out;
  ASSERT_EQ(play.code, 0) << play.out;
  const std::set<std::string> expected = warnings(check.out);
  EXPECT_GE(expected.size(), 2u) << check.out;
  EXPECT_THAT(check.out, HasSubstr("domain.tau = 0.52"));
  EXPECT_EQ(warnings(run.out), expected) << run.out;
  EXPECT_EQ(warnings(play.out), expected) << play.out;
  fs::remove_all(dir);
}

TEST(Cli, BadSceneFailsBeforeAnySimulation) {
  const fs::path dir = fs::temp_directory_path() / "rbcx_cli_bad";
  fs::remove_all(dir);
  const Result r = rbcx("run " + scenes + "validation_G0.2.toml --set cell.mesh_level=9 --out " + dir.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("cell.mesh_level must be an integer 0..5"));
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_EQ(rbcx("run /no/such/scene.toml").code, 1);
}

TEST(Cli, RunWritesResultsAndXdmf) {
  const fs::path dir = fs::temp_directory_path() / "rbcx_cli_run";
  fs::remove_all(dir);
  const Result r = rbcx("run " + scenes + "capsule_skalak_G0.01.toml --set cell.mesh_level=2 --set domain.resolution=4 "
                        "--set run.t_end=0.2 --set run.snapshot_every=0.1 --out " + dir.string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("done: t* = 0.2"));
  EXPECT_THAT(r.out, HasSubstr("5 samples, 3 snapshots"));
  EXPECT_TRUE(fs::exists(dir / "results.h5"));
  EXPECT_TRUE(fs::exists(dir / "results.xdmf"));
  EXPECT_FALSE(fs::exists(dir / "results.h5.partial"));
  fs::remove_all(dir);
}

// One writer per output folder: while another process holds the folder's lock (here this test),
// `rbcx run` and `rbcx play` stop with a message naming the folder and the holder, and the
// results already there are left as they were. Once it is released, the same run goes ahead.
TEST(Cli, ASecondWriterOfOneFolderStopsBeforeWritingAnything) {
  const fs::path dir = fs::temp_directory_path() / "rbcx_cli_locked";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "results.h5") << "another run's results";
  const int fd = open((dir / ".rbcx-writer.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string holder = "pid 4242 (rbcx serve)\n";
  ASSERT_EQ(write(fd, holder.data(), holder.size()), static_cast<ssize_t>(holder.size()));
  const std::string run = "run " + scenes + "capsule_skalak_G0.01.toml --set cell.mesh_level=2 --set domain.resolution=4 "
                          "--set run.t_end=0.05 --out " + dir.string();
  Result r = rbcx(run);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr(dir.string() + " is being written by pid 4242 (rbcx serve)"));
  EXPECT_THAT(r.out, HasSubstr("another --out"));
  r = rbcx("play " + std::string(RBCX_SOURCE_DIR) + "/recordings/default.toml --preset quick --out " + dir.string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("is being written by pid 4242"));
  std::ifstream in(dir / "results.h5");
  const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(kept, "another run's results");
  EXPECT_FALSE(fs::exists(dir / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(dir / "results.h5.partial"));
  close(fd);  // released: the run goes ahead
  r = rbcx(run);
  EXPECT_EQ(r.code, 0) << r.out;
  fs::remove_all(dir);
}

// An unstable scene (the explicit membrane coupling far above its bound) stops with the
// watchdog's reason and the key to change, keeps the last good checkpoint and a picture of it,
// and leaves a complete, readable results file.
TEST(Cli, UnstableRunStopsWithTheReasonAndKeepsTheLastGoodState) {
  const fs::path dir = fs::temp_directory_path() / "rbcx_cli_unstable";
  fs::remove_all(dir);
  const Result r = rbcx("run " + scenes + "validation_G0.2.toml --set cell.mesh_level=3 --set domain.box=6 "
                        "--set flow.G=0.0002 --set flow.Re=0.1 --set run.t_end=1 --out " + dir.string());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_THAT(r.out, HasSubstr("watchdog: node speed check failed at step"));
  EXPECT_THAT(r.out, HasSubstr("node "));
  EXPECT_THAT(r.out, HasSubstr("Es dt/(mu dx) = 15 > 0.5): lower flow.Re or use flow.Re = \"auto\""));
  EXPECT_TRUE(fs::exists(dir / "results.h5"));
  EXPECT_TRUE(fs::exists(dir / "checkpoint.h5"));
  EXPECT_TRUE(fs::exists(dir / "last_good.png"));
  EXPECT_EQ(rbcx("render " + (dir / "results.h5").string() + " --view plot --size 320x240").code, 0);
  fs::remove_all(dir);
}

// `rbcx bench step --scene` times the step the scene compiles, stage by stage by name; an
// effect turned off has no stage there (sim/pipeline.hpp).
TEST(Cli, BenchStepSceneReportsEveryStageByName) {
  const std::string base = "bench step --scene " + scenes + "swinging_G1.0.toml --set cell.mesh_level=2 --seconds 0.05 --json";
  const Result all = rbcx(base);
  ASSERT_EQ(all.code, 0) << all.out;
  for (const char* k : {"\"stages\": {\"elasticity+area_constraint\": ", "\"bending\": ", "\"spread\": ",
                        "\"lattice+shear\": ", "\"interpolate\": ", "\"move\": ", "\"membrane_ms\": "})
    EXPECT_THAT(all.out, HasSubstr(k));
  const Result off = rbcx(base + " --set 'effects.disable=[\"bending\", \"area_constraint\", \"shear\"]'");
  ASSERT_EQ(off.code, 0) << off.out;
  EXPECT_THAT(off.out, HasSubstr("\"stages\": {\"elasticity\": "));
  EXPECT_THAT(off.out, HasSubstr("\"lattice\": "));
  for (const char* gone : {"bending", "area_constraint", "lattice+shear"})
    EXPECT_THAT(off.out, ::testing::Not(HasSubstr(std::string("\"") + gone + "\": "))) << gone;
}

// `rbcx bench lattice --json` is read by scripts: the fields the issues name, and the best step
// pair can never be slower than the mean over the run. Each row's roofline fraction is its own
// bandwidth over an in-place reference with the row's access pattern (19 streams of the
// lattice's stride, in the row's precision, and the force field's 3 read beside them when the
// row has one), never over a bandwidth of another pattern, and both sides count the same bytes.
TEST(Cli, BenchLatticeJsonCarriesTheNamedFields) {
  for (const char* precision : {"float", "double"}) {
    for (bool force : {true, false}) {
      const Result r = rbcx(std::string("bench lattice --sizes 16 --threads 1 --precision ") + precision +
                            " --seconds 0.05 --json" + (force ? "" : " --no-force"));
      ASSERT_EQ(r.code, 0) << r.out;
      for (const char* k : {"\"size\": 16", "\"threads\": 1", "\"mlups\": ", "\"roofline_fraction\": ",
                            "\"mlups_mean\": ", "\"roofline_fraction_mean\": ", "\"stream_triad_gbs\": ",
                            "\"roofline_reference\": \"in_place\"", "\"in_place_streams\": 19",
                            "\"stream_triad_write_allocate_gbs\": ", "\"triad_fraction\": "})
        EXPECT_THAT(r.out, HasSubstr(k));
      EXPECT_THAT(r.out, HasSubstr(std::string("\"precision\": \"") + precision + "\""));
      auto number = [&](const std::string& key) {
        const std::size_t at = r.out.find("\"" + key + "\": ");
        return at == std::string::npos ? -1.0 : std::stod(r.out.substr(at + key.size() + 4));
      };
      const double best = number("mlups"), mean = number("mlups_mean");
      EXPECT_GT(mean, 0.0);
      EXPECT_GE(best, mean);
      // The reference's pattern is the row's: its element size is the precision's, its arrays the
      // lattice's (16^3, x-rows of whole cache lines: 16 cells and nothing else).
      const double element = std::string(precision) == "float" ? 4.0 : 8.0;
      EXPECT_EQ(number("in_place_element_bytes"), element);
      EXPECT_THAT(r.out, HasSubstr(force ? "\"force_field\": true" : "\"force_field\": false"));
      EXPECT_EQ(number("in_place_read_streams"), force ? 3.0 : 0.0);
      EXPECT_EQ(number("roofline_bytes"), (2 * 19 + (force ? 3 : 0)) * element);
      EXPECT_EQ(number("roofline_bytes"), number("bytes_per_update"));
      EXPECT_EQ(number("in_place_row"), 16.0);
      EXPECT_EQ(number("in_place_rows"), 16.0 * 16);
      EXPECT_GE(number("in_place_elements"), number("in_place_row") * number("in_place_rows"));
      EXPECT_NEAR(number("roofline_fraction"), number("bandwidth_gbs") / number("in_place_gbs"),
                  1e-3 * number("roofline_fraction") + 1e-4);
      // The physical-traffic figure: the same ratio with every line of the row counted, as the
      // reference counts them.
      EXPECT_NEAR(number("row_pitch_per_cells"), number("in_place_row") / 16.0, 1e-4);
      EXPECT_NEAR(number("traffic_fraction"), number("roofline_fraction") * number("row_pitch_per_cells"),
                  1e-3 * number("traffic_fraction") + 1e-4);
      EXPECT_NEAR(number("triad_fraction"), number("bandwidth_gbs") / number("stream_triad_gbs"),
                  1e-3 * number("triad_fraction") + 1e-4);
      EXPECT_NEAR(number("stream_triad_write_allocate_gbs") / number("stream_triad_gbs"), 32.0 / 24.0, 1e-3);
    }
  }
}

// `rbcx bench step --table1`: the seed's four meshes on their matched lattices and on one fixed
// lattice, each beside the seed's own time for that mesh.
TEST(Cli, BenchStepTable1PutsTheSeedsTimesBesideOurs) {
  const Result r = rbcx("bench step --table1 --seconds 0.01 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  std::vector<std::string> rows;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);)
    if (line.find("\"table1\": true") != std::string::npos) rows.push_back(line);
  ASSERT_EQ(rows.size(), 8u) << r.out;
  const char* nodes[4] = {"162", "642", "2562", "10242"};
  const char* seed[4] = {"28.0", "32.0", "40.0", "80.0"};
  for (int k = 0; k < 8; ++k) {
    EXPECT_THAT(rows[k], HasSubstr(std::string("\"nodes\": ") + nodes[k % 4] + ","));
    EXPECT_THAT(rows[k], HasSubstr(std::string("\"seed_ms\": ") + seed[k % 4]));
    EXPECT_THAT(rows[k], HasSubstr(k < 4 ? "\"lattice_mode\": \"matched\"" : "\"lattice_mode\": \"fixed\""));
    if (k >= 4) {
      EXPECT_THAT(rows[k], HasSubstr("\"lattice\": 80,"));
    }
  }
}

TEST(Cli, BenchStepJsonNamesTheTermsAndTheMembraneShare) {
  const Result r = rbcx("bench step --levels 2 --seconds 0.02 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  // One row per set of terms, each with the fields scripts read, the older ones unchanged.
  for (const char* t : {"\"bending\": false, \"terms\": \"skalak\"", "\"bending\": true, \"terms\": \"skalak+bending\"",
                        "\"bending\": true, \"terms\": \"skalak+bending+area+volume\""})
    EXPECT_THAT(r.out, HasSubstr(t));
  for (const char* k : {"\"membrane_ms\": ", "\"bare_lattice_ms\": ", "\"non_lattice_fraction\": ", "\"membrane_share\": ",
                        "\"stages\": {"})
    EXPECT_THAT(r.out, HasSubstr(k));
  // The share is the row's own membrane time over its bare lattice step.
  const std::size_t row = r.out.find("\"terms\": \"skalak+bending\"");
  ASSERT_NE(row, std::string::npos);
  auto number = [&](const std::string& key) {
    const std::size_t at = r.out.find("\"" + key + "\": ", row);
    return at == std::string::npos ? -1.0 : std::stod(r.out.substr(at + key.size() + 4));
  };
  const double m = number("membrane_ms"), bare = number("bare_lattice_ms"), share = number("membrane_share");
  ASSERT_GT(m, 0.0);
  ASSERT_GT(bare, 0.0);
  // Each printed to 4 decimals: the ratio of the printed values carries their rounding.
  EXPECT_NEAR(share, m / bare, 5e-5 + (m / bare) * (5e-5 / m + 5e-5 / bare));
}
