#include "render/png_writer.h"

#include <png.h>

#include <algorithm>

#include <stdexcept>

#include "io/output_file.h"

namespace occsim::render {
namespace {

// Frames held in memory before the renderer waits for the writer.
constexpr std::size_t kMaxQueued = 4;

}  // namespace

namespace {

// libpng's write callback: appends to the std::string behind the io pointer.
void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data),
                                                          length);
}

void no_flush(png_structp) {}

}  // namespace

std::string encode_png(const std::vector<std::uint8_t>& rgba, int width, int height) {
  std::string bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("PNG encoding failed");
  }
  png_set_write_fn(png, &bytes, append_bytes, no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);
  std::vector<std::uint8_t> row(static_cast<std::size_t>(width) * 3);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = &rgba[static_cast<std::size_t>(y) * width * 4];
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) row[static_cast<std::size_t>(x) * 3 + c] = src[x * 4 + c];
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width,
               int height) {
  io::write_file(path, encode_png(rgba, width, height));
}

PngWriter::PngWriter() {
  // One encoder per core, at most kMaxQueued: encoding (about 9 ms a 1280x720 frame) was the
  // slowest stage of a run's frames once the interior was kept as a backdrop (7 ms a frame).
  const unsigned threads =
      std::clamp(std::thread::hardware_concurrency(), 1u, static_cast<unsigned>(kMaxQueued));
  for (unsigned i = 0; i < threads; ++i) threads_.emplace_back([this] { run(); });
}

PngWriter::~PngWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void PngWriter::write(std::string path, std::vector<std::uint8_t> rgba, int width, int height) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return jobs_.size() < kMaxQueued; });
  if (error_) std::rethrow_exception(error_);
  jobs_.push_back({std::move(path), std::move(rgba), width, height});
  changed_.notify_all();
}

void PngWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return jobs_.empty() && busy_ == 0; });
  if (error_) std::rethrow_exception(error_);
}

void PngWriter::run() {
  for (;;) {
    Job job;
    bool failed = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
      ++busy_;
      failed = error_ != nullptr;
    }
    changed_.notify_all();
    std::exception_ptr error;
    try {
      // After a failure the remaining frames are dropped: finish() reports the first.
      if (!failed) write_png(job.path, job.rgba, job.width, job.height);
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --busy_;
      if (error && !error_) error_ = error;
    }
    changed_.notify_all();
  }
}

}  // namespace occsim::render
