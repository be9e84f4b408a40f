#pragma once
// A scene small enough for threaded tests: a level-2 sphere at R = 3 lattice spacings in a box of
// 5 R (15^3 cells), written to a temporary file.
#include <filesystem>
#include <fstream>
#include <string>

namespace rbcx::fixtures {

inline std::string write_tiny_scene(const std::filesystem::path& dir, double G = 0.001) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / "tiny.toml";
  std::ofstream(p) << "[cell]\nshape = \"sphere\"\nlaw = \"skalak\"\nC = 1\nmesh_level = 2\n"
                   << "[flow]\nG = " << G << "\nRe = \"auto\"\n"
                   << "[domain]\nbox = 5\nresolution = 3\n"
                   << "[run]\nt_end = 0.5\noutput_every = 0.1\nsnapshot_every = 0.25\n";
  return p.string();
}

}  // namespace rbcx::fixtures
