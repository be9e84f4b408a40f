#pragma once
// The GL layer: draws a view::Frame (draw lists, no simulation state) into an Image. Owns the
// offscreen context, the programs, multisampled framebuffers and a Dear ImGui context whose draw
// lists carry the 2-D overlay (text, curves) and, when asked, the UI panel.
#include <functional>
#include <memory>
#include <string>

#include "render/image.hpp"
#include "view/frame.hpp"

struct ImGuiContext;

namespace rbcx::render {

class GlContext;

struct RendererOptions {
  int msaa = 4;  // samples per pixel (1: off)
};

class Renderer {
 public:
  explicit Renderer(RendererOptions o = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the frame; `widgets` (optional) is called inside an ImGui frame to add a panel.
  // Throws std::invalid_argument for a size the GL cannot hold.
  Image render(const view::Frame& f, const std::function<void()>& widgets = {});
  // The same into `img`, whose storage is reused when the size is unchanged: a live loop that
  // keeps its images touches no fresh pages per frame (a new 3.7 MB buffer at 1280x720 cost up to
  // 15 ms of page faults).
  void render_into(const view::Frame& f, Image& img, const std::function<void()>& widgets = {});
  // One ImGui frame of `widgets` that draws nothing: live input (a press, then its release) needs
  // a frame per change to be seen, and only the last one needs pixels. The ImGui context is
  // current on this thread from construction, so the caller feeds ImGui::GetIO() beforehand.
  void ui_only(int width, int height, const std::function<void()>& widgets);
  std::string description() const;
  // Largest frame edge this context accepts, in pixels.
  int max_size() const { return max_size_; }

 private:
  struct Gl;
  void resize(int w, int h);
  void draw_scene(const view::Panel& p, int frame_h, bool clear_depth);
  void draw_overlay(const view::Frame& f, const std::function<void()>& widgets);
  RendererOptions opt_;
  std::unique_ptr<GlContext> ctx_;
  std::unique_ptr<Gl> gl_;
  ImGuiContext* imgui_ = nullptr;
  int width_ = 0, height_ = 0, max_size_ = 0;
};

}  // namespace rbcx::render
