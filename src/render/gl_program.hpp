#pragma once
// Compiling and linking the embedded shaders into the renderer's programs.
#include <string>
#include <vector>

namespace rbcx::render {

// The programs and the files each is built from (stage by extension: .vert, .geom, .frag).
struct ProgramSpec {
  const char* name;
  std::vector<const char*> files;
};
const std::vector<ProgramSpec>& program_specs();

// Builds a program in the current context; throws std::runtime_error with the compiler's or
// linker's log, naming the file.
unsigned build_program(const std::string& name);

}  // namespace rbcx::render
