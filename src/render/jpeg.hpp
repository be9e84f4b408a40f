#pragma once
// JPEG encoding of rendered frames (libturbojpeg), for the browser page of `rbcx serve`: a
// 1280x720 frame is about 60-120 kB at quality 80, where its PNG is ten times that.
#include <cstdint>
#include <vector>

#include "render/image.hpp"

namespace rbcx::render {

class JpegEncoder {
 public:
  explicit JpegEncoder(int quality = 80);
  ~JpegEncoder();
  JpegEncoder(const JpegEncoder&) = delete;
  JpegEncoder& operator=(const JpegEncoder&) = delete;
  // Throws std::runtime_error with libturbojpeg's reason.
  std::vector<std::uint8_t> encode(const Image& img);

 private:
  void* handle_ = nullptr;
  int quality_;
};

}  // namespace rbcx::render
