#pragma once
// What the two kinds of `rbcx serve` share (a live session: cmd_serve.cpp; a results file:
// serve_results.cpp): the arguments, the server with its printed URL, the JPEG encoder thread,
// and browser input turned into ImGui frames and camera moves.
#include <array>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "render/image.hpp"
#include "run/core_loan.hpp"
#include "render/renderer.hpp"
#include "serve/server.hpp"
#include "serve/status.hpp"
#include "view/camera.hpp"

namespace rbcx::serve {
extern const char* const page_html;  // assets/serve.html, embedded by cmake/EmbedPage.cmake
}

namespace rbcx::app {

struct ServeArgs {
  std::string path, host = "127.0.0.1", out;
  int port = 8080, threads = 0, width = 1280, height = 720;
  int fps = 30;  // live frames per second at most (rbcx serve --fps)
  std::vector<std::string> overrides;
};

// What `rbcx serve` runs when given no scene: the seed's validation case at level 3, so that it
// moves at a live pace. Returns the scene's path and appends its overrides.
std::string default_live_scene(std::vector<std::string>& overrides);

// `rbcx serve results.h5`: the viewer of a saved run (serve_results.cpp).
int serve_results(const ServeArgs& a);

// Ctrl-C and SIGTERM set serve_stop(); the loops end at their next turn.
std::atomic<int>& serve_stop();
void catch_stop_signals();

// Starts the server (a new token), warns when --host exposes it, and prints the URL.
std::unique_ptr<serve::Server> open_server(const ServeArgs& a, std::function<std::string()> status,
                                           const std::string& what, const std::string& out);

// Encodes the newest rendered image on its own thread; an image not yet taken is replaced.
// submit() copies into a slot whose storage is kept (as the encoder's own image is), so a frame
// costs a copy into warm pages and no allocation.
class Encoder {
 public:
  // Each frame is encoded on a core borrowed from the solver (`loan`, optional).
  explicit Encoder(serve::Server& s, run::CoreLoan* loan = nullptr);
  ~Encoder();
  void submit(const render::Image& img);
  long encoded() const { return encoded_; }
  long last_bytes() const { return last_bytes_; }

 private:
  void loop();
  serve::Server& server_;
  run::CoreLoan* loan_;
  std::mutex m_;
  std::condition_variable cv_;
  render::Image slot_;
  bool full_ = false, stop_ = false;
  std::atomic<long> encoded_{0}, last_bytes_{0};
  std::thread thread_;
};

// Browser input: a left drag that starts left of `panel_left` orbits the camera and the wheel
// there zooms; everything else goes into ImGui, with an ImGui frame (no pixels) after each press
// or release so that none is lost.
struct Pointer {
  bool orbiting = false;
  float x = 0, y = 0;
};
void take_input(const std::vector<serve::InputEvent>& events, float panel_left, view::Orbit& orbit, Pointer& p,
                render::Renderer& r, int width, int height, const std::function<void()>& widgets);

// The viewer's part of /status, the same for a live session and a saved run: view, colour map,
// camera, frame size, the panel's widget map, and what was rendered, encoded and how long it took.
void view_status(serve::LiveStatus& s, const std::string& view, const std::string& colour, const view::Orbit& orbit,
                 const ServeArgs& a, const std::array<float, 4>& window, const std::vector<std::pair<std::string, std::array<float, 4>>>& widgets, long rendered,
                 const Encoder& encoder, double render_ms);

// Writes `text` to `path` whole: a temporary file renamed over it.
void write_whole(const std::string& path, const std::string& text);

}  // namespace rbcx::app
