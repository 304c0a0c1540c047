// PNG frames written with libpng at settings chosen for speed (zlib level 1, the Sub filter,
// RGB without alpha: about 10 ms for 1280x720), on a second thread so that encoding overlaps
// rendering. Each file is written to a temporary name and renamed when complete.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace occsim::render {

// Writes an RGBA8 image (top row first) to path as an RGB PNG; throws std::runtime_error.
void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width,
               int height);

// A queue of frames written by one background thread.
class PngWriter {
 public:
  PngWriter();
  // Waits for every queued frame to be written.
  ~PngWriter();
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;
  // Queues a frame (at most a few are held; the caller waits if the writer falls behind).
  void write(std::string path, std::vector<std::uint8_t> rgba, int width, int height);
  // Waits until every queued frame is on disk; rethrows the first write error.
  void finish();

 private:
  struct Job {
    std::string path;
    std::vector<std::uint8_t> rgba;
    int width, height;
  };
  void run();
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  bool stopping_ = false;
  bool busy_ = false;
  std::string error_;
  std::thread thread_;
};

}  // namespace occsim::render
