// Input files (scenes, anthropometry, pulse tables, meshes, states) checked before they are read:
// only a regular file with contents, of at most kMaxInputBytes, is an input. A folder, a device,
// a pipe, an empty file or one the OS will not open is refused with the reason, so that the
// caller reports it as bad input instead of parsing nothing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace occsim::io {

// The largest input file read (1 GiB): a longer one is refused rather than read into memory.
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{1} << 30;

// Returns why `path` cannot be an input file ("does not exist", "is a folder", "is a device or
// other special file", "is empty", "is 3.2 GiB, more than ...", or "cannot be read: " and the
// OS's reason), or nothing if it can. Callers add what is allowed.
std::optional<std::string> input_file_problem(const std::string& path);

// The contents of an input file, or why it has none.
struct InputFile {
  std::optional<std::string> bytes;  // set when the file was read
  std::string problem;               // input_file_problem() or the OS's read error otherwise
};

// Returns the whole contents of the input file at `path` (see input_file_problem()).
InputFile read_input_file(const std::string& path);

// Returns the whole contents of a file the program wrote itself (a log, a summary), empty or
// not; nothing if it cannot be read.
std::optional<std::string> read_own_file(const std::string& path);

}  // namespace occsim::io
