// Output files written so that they are either absent or complete: the bytes go to
// PATH.partial-PID, which is renamed to PATH only once every byte is written and the file is
// closed. Every failure (a folder that is a file or cannot be written, a full disk, a file-size
// limit: EFBIG once SIGXFSZ is ignored, a folder removed meanwhile) throws io::OutputError with
// the OS's reason, and no partial file is left behind.
//
// Testing aid: with the environment variable OCCSIM_FAIL_WRITE=NAME set, every write, folder
// creation and rename below a folder named NAME fails with EACCES, as it does in a read-only
// folder for a user who is not root (tests/app/output_failure_test.cpp, when run as root).
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace occsim::io {

// Writes `bytes` to `path` atomically (see above); throws OutputError.
void write_file(const std::filesystem::path& path, std::string_view bytes);

// Writes the pieces `next_piece` returns, in order, until it returns an empty one, to `path`
// atomically (see above), so that a large file needs no copy of itself in memory; throws
// OutputError. A piece stays valid until the next call.
void write_file(const std::filesystem::path& path,
                const std::function<std::string_view()>& next_piece);

// Creates `path` and any missing parents (nothing if it is a folder already); throws OutputError.
void create_folders(const std::filesystem::path& path);

// Makes a file-size limit (ulimit -f, RLIMIT_FSIZE) fail the write with EFBIG, reported as an
// OutputError, instead of killing the process with SIGXFSZ (which would leave partial files).
void fail_writes_past_file_size_limit();

// Renames `from` to `to` (replacing a file, or an empty folder, at `to`); throws OutputError.
void rename_path(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace occsim::io
