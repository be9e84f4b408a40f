#pragma once
// An offscreen OpenGL 3.3 core context, made current on the calling thread. Only this interface
// knows OSMesa: an EGL (surfaceless) implementation can replace it when Mesa drops OSMesa
// (removed in Mesa 25.1; see shared/notes/stack.md).
#include <memory>
#include <string>

namespace rbcx::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  virtual std::string description() const = 0;  // GL_VERSION and GL_RENDERER
};

// Throws std::runtime_error if no context can be made.
std::unique_ptr<GlContext> make_offscreen_context();

}  // namespace rbcx::render
