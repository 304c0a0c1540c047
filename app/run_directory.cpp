#include "app/run_directory.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace occsim::app {

RunDirectory::RunDirectory(std::filesystem::path final_path) : final_(std::move(final_path)) {
  if (final_.filename().empty()) final_ = final_.parent_path();
  temporary_ = final_;
  temporary_ += ".partial-" + std::to_string(::getpid());
  std::filesystem::remove_all(temporary_);
  std::filesystem::create_directories(temporary_);
}

RunDirectory::~RunDirectory() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove_all(temporary_, ignored);
}

void RunDirectory::write(const std::string& name, const std::string& contents) {
  std::ofstream out(temporary_ / name, std::ios::binary);
  out << contents;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + (temporary_ / name).string());
}

void RunDirectory::commit() {
  // The previous run, if any, is moved aside first so that the final name is taken over by a
  // complete folder in one rename.
  std::filesystem::path previous = final_;
  previous += ".previous-" + std::to_string(::getpid());
  const bool had_previous = std::filesystem::exists(final_);
  if (had_previous) std::filesystem::rename(final_, previous);
  std::filesystem::rename(temporary_, final_);
  committed_ = true;
  if (had_previous) std::filesystem::remove_all(previous);
}

}  // namespace occsim::app
