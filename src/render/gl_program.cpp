#define GL_GLEXT_PROTOTYPES
#include "render/gl_program.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>

#include "render/shader_sources.hpp"

namespace rbcx::render {

const std::vector<ProgramSpec>& program_specs() {
  static const std::vector<ProgramSpec> specs = {
      {"mesh", {"mesh.vert", "mesh.frag"}},
      {"line", {"line.vert", "line.geom", "line.frag"}},
      {"ui", {"ui.vert", "ui.frag"}},
  };
  return specs;
}

const char* shader_source(const std::string& name) {
  for (const ShaderFile& f : shader_files())
    if (name == f.name) return f.text;
  throw std::out_of_range("no embedded shader '" + name + "' (is it in shaders/?)");
}

namespace {
GLenum stage_of(const std::string& file) {
  const std::string ext = file.substr(file.rfind('.') + 1);
  if (ext == "vert") return GL_VERTEX_SHADER;
  if (ext == "geom") return GL_GEOMETRY_SHADER;
  return GL_FRAGMENT_SHADER;
}
}  // namespace

unsigned build_program(const std::string& name) {
  const ProgramSpec* spec = nullptr;
  for (const ProgramSpec& s : program_specs())
    if (name == s.name) spec = &s;
  if (!spec) throw std::runtime_error("no shader program '" + name + "'");
  const GLuint program = glCreateProgram();
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  for (const char* file : spec->files) {
    const GLuint s = glCreateShader(stage_of(file));
    shaders.push_back(s);
    const char* text = shader_source(file);
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[4096] = {0};
      glGetShaderInfoLog(s, sizeof log, nullptr, log);
      cleanup();
      glDeleteProgram(program);
      throw std::runtime_error(std::string("shaders/") + file + " does not compile:\n" + log);
    }
    glAttachShader(program, s);
  }
  glLinkProgram(program);
  cleanup();
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error("shader program '" + name + "' does not link:\n" + log);
  }
  return program;
}

}  // namespace rbcx::render
