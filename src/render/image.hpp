#pragma once
// An RGBA8 image, rows top-down (the order PNG files and ffmpeg want).
#include <cstdint>
#include <vector>

namespace rbcx::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  const std::uint8_t* pixel(int x, int y) const { return &rgba[4 * (static_cast<std::size_t>(y) * width + x)]; }
};

}  // namespace rbcx::render
