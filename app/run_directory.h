// A run directory written atomically: files go to a temporary sibling folder that is renamed
// to the final name only when every file is complete, so an interrupted run never leaves a
// folder that looks finished. The temporary folder is removed when the run unwinds (an error,
// SIGINT, SIGTERM); one left by a run killed outright is removed by the next run to that name.
#pragma once

#include <filesystem>
#include <string>

namespace occsim::app {

class RunDirectory {
 public:
  // Prepares a temporary folder next to `final_path` (its parent is created if needed).
  explicit RunDirectory(std::filesystem::path final_path);
  // Removes the temporary folder unless commit() ran.
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  // Writes a file into the temporary folder.
  void write(const std::string& name, const std::string& contents);
  // Replaces final_path (an earlier run's folder, if any) with the temporary folder.
  void commit();
  // Returns the temporary folder being written.
  const std::filesystem::path& temporary_path() const { return temporary_; }
  // Returns the folder the run ends up in.
  const std::filesystem::path& final_path() const { return final_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

}  // namespace occsim::app
