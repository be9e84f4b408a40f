#include "render/jpeg.hpp"

#include <turbojpeg.h>

#include <stdexcept>
#include <string>

namespace rbcx::render {

JpegEncoder::JpegEncoder(int quality) : handle_(tjInitCompress()), quality_(quality) {
  if (!handle_) throw std::runtime_error(std::string("libturbojpeg: ") + tjGetErrorStr());
}

JpegEncoder::~JpegEncoder() { tjDestroy(static_cast<tjhandle>(handle_)); }

std::vector<std::uint8_t> JpegEncoder::encode(const Image& img) {
  if (img.width <= 0 || img.height <= 0 || img.rgba.size() != 4u * img.width * img.height)
    throw std::runtime_error("jpeg: an empty or inconsistent image");
  unsigned char* out = nullptr;
  unsigned long size = 0;
  // Rows are top-down already (image.hpp); 4:2:0 chroma, as browsers decode fastest.
  if (tjCompress2(static_cast<tjhandle>(handle_), img.rgba.data(), img.width, 4 * img.width, img.height, TJPF_RGBA, &out,
                  &size, TJSAMP_420, quality_, TJFLAG_FASTDCT) != 0) {
    const std::string why = tjGetErrorStr2(static_cast<tjhandle>(handle_));
    tjFree(out);
    throw std::runtime_error("jpeg: " + why);
  }
  std::vector<std::uint8_t> v(out, out + size);
  tjFree(out);
  return v;
}

}  // namespace rbcx::render
