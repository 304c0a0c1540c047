// A run directory written atomically: files go to a temporary sibling folder that is renamed
// to the final name only when every file is complete, so an interrupted run never leaves a
// folder that looks finished. The temporary folder is removed when the run unwinds (an error,
// SIGINT, SIGTERM, a file that cannot be written); one left by a run killed outright is removed
// by the next run to that name. An earlier run's folder is replaced only by a complete one: if
// the final rename fails, it is put back. File-system failures throw io::OutputError naming the
// final path (FINAL/channels.csv, not the temporary folder's).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "io/output_error.h"

namespace occsim::app {

class RunDirectory {
 public:
  // Prepares a temporary folder next to `final_path` (its parent is created if needed); throws
  // io::OutputError.
  explicit RunDirectory(std::filesystem::path final_path);
  // Removes the temporary folder unless commit() ran.
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  // Writes a file into the temporary folder; throws io::OutputError.
  void write(const std::string& name, const std::string& contents);
  // Writes a file of the pieces `next_piece` returns (see io::write_file); throws
  // io::OutputError.
  void write(const std::string& name, const std::function<std::string_view()>& next_piece);
  // Returns `e` (thrown for a path in the temporary folder) naming the path in the final folder.
  io::OutputError shown_as_final(const io::OutputError& e) const;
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
