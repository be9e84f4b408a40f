#include "ui/kept_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rbcx::ui {

bool KeptPanel::due(bool changed, int width, int height, clock::time_point now) const {
  return changed || !kept_ || pixels_.width != width || pixels_.height != height || now - at_ >= interval_;
}

void KeptPanel::keep(const render::Image& frame, const std::array<float, 4>& window, clock::time_point now) {
  // Two pixels beyond the window for its border's anti-aliasing; the 3-D view ends 8 px before it.
  x0_ = std::clamp(static_cast<int>(std::floor(window[0])) - 2, 0, frame.width);
  y0_ = std::clamp(static_cast<int>(std::floor(window[1])) - 2, 0, frame.height);
  x1_ = std::clamp(static_cast<int>(std::ceil(window[2])) + 2, x0_, frame.width);
  y1_ = std::clamp(static_cast<int>(std::ceil(window[3])) + 2, y0_, frame.height);
  pixels_.width = frame.width;
  pixels_.height = frame.height;
  pixels_.rgba.resize(frame.rgba.size());
  const std::size_t row = 4 * static_cast<std::size_t>(frame.width), bytes = 4 * static_cast<std::size_t>(x1_ - x0_);
  for (int y = y0_; y < y1_; ++y)
    std::memcpy(pixels_.rgba.data() + row * y + 4 * x0_, frame.rgba.data() + row * y + 4 * x0_, bytes);
  kept_ = true;
  at_ = now;
}

void KeptPanel::paste(render::Image& frame) const {
  if (!kept_ || frame.width != pixels_.width || frame.height != pixels_.height) return;
  const std::size_t row = 4 * static_cast<std::size_t>(frame.width), bytes = 4 * static_cast<std::size_t>(x1_ - x0_);
  for (int y = y0_; y < y1_; ++y)
    std::memcpy(frame.rgba.data() + row * y + 4 * x0_, pixels_.rgba.data() + row * y + 4 * x0_, bytes);
}

}  // namespace rbcx::ui
