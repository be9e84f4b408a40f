#include "render/png.hpp"

#include <cstdio>
#include <stdexcept>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBIW_WINDOWS_UTF8
#include <stb/stb_image_write.h>

namespace rbcx::render {

namespace {
void append(void* ctx, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(ctx);
  out->insert(out->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
}
}  // namespace

void write_png(const std::string& path, const Image& img, int level) {
  // Encode to memory with this call's settings (stb keeps them in globals: set them per call
  // under a lock, as several writers may run).
  static std::mutex level_lock;
  std::vector<unsigned char> bytes;
  {
    std::lock_guard<std::mutex> g(level_lock);
    stbi_write_png_compression_level = level;
    stbi_write_force_png_filter = level <= png_fast ? 0 : -1;  // no filter search when fast
    if (!stbi_write_png_to_func(append, &bytes, img.width, img.height, 4, img.rgba.data(), 4 * img.width))
      throw std::runtime_error(path + ": PNG encoding failed");
  }
  const std::string tmp = path + ".partial";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write (does the folder exist and is it writable?)");
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": write failed (disk full?)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename the finished file into place");
  }
}

AsyncPngWriter::AsyncPngWriter(int level, std::size_t max_queued)
    : level_(level), max_(std::max<std::size_t>(max_queued, 1)), worker_([this] { loop(); }) {}

AsyncPngWriter::~AsyncPngWriter() {
  {
    std::unique_lock<std::mutex> l(m_);
    cv_.wait(l, [this] { return queue_.empty() && !busy_; });
    stop_ = true;
  }
  cv_.notify_all();
  worker_.join();
}

void AsyncPngWriter::write(std::string path, Image img) {
  std::unique_lock<std::mutex> l(m_);
  cv_.wait(l, [this] { return queue_.size() < max_; });
  queue_.emplace_back(std::move(path), std::move(img));
  cv_.notify_all();
}

void AsyncPngWriter::flush() {
  std::unique_lock<std::mutex> l(m_);
  cv_.wait(l, [this] { return queue_.empty() && !busy_; });
  if (!error_.empty()) {
    const std::string e = error_;
    error_.clear();
    throw std::runtime_error(e);
  }
}

void AsyncPngWriter::loop() {
  std::unique_lock<std::mutex> l(m_);
  for (;;) {
    cv_.wait(l, [this] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stop_ with nothing left
    auto job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    l.unlock();
    cv_.notify_all();  // room in the queue
    std::string err;
    try {
      write_png(job.first, job.second, level_);
    } catch (const std::exception& e) {
      err = e.what();
    }
    l.lock();
    if (!err.empty() && error_.empty()) error_ = err;
    busy_ = false;
    cv_.notify_all();
  }
}

}  // namespace rbcx::render
