// Checkpoints: a run stopped part-way (--until, as Ctrl-C would) and resumed gives the same
// time series and snapshots as an uninterrupted run, bit for bit (same thread count).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "same_results.hpp"
#include "shell.hpp"

#include <filesystem>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "io/checkpoint.hpp"
#include "io/results_reader.hpp"

using ::testing::HasSubstr;
using namespace cli_test;
namespace fs = std::filesystem;

namespace {
const std::string scene = std::string(RBCX_SOURCE_DIR) +
                          "/assets/scenes/capsule_skalak_G0.01.toml --set cell.mesh_level=2 --set domain.resolution=4 "
                          "--set domain.box=6 --set run.t_end=0.3 --set run.snapshot_every=0.1";

}  // namespace

TEST(Resume, StoppedAndResumedRunEqualsAnUninterruptedOne) {
  const fs::path dir = fs::temp_directory_path() / ("rbcx_resume_" + std::to_string(getpid()));
  fs::remove_all(dir);
  Result r = cli_test::rbcx("run " + scene + " --out " + (dir / "whole").string());
  ASSERT_EQ(r.code, 0) << r.out;
  // Stopped between two outputs (t* = 0.13) and at one (t* = 0.2), then resumed to the end.
  for (const char* until : {"0.13", "0.2"}) {
    const fs::path part = dir / (std::string("part_") + until);
    r = cli_test::rbcx("run " + scene + " --out " + part.string() + " --until " + until);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("continue with rbcx run --resume"));
    ASSERT_TRUE(fs::exists(part / "checkpoint.h5"));
    r = cli_test::rbcx("run --resume " + part.string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("resuming at t*"));
    EXPECT_THAT(r.out, HasSubstr("done: t* = 0.3"));
    expect_same_results((dir / "whole" / "results.h5").string(), (part / "results.h5").string());
    EXPECT_FALSE(fs::exists(part / "results.h5.partial"));
  }
  fs::remove_all(dir);
}

TEST(Resume, MissingOrForeignCheckpointIsAClearError) {
  const fs::path dir = fs::temp_directory_path() / ("rbcx_resume_bad_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  Result r = cli_test::rbcx("run --resume " + dir.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("no checkpoint here"));
  r = cli_test::rbcx("run --resume " + dir.string() + " --out elsewhere");
  EXPECT_EQ(r.code, 1);  // the checkpoint is checked first
  fs::remove_all(dir);
}

// Checkpoints from before issue 19's lattice layout (ghost cells at both ends of every row;
// tests/data/legacy_checkpoint, written by rbcx 944ced2 with the AVX2 kernel on one thread:
// capsule_skalak_G0.01 at mesh level 2, resolution 2, box 5, to t* = 0.3, stopped with --until).
// In double at step 32, where the values streamed across x still sat in the ghosts; in single at
// step 25, after an even step. Resumed, each gives what an uninterrupted run of today's layout
// gives, bit for bit: the conversion loses nothing, and the kernel does the same arithmetic.
// Bit for bit only from the build that wrote them (Release, GCC's -O3): a sanitizer build
// (RelWithDebInfo, -O2) rounds the membrane's sums differently from its first sample on, so
// there the series agree to 1e-9 of their scale in double (which the conversion with the ghosts
// ignored fails by far) and 1e-6 in single, whose populations round at 6e-8.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool same_build = false;
#else
constexpr bool same_build = true;
#endif

template <class V>
void expect_same(const V& a, const V& b, double tolerance, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  if (tolerance == 0.0) {
    EXPECT_EQ(a, b) << what;
    return;
  }
  double scale = 0.0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], tolerance * scale) << what << " [" << k << "]";
}

TEST(Resume, ACheckpointOfTheOldLatticeLayoutContinuesTheSameRun) {
  const fs::path dir = fs::temp_directory_path() / ("rbcx_resume_legacy_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string env = "env OMP_NUM_THREADS=1 RBCX_ISA=avx2 ";
  for (const char* precision : {"double", "single"}) {
    const double same_build_tolerance = same_build ? 0.0 : (std::string(precision) == "double" ? 1e-9 : 1e-6);
    const fs::path part = dir / precision;
    fs::create_directories(dir);
    fs::copy(fs::path(RBCX_SOURCE_DIR) / "tests/data/legacy_checkpoint" / precision, part,
             fs::copy_options::recursive);
    const rbcx::io::Checkpoint old = rbcx::io::read_checkpoint((part / "checkpoint.h5").string());
    EXPECT_EQ(old.population_layout, 1);
    const fs::path scene_file = dir / (std::string(precision) + ".toml");
    std::ofstream(scene_file) << old.scene_toml;
    Result r = cli_test::shell(env + RBCX_BINARY + " run " + scene_file.string() + " --out " +
                               (dir / (std::string("whole_") + precision)).string());
    ASSERT_EQ(r.code, 0) << r.out;
    r = cli_test::shell(env + RBCX_BINARY + " run --resume " + part.string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("resuming at t*"));
    const std::string whole = (dir / (std::string("whole_") + precision) / "results.h5").string();
    const std::string resumed = (part / "results.h5").string();
    const rbcx::io::ResultsReader a(whole), b(resumed);
    for (const char* s : {"t_star", "D_xy", "theta_deg", "marker_angle_deg", "volume_rel", "area_rel", "energy_elastic",
                          "min_angle_deg"})
      expect_same(a.series(s), b.series(s), same_build_tolerance, std::string(s) + ", " + precision);
    // The mass: from the resume on bit for bit; before it, as the old build summed it (it added
    // the ghosts' float difference, rounded in float: a few 1e-12 of the mass; under the
    // sanitizers in single, a few 1e-11).
    const std::vector<double> ma = a.series("lattice_mass"), mb = b.series("lattice_mass");
    ASSERT_EQ(ma.size(), mb.size());
    for (std::size_t k = 0; k < ma.size(); ++k) {
      if (static_cast<long>(k) >= old.samples && same_build_tolerance == 0.0)
        EXPECT_EQ(ma[k], mb[k]) << "sample " << k << ", " << precision;
      else EXPECT_NEAR(ma[k], mb[k], (same_build_tolerance > 1e-9 ? 1e-9 : 1e-11) * ma[k]) << "sample " << k << ", " << precision;
    }
    ASSERT_EQ(a.snapshot_times(), b.snapshot_times());
    for (std::size_t k = 0; k < a.snapshot_times().size(); ++k) {
      expect_same(a.positions(k), b.positions(k), same_build_tolerance, "snapshot " + std::to_string(k) + ", " + precision);
      expect_same(a.slice(k), b.slice(k), same_build_tolerance, "slice " + std::to_string(k) + ", " + precision);
    }
    EXPECT_EQ(a.text_attribute("regime"), b.text_attribute("regime"));
    // The checkpoint it leaves is in today's layout.
    EXPECT_EQ(rbcx::io::read_checkpoint((part / "checkpoint.h5").string()).population_layout, 2);
  }
  fs::remove_all(dir);
}
