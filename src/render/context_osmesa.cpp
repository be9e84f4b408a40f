// The OSMesa implementation of GlContext: a core-profile 3.3 context on a small RGBA buffer;
// drawing goes to framebuffer objects, so the buffer's size does not limit the frame.
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "render/context.hpp"

namespace rbcx::render {

namespace {
class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : buffer_(16 * 16 * 4) {
    const int attribs[] = {OSMESA_FORMAT,        OSMESA_RGBA, OSMESA_DEPTH_BITS,           24,
                           OSMESA_PROFILE,       OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    make_current();
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }
  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16))
      throw std::runtime_error("OSMesa: cannot make the context current");
  }
  std::string description() const override {
    const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string(v ? v : "?") + ", " + (r ? r : "?");
  }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
};
}  // namespace

std::unique_ptr<GlContext> make_offscreen_context() { return std::make_unique<OsMesaContext>(); }

void draw_on_one_thread() { setenv("LP_NUM_THREADS", "0", 0); }

}  // namespace rbcx::render
