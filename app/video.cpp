#include "app/video.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

extern char** environ;

namespace occsim::app {
namespace {

// Returns true if `program` is an executable on PATH.
bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string dirs(path);
  for (std::size_t start = 0, end; start <= dirs.size(); start = end + 1) {
    end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::filesystem::path candidate =
        std::filesystem::path(dirs.substr(start, end - start)) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

}  // namespace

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
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  int status = 0;
  if (posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ) != 0 ||
      waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    err << "occsim: no animation.mp4: ffmpeg failed on " << frames << '\n';
    std::filesystem::remove(partial);
    return false;
  }
  std::filesystem::rename(partial, std::filesystem::path(run_dir) / "animation.mp4");
  return true;
}

}  // namespace occsim::app
