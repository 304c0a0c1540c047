// animation.mp4 from a run's PNG frames through the ffmpeg program, when it is installed.
#pragma once

#include <ostream>
#include <string>

namespace occsim::app {

// Encodes run_dir/frames/frame_%05d.png as run_dir/animation.mp4 (H.264, 30 frames per second of
// video) with ffmpeg; returns false and says so on `err` when ffmpeg is not installed or fails.
bool write_video(const std::string& run_dir, std::ostream& err);

}  // namespace occsim::app
