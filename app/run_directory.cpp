#include "app/run_directory.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include "io/output_file.h"

namespace occsim::app {
namespace {

// Returns true if process `pid` has ended: it no longer exists, or it is a zombie (ended, not yet
// reaped: a sweep's case killed with its sweep waits for the system to reap it, and a rerun of the
// sweep may come first).
bool ended(pid_t pid) {
  if (::kill(pid, 0) != 0) return errno == ESRCH;
  // /proc/PID/stat: "PID (NAME) STATE ...", NAME perhaps with spaces or parentheses.
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  const std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t name_end = stat.rfind(')');
  return name_end != std::string::npos && name_end + 2 < stat.size() && stat[name_end + 2] == 'Z';
}

// Removes the folders that runs into `final_path` killed outright (SIGKILL, power loss) left
// beside it: FINAL.partial-PID and FINAL.previous-PID whose process has ended.
void remove_abandoned_siblings(const std::filesystem::path& final_path) {
  const std::filesystem::path parent =
      final_path.has_parent_path() ? final_path.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (!std::filesystem::is_directory(parent, error)) return;
  const std::string name = final_path.filename().string();
  for (const auto& entry : std::filesystem::directory_iterator(parent, error)) {
    const std::string sibling = entry.path().filename().string();
    for (const std::string suffix : {".partial-", ".previous-"}) {
      if (sibling.rfind(name + suffix, 0) != 0) continue;
      const std::string pid_text = sibling.substr(name.size() + suffix.size());
      if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos)
        continue;
      const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
      if (ended(pid)) std::filesystem::remove_all(entry.path(), error);
    }
  }
}

}  // namespace

RunDirectory::RunDirectory(std::filesystem::path final_path) : final_(std::move(final_path)) {
  if (final_.filename().empty()) final_ = final_.parent_path();
  remove_abandoned_siblings(final_);
  temporary_ = final_;
  temporary_ += ".partial-" + std::to_string(::getpid());
  std::error_code ignored;
  std::filesystem::remove_all(temporary_, ignored);
  try {
    io::create_folders(temporary_);
  } catch (const io::OutputError& e) {
    throw shown_as_final(e);
  }
}

RunDirectory::~RunDirectory() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove_all(temporary_, ignored);
}

void RunDirectory::write(const std::string& name, const std::string& contents) {
  write(name, [&, given = false]() mutable {
    return std::exchange(given, true) ? std::string_view() : std::string_view(contents);
  });
}

void RunDirectory::write(const std::string& name,
                         const std::function<std::string_view()>& next_piece) {
  try {
    io::write_file(temporary_ / name, next_piece);
  } catch (const io::OutputError& e) {
    throw shown_as_final(e);
  }
}

io::OutputError RunDirectory::shown_as_final(const io::OutputError& e) const {
  const std::string temporary = temporary_.string();
  std::string path = e.path();
  if (path.rfind(temporary, 0) == 0) path = final_.string() + path.substr(temporary.size());
  return io::OutputError(path, e.action(), e.reason());
}

void RunDirectory::commit() {
  // The previous run, if any, is moved aside first so that the final name is taken over by a
  // complete folder in one rename; if that rename fails the previous run is put back.
  std::filesystem::path previous = final_;
  previous += ".previous-" + std::to_string(::getpid());
  std::error_code ignored;
  const bool had_previous = std::filesystem::exists(final_, ignored);
  if (had_previous) io::rename_path(final_, previous);
  try {
    io::rename_path(temporary_, final_);
  } catch (const io::OutputError& e) {
    if (had_previous) std::filesystem::rename(previous, final_, ignored);
    throw io::OutputError(final_.string(), "put the finished run in place", e.reason());
  }
  committed_ = true;
  if (had_previous) std::filesystem::remove_all(previous, ignored);
}

}  // namespace occsim::app
