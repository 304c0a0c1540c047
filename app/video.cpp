#include "app/video.h"

#include <filesystem>
#include <vector>

#include "app/child_process.h"
#include "io/output_file.h"

namespace occsim::app {

bool write_video(const std::string& run_dir, std::ostream& err) {
  if (!on_path("ffmpeg")) {
    err << "occsim: no animation.mp4: the ffmpeg program is not installed (apt-get install "
           "ffmpeg); the PNG frames are in "
        << run_dir << "/frames\n";
    return false;
  }
  const std::string frames =
      (std::filesystem::path(run_dir) / "frames" / "frame_%05d.png").string();
  const std::string partial = (std::filesystem::path(run_dir) / "animation.partial.mp4").string();
  std::vector<std::string> args = {"ffmpeg",     "-y",
                                   "-loglevel",  "error",
                                   "-framerate", "30",
                                   "-i",         frames,
                                   "-c:v",       "libx264",
                                   "-pix_fmt",   "yuv420p",
                                   "-vf",        "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   partial};
  if (run_program(std::move(args)) != 0) {
    err << "occsim: no animation.mp4: ffmpeg failed on " << frames << '\n';
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    return false;
  }
  io::rename_path(partial, std::filesystem::path(run_dir) / "animation.mp4");
  return true;
}

}  // namespace occsim::app
