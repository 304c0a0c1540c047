// PNG frames written with libpng at settings chosen for speed (zlib level 1, the Sub filter,
// RGB without alpha: about 9 ms for 1280x720), on threads of their own (one per core) so that
// encoding overlaps rendering and frames are encoded side by side. Each file is encoded in memory
// and written by io::write_file (a temporary name renamed when complete; io::OutputError with the
// OS's reason when it cannot be written).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace occsim::render {

// Returns an RGBA8 image (top row first) encoded as an RGB PNG file's bytes.
std::string encode_png(const std::vector<std::uint8_t>& rgba, int width, int height);

// Writes an RGBA8 image (top row first) to path as an RGB PNG; throws io::OutputError.
void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width,
               int height);

// A queue of frames written by background threads, one per core (at most a few).
class PngWriter {
 public:
  PngWriter();
  // Waits for every queued frame to be written.
  ~PngWriter();
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;
  // Queues a frame (at most a few are held; the caller waits if the writer falls behind);
  // rethrows the first write error as soon as there is one.
  void write(std::string path, std::vector<std::uint8_t> rgba, int width, int height);
  // Waits until every queued frame is on disk; rethrows the first write error (the frames
  // queued after it are dropped).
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
  int busy_ = 0;  // frames being encoded
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace occsim::render
