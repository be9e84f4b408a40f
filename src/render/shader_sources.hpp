#pragma once
// The GLSL files of shaders/, embedded at build time (cmake/EmbedShaders.cmake).
#include <string>
#include <vector>

namespace rbcx::render {

struct ShaderFile {
  const char* name;  // e.g. "mesh.vert"
  const char* text;
};
const std::vector<ShaderFile>& shader_files();
// The text of one file; throws std::out_of_range naming it if there is none.
const char* shader_source(const std::string& name);

}  // namespace rbcx::render
