#include "app/serve_shared.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "render/jpeg.hpp"
#include "serve/imgui_input.hpp"

namespace rbcx::app {

std::string default_live_scene(std::vector<std::string>& overrides) {
  overrides.push_back("cell.mesh_level=3");
  return (std::filesystem::path(RBCX_SOURCE_DIR) / "assets" / "scenes" / "validation_G0.2.toml").string();
}

namespace {
std::atomic<int> stop_signal{0};
extern "C" void on_stop_signal(int sig) { stop_signal = sig; }
}  // namespace

std::atomic<int>& serve_stop() { return stop_signal; }

void catch_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

std::unique_ptr<serve::Server> open_server(const ServeArgs& a, std::function<std::string()> status,
                                           const std::string& what, const std::string& out) {
  serve::ServerOptions o;
  o.host = a.host;
  o.port = a.port;
  o.token = serve::new_token();
  o.page = serve::page_html;
  o.frame_width = a.width;
  o.frame_height = a.height;
  auto server = std::make_unique<serve::Server>(o, std::move(status));
  if (a.host != "127.0.0.1" && a.host != "localhost" && a.host != "::1")
    std::fprintf(stderr,
                 "warning: --host %s exposes this session to the network: anyone who can reach port %d and has the "
                 "token can drive it, see the cell and write files under %s\n",
                 a.host.c_str(), server->port(), out.c_str());
  std::printf("rbcx serve: %s\nopen http://%s:%d/?token=%s\n", what.c_str(), a.host == "0.0.0.0" ? "127.0.0.1" : a.host.c_str(),
              server->port(), o.token.c_str());
  std::fflush(stdout);
  return server;
}

Encoder::Encoder(serve::Server& s, run::CoreLoan* loan) : server_(s), loan_(loan), thread_([this] { loop(); }) {}

Encoder::~Encoder() {
  {
    std::lock_guard<std::mutex> g(m_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void Encoder::submit(const render::Image& img) {
  {
    std::lock_guard<std::mutex> g(m_);
    slot_.width = img.width, slot_.height = img.height;
    slot_.rgba.assign(img.rgba.begin(), img.rgba.end());
    full_ = true;
  }
  cv_.notify_all();
}

void Encoder::loop() {
  render::JpegEncoder jpeg(80);
  render::Image img;  // swapped with the slot: both keep their storage
  for (;;) {
    {
      std::unique_lock<std::mutex> l(m_);
      cv_.wait(l, [&] { return stop_ || full_; });
      if (stop_) return;
      std::swap(img, slot_);
      full_ = false;
    }
    std::optional<run::CoreLoan::Borrow> core;
    if (loan_) core.emplace(*loan_);
    auto bytes = std::make_shared<const std::vector<std::uint8_t>>(jpeg.encode(img));
    last_bytes_ = static_cast<long>(bytes->size());
    ++encoded_;
    server_.publish(std::move(bytes));
  }
}

void take_input(const std::vector<serve::InputEvent>& events, float panel_left, view::Orbit& orbit, Pointer& p,
                render::Renderer& r, int width, int height, const std::function<void()>& widgets) {
  using K = serve::InputEvent::Kind;
  for (const serve::InputEvent& e : events) {
    const bool outside = e.x < panel_left;
    if (e.kind == K::down && e.button == 0 && outside) {
      p.orbiting = true, p.x = e.x, p.y = e.y;
      continue;
    }
    if (p.orbiting && (e.kind == K::move || e.kind == K::up)) {
      orbit.azimuth_deg = std::remainder(orbit.azimuth_deg - 0.4f * (e.x - p.x), 360.0f);
      orbit.elevation_deg = std::clamp(orbit.elevation_deg + 0.4f * (e.y - p.y), -89.0f, 89.0f);
      p.x = e.x, p.y = e.y;
      if (e.kind == K::up) p.orbiting = false;
      continue;
    }
    if (e.kind == K::wheel && outside) {
      orbit.distance = std::clamp(orbit.distance * std::pow(1.1f, e.wheel), 2.0f, 40.0f);
      continue;
    }
    // A press or release lands where the pointer is: ImGui first sees it move there (a slider
    // being dragged takes that value), then sees the button change.
    if (e.kind == K::down || e.kind == K::up) {
      serve::InputEvent to = e;
      to.kind = K::move;
      serve::feed(to);
      r.ui_only(width, height, widgets);
    }
    serve::feed(e);
    if (serve::needs_own_frame(e)) r.ui_only(width, height, widgets);
  }
}

void view_status(serve::LiveStatus& s, const std::string& view, const std::string& colour, const view::Orbit& orbit,
                 const ServeArgs& a, const std::array<float, 4>& window, const std::vector<std::pair<std::string, std::array<float, 4>>>& widgets, long rendered,
                 const Encoder& encoder, double render_ms) {
  s.view = view, s.colour = colour;
  s.azimuth_deg = orbit.azimuth_deg, s.elevation_deg = orbit.elevation_deg, s.distance = orbit.distance;
  s.width = a.width, s.height = a.height;
  s.panel = window, s.widgets = widgets;
  s.frames_rendered = rendered, s.frames_encoded = encoder.encoded();
  s.last_frame_bytes = encoder.last_bytes(), s.render_ms = render_ms;
}

void write_whole(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace rbcx::app
