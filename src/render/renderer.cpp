#define GL_GLEXT_PROTOTYPES
#include "render/renderer.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <filesystem>
#include <stdexcept>

#include "render/context.hpp"
#include "render/gl_program.hpp"

namespace rbcx::render {

namespace {
// The caption and plot font: DejaVu Sans (Debian's fonts-dejavu-core), rasterised at a few sizes
// so text stays crisp; ImGui's built-in font if it is missing.
const char* font_file = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const float font_sizes[] = {13, 18, 24, 32, 44};

ImU32 packed(const view::Rgba& c) {
  auto b = [](float v) { return static_cast<ImU32>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return b(c.r) | b(c.g) << 8 | b(c.b) << 16 | b(c.a) << 24;
}
}  // namespace

struct Renderer::Gl {
  GLuint mesh = 0, line = 0, ui = 0;
  GLuint vao = 0, vbo = 0, ebo = 0;
  // Drawn into: multisampled with msaa > 1 (then resolved into resolve_fbo), else read directly.
  GLuint draw_fbo = 0, draw_colour = 0, draw_depth = 0;
  GLuint resolve_fbo = 0, resolve_colour = 0;
  GLuint font_texture = 0;
  std::vector<ImFont*> fonts;
  std::vector<std::uint8_t> readback;  // bottom-up rows, kept between frames (no page faults)
};

Renderer::Renderer(RendererOptions o) : opt_(o), ctx_(make_offscreen_context()), gl_(std::make_unique<Gl>()) {
  gl_->mesh = build_program("mesh");
  gl_->line = build_program("line");
  gl_->ui = build_program("ui");
  glGenVertexArrays(1, &gl_->vao);
  glGenBuffers(1, &gl_->vbo);
  glGenBuffers(1, &gl_->ebo);
  GLint rb = 0, vp[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
  max_size_ = std::min({rb, vp[0], vp[1]});
  GLint samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &samples);
  opt_.msaa = std::clamp(opt_.msaa, 1, std::max(samples, 1));

  // Dear ImGui: no platform backend; a fixed time step and no ini file, for deterministic frames.
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  const bool have_font = std::filesystem::exists(font_file);
  for (float s : font_sizes) {
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    ImFont* f = have_font ? io.Fonts->AddFontFromFileTTF(font_file, s, &cfg) : nullptr;
    if (!f) {
      cfg.SizePixels = s;
      f = io.Fonts->AddFontDefault(&cfg);
    }
    gl_->fonts.push_back(f);
  }
  unsigned char* pixels = nullptr;
  int fw = 0, fh = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &fw, &fh);
  glGenTextures(1, &gl_->font_texture);
  glBindTexture(GL_TEXTURE_2D, gl_->font_texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, fw, fh, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(gl_->font_texture)));
  ImGui::StyleColorsLight();
}

Renderer::~Renderer() {
  ImGui::DestroyContext(imgui_);
  ctx_->make_current();
  glDeleteTextures(1, &gl_->font_texture);
  glDeleteFramebuffers(1, &gl_->draw_fbo);
  glDeleteFramebuffers(1, &gl_->resolve_fbo);
  glDeleteRenderbuffers(1, &gl_->draw_colour);
  glDeleteRenderbuffers(1, &gl_->draw_depth);
  glDeleteRenderbuffers(1, &gl_->resolve_colour);
  glDeleteBuffers(1, &gl_->vbo);
  glDeleteBuffers(1, &gl_->ebo);
  glDeleteVertexArrays(1, &gl_->vao);
  for (GLuint p : {gl_->mesh, gl_->line, gl_->ui}) glDeleteProgram(p);
}

std::string Renderer::description() const { return ctx_->description(); }

// Framebuffers for a frame size. With multisampling: multisampled colour and depth, and a plain
// one to resolve into. Without (msaa 1, the live frames): one plain framebuffer that is drawn and
// read directly, since a resolve blit of a single sample is a full-frame copy (3-7 ms in llvmpipe
// at 1280x720, more than the clear).
void Renderer::resize(int w, int h) {
  if (w == width_ && h == height_) return;
  if (w <= 0 || h <= 0 || w > max_size_ || h > max_size_)
    throw std::invalid_argument("frame size " + std::to_string(w) + "x" + std::to_string(h) +
                                " is outside what the GL supports (1 to " + std::to_string(max_size_) + " per edge)");
  glDeleteFramebuffers(1, &gl_->draw_fbo);
  glDeleteFramebuffers(1, &gl_->resolve_fbo);
  glDeleteRenderbuffers(1, &gl_->draw_colour);
  glDeleteRenderbuffers(1, &gl_->draw_depth);
  glDeleteRenderbuffers(1, &gl_->resolve_colour);
  gl_->draw_fbo = gl_->resolve_fbo = gl_->draw_colour = gl_->draw_depth = gl_->resolve_colour = 0;
  const bool multisampled = opt_.msaa > 1;
  auto storage = [&](GLenum format) {
    if (multisampled)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, opt_.msaa, format, w, h);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  };
  glGenRenderbuffers(1, &gl_->draw_colour);
  glBindRenderbuffer(GL_RENDERBUFFER, gl_->draw_colour);
  storage(GL_RGBA8);
  glGenRenderbuffers(1, &gl_->draw_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, gl_->draw_depth);
  storage(GL_DEPTH_COMPONENT24);
  glGenFramebuffers(1, &gl_->draw_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->draw_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl_->draw_colour);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, gl_->draw_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::invalid_argument("cannot make a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer");
  if (multisampled) {
    glGenRenderbuffers(1, &gl_->resolve_colour);
    glBindRenderbuffer(GL_RENDERBUFFER, gl_->resolve_colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &gl_->resolve_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolve_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl_->resolve_colour);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::invalid_argument("cannot make a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer");
  }
  width_ = w;
  height_ = h;
}

namespace {
// Whether `eye` lies outside the sphere about the mesh's centroid that holds every vertex.
bool outside(const view::Mesh3& m, const Eigen::Vector3f& eye) {
  if (m.position.empty()) return true;
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& p : m.position) c += p;
  c /= static_cast<float>(m.position.size());
  float r2 = 0;
  for (const Eigen::Vector3f& p : m.position) r2 = std::max(r2, (p - c).squaredNorm());
  return (eye - c).squaredNorm() > r2;
}
}  // namespace

void Renderer::draw_scene(const view::Panel& p, int frame_h, bool clear_depth) {
  const int x = static_cast<int>(p.min.x()), w = static_cast<int>(p.max.x()) - x;
  const int y = frame_h - static_cast<int>(p.max.y()), h = static_cast<int>(p.max.y()) - static_cast<int>(p.min.y());
  glViewport(x, y, w, h);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, w, h);
  if (clear_depth) glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const view::Camera& cam = p.scene.camera;
  glBindVertexArray(gl_->vao);
  glBindBuffer(GL_ARRAY_BUFFER, gl_->vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gl_->ebo);

  // Meshes: interleaved position, normal, colour (10 floats per vertex).
  glUseProgram(gl_->mesh);
  glUniformMatrix4fv(glGetUniformLocation(gl_->mesh, "view"), 1, GL_FALSE, cam.view.data());
  glUniformMatrix4fv(glGetUniformLocation(gl_->mesh, "projection"), 1, GL_FALSE, cam.projection.data());
  const GLint flat = glGetUniformLocation(gl_->mesh, "flat_colour");
  std::vector<float> v;
  for (const view::Mesh3& m : p.scene.meshes) {
    v.clear();
    for (std::size_t i = 0; i < m.position.size(); ++i) {
      const view::Rgba& c = m.colour[i];
      v.insert(v.end(), {m.position[i].x(), m.position[i].y(), m.position[i].z(), m.normal[i].x(), m.normal[i].y(),
                         m.normal[i].z(), c.r, c.g, c.b, c.a});
    }
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.index.size() * sizeof(unsigned)), m.index.data(),
                 GL_STREAM_DRAW);
    const GLsizei stride = 10 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
    // The filled pass is pushed back a little so the wireframe pass lies on top of it. An opaque
    // mesh is drawn without blending: the same pixels (alpha 1 keeps none of what is behind)
    // without reading the colour buffer back, 8% of a live frame's rasterisation in llvmpipe.
    glUniform4f(flat, 0, 0, 0, 0);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    const bool opaque = std::all_of(m.colour.begin(), m.colour.end(), [](const view::Rgba& c) { return c.a >= 1.0f; });
    if (opaque) glDisable(GL_BLEND);
    // A closed surface seen from outside its bounding sphere: its back faces are not filled
    // (llvmpipe shades every face it is given: 15% less CPU in a live frame). The membrane looks
    // the same; only lines that meet its surface may differ by a pixel (their depth test against
    // the polygon-offset fill, whose slope term differs between a front and a back face).
    const bool cull = m.closed && outside(m, cam.eye);
    if (cull) glEnable(GL_CULL_FACE);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.index.size()), GL_UNSIGNED_INT, nullptr);
    if (cull) glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (m.see_through) {
      // Where the membrane hides it, the marker still shows as a faint ghost.
      glDepthFunc(GL_GREATER);
      glUniform4f(flat, m.colour.front().r, m.colour.front().g, m.colour.front().b, 0.35f);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.index.size()), GL_UNSIGNED_INT, nullptr);
      glDepthFunc(GL_LEQUAL);
    }
    if (m.wireframe) {
      glUniform4f(flat, m.wire_colour.r, m.wire_colour.g, m.wire_colour.b, m.wire_colour.a);
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.index.size()), GL_UNSIGNED_INT, nullptr);
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
  }
  glDisableVertexAttribArray(1);
  glDisableVertexAttribArray(2);

  // Lines, widened by the geometry shader.
  glUseProgram(gl_->line);
  glUniformMatrix4fv(glGetUniformLocation(gl_->line, "view"), 1, GL_FALSE, cam.view.data());
  glUniformMatrix4fv(glGetUniformLocation(gl_->line, "projection"), 1, GL_FALSE, cam.projection.data());
  glUniform2f(glGetUniformLocation(gl_->line, "viewport"), static_cast<float>(w), static_cast<float>(h));
  for (const view::Lines3& l : p.scene.lines) {
    if (l.point.empty()) continue;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(l.point.size() * sizeof(Eigen::Vector3f)), l.point.data(),
                 GL_STREAM_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    glUniform4f(glGetUniformLocation(gl_->line, "colour"), l.colour.r, l.colour.g, l.colour.b, l.colour.a);
    glUniform1f(glGetUniformLocation(gl_->line, "width_px"), l.width_px);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(l.point.size()));
  }
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
}

// The 2-D overlay of every panel (and the optional widgets) through ImGui's draw lists.
void Renderer::draw_overlay(const view::Frame& f, const std::function<void()>& widgets) {
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(f.width), static_cast<float>(f.height));
  io.DeltaTime = 1.0f / 30.0f;
  ImGui::NewFrame();
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  auto font_for = [&](float size) {
    for (ImFont* font : gl_->fonts)
      if (font->FontSize >= size - 0.5f) return font;
    return gl_->fonts.back();
  };
  for (const view::Panel& p : f.panels) {
    dl->PushClipRect(ImVec2(p.min.x(), p.min.y()), ImVec2(p.max.x(), p.max.y()), false);
    const view::Layer2& l = p.overlay;
    for (const view::Rect2& r : l.rects) {
      if (r.filled)
        dl->AddRectFilled(ImVec2(r.min.x(), r.min.y()), ImVec2(r.max.x(), r.max.y()), packed(r.colour));
      else
        dl->AddRect(ImVec2(r.min.x(), r.min.y()), ImVec2(r.max.x(), r.max.y()), packed(r.colour), 0.0f, 0, 1.2f);
    }
    std::vector<ImVec2> pts;
    for (const view::Polyline2& pl : l.lines) {
      pts.clear();
      for (const Eigen::Vector2f& q : pl.point) pts.emplace_back(q.x(), q.y());
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), packed(pl.colour), pl.closed ? ImDrawFlags_Closed : 0,
                      pl.width_px);
    }
    for (const view::Disc2& d : l.discs) dl->AddCircleFilled(ImVec2(d.centre.x(), d.centre.y()), d.radius_px, packed(d.colour), 24);
    for (const view::Text2& t : l.texts) {
      ImFont* font = font_for(t.size_px);
      const ImVec2 size = font->CalcTextSizeA(t.size_px, FLT_MAX, 0.0f, t.text.c_str());
      float x = t.at.x();
      if (t.align == view::Align::centre) x -= 0.5f * size.x;
      if (t.align == view::Align::right) x -= size.x;
      dl->AddText(font, t.size_px, ImVec2(x, t.at.y()), packed(t.colour), t.text.c_str());
    }
    dl->PopClipRect();
  }
  if (widgets) widgets();
  ImGui::Render();
  const ImDrawData* dd = ImGui::GetDrawData();

  glViewport(0, 0, f.width, f.height);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_SCISSOR_TEST);
  glUseProgram(gl_->ui);
  // Pixels (y down) to clip space.
  const float W = static_cast<float>(f.width), H = static_cast<float>(f.height);
  const float ortho[16] = {2 / W, 0, 0, 0, 0, -2 / H, 0, 0, 0, 0, -1, 0, -1, 1, 0, 1};
  glUniformMatrix4fv(glGetUniformLocation(gl_->ui, "projection"), 1, GL_FALSE, ortho);
  glUniform1i(glGetUniformLocation(gl_->ui, "atlas"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(gl_->vao);
  glBindBuffer(GL_ARRAY_BUFFER, gl_->vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gl_->ebo);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
  for (int n = 0; n < dd->CmdListsCount; ++n) {
    const ImDrawList* cl = dd->CmdLists[n];
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(cl->VtxBuffer.Size * sizeof(ImDrawVert)), cl->VtxBuffer.Data,
                 GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(cl->IdxBuffer.Size * sizeof(ImDrawIdx)),
                 cl->IdxBuffer.Data, GL_STREAM_DRAW);
    for (const ImDrawCmd& c : cl->CmdBuffer) {
      if (c.UserCallback) continue;  // none are used
      const ImVec4 r = c.ClipRect;
      if (r.z <= r.x || r.w <= r.y) continue;
      glScissor(static_cast<int>(r.x), static_cast<int>(H - r.w), static_cast<int>(r.z - r.x), static_cast<int>(r.w - r.y));
      glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(c.GetTexID())));
      glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(c.ElemCount),
                               sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                               reinterpret_cast<void*>(c.IdxOffset * sizeof(ImDrawIdx)), static_cast<GLint>(c.VtxOffset));
    }
  }
  glDisableVertexAttribArray(1);
  glDisableVertexAttribArray(2);
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::ui_only(int width, int height, const std::function<void()>& widgets) {
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 30.0f;
  ImGui::NewFrame();
  if (widgets) widgets();
  ImGui::EndFrame();
}

Image Renderer::render(const view::Frame& f, const std::function<void()>& widgets) {
  Image img;
  render_into(f, img, widgets);
  return img;
}

void Renderer::render_into(const view::Frame& f, Image& img, const std::function<void()>& widgets) {
  ctx_->make_current();
  resize(f.width, f.height);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->draw_fbo);
  glViewport(0, 0, f.width, f.height);
  glClearColor(f.background.r, f.background.g, f.background.b, f.background.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // The frame's clear leaves depth at the far plane everywhere, so a scene panel clears its depth
  // again only where it overlaps one drawn before it (no layout does today: montages are grids).
  // A scissored clear is a full quad in llvmpipe: 1.8 ms of CPU in a 1280x720 live frame of 12.
  for (std::size_t k = 0; k < f.panels.size(); ++k) {
    const view::Panel& p = f.panels[k];
    if (!p.has_scene) continue;
    bool overlaps = false;
    for (std::size_t j = 0; j < k; ++j) {
      const view::Panel& q = f.panels[j];
      overlaps = overlaps || (q.has_scene && p.min.x() < q.max.x() && q.min.x() < p.max.x() && p.min.y() < q.max.y() &&
                              q.min.y() < p.max.y());
    }
    draw_scene(p, f.height, overlaps);
  }
  draw_overlay(f, widgets);
  // Resolve the samples (when there are several), read back, and flip to top-down rows (the one flip).
  if (opt_.msaa > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->draw_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->resolve_fbo);
    glBlitFramebuffer(0, 0, f.width, f.height, 0, 0, f.width, f.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->resolve_fbo);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->draw_fbo);
  }
  img.width = f.width;
  img.height = f.height;
  const std::size_t bytes = 4 * static_cast<std::size_t>(f.width) * f.height;
  img.rgba.resize(bytes);
  gl_->readback.resize(bytes);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, f.width, f.height, GL_RGBA, GL_UNSIGNED_BYTE, gl_->readback.data());
  const std::size_t row = 4 * static_cast<std::size_t>(f.width);
  for (int y = 0; y < f.height; ++y)
    std::copy_n(gl_->readback.data() + row * (f.height - 1 - y), row, img.rgba.data() + row * y);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace rbcx::render
