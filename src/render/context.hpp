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

// Contexts made after this call rasterise on the thread that draws, with no helper threads
// (llvmpipe reads LP_NUM_THREADS once, when the process's first context is made: call this
// before it; a value the user set is kept). A live frame then takes one core, which it borrows
// from the solver (run/core_loan.hpp), and 16-22% less CPU in all: `rbcx bench render --live`
// at 1280x720 measured 8.0 against 9.5 ms of CPU per frame, for 1.2 ms more wall time.
void draw_on_one_thread();

}  // namespace rbcx::render
