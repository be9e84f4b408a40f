#pragma once
// PNG output through stb_image_write. A file appears whole or not at all (written as
// NAME.partial, then renamed), and an AsyncPngWriter encodes on its own thread so a run or a
// frame loop never waits for compression.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "render/image.hpp"

namespace rbcx::render {

// Compression settings. png_small is stb's default (adaptive row filters, zlib level 8: about
// 70 ms per 1280x720 frame here); png_fast skips the filter search and compresses lightly (about
// 35 ms, files a few percent larger: stb's deflate gains nothing below level 5). Measured by
// `rbcx bench render`.
inline constexpr int png_fast = 1;
inline constexpr int png_small = 8;

// Throws std::runtime_error naming the file.
void write_png(const std::string& path, const Image& img, int level = png_fast);

class AsyncPngWriter {
 public:
  explicit AsyncPngWriter(int level = png_fast, std::size_t max_queued = 8);
  ~AsyncPngWriter();  // waits for the queue
  AsyncPngWriter(const AsyncPngWriter&) = delete;
  AsyncPngWriter& operator=(const AsyncPngWriter&) = delete;
  // Queues a frame; blocks only when `max_queued` frames are waiting (so memory stays bounded).
  void write(std::string path, Image img);
  // Waits until every queued frame is written; rethrows the first write error.
  void flush();

 private:
  void loop();
  int level_;
  std::size_t max_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::pair<std::string, Image>> queue_;
  bool busy_ = false, stop_ = false;
  std::string error_;
  std::thread worker_;
};

}  // namespace rbcx::render
