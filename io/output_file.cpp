#include "io/output_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string>
#include <utility>

#include "io/output_error.h"

namespace occsim::io {
namespace {

// Throws the injected failure (see output_file.h) if `path` lies below a folder of the name.
void fail_if_injected(const std::filesystem::path& path, const std::string& action) {
  const char* name = std::getenv("OCCSIM_FAIL_WRITE");
  if (name == nullptr || *name == '\0') return;
  const std::filesystem::path folder = path.parent_path();
  for (const std::filesystem::path& component : folder)
    if (component == name)
      throw OutputError(path.string(), action + " (failure injected by OCCSIM_FAIL_WRITE)",
                        std::make_error_code(std::errc::permission_denied));
}

// Writes all of `bytes` to the open descriptor; returns false with errno set on failure.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// Pieces shorter than kGatherBelowBytes are gathered, up to kGatherBytes, and written together:
// a write that ends inside a page the file did not have yet makes the kernel clear the rest of
// that page first (channels.npz's 516 entries of 16 kB written one by one: 2 MB cleared, 2 ms
// of a run). The gathering stays within the cache (gathering 1 MB was slower than none). Longer
// pieces go as they are (no copy).
constexpr std::size_t kGatherBelowBytes = std::size_t{64} << 10;
constexpr std::size_t kGatherBytes = std::size_t{128} << 10;

}  // namespace

void write_file(const std::filesystem::path& path, std::string_view bytes) {
  write_file(path, [&, given = false]() mutable {
    return std::exchange(given, true) ? std::string_view() : bytes;
  });
}

void write_file(const std::filesystem::path& path,
                const std::function<std::string_view()>& next_piece) {
  fail_if_injected(path, "write");
  std::filesystem::path partial = path;
  partial += ".partial-" + std::to_string(::getpid());
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(path.string(), "write", last_os_error());
  bool written = true;
  try {
    std::string gathered;
    for (std::string_view piece = next_piece(); written && !piece.empty(); piece = next_piece()) {
      if (!gathered.empty() &&
          (piece.size() >= kGatherBelowBytes || gathered.size() + piece.size() > kGatherBytes)) {
        written = write_all(fd, gathered);
        gathered.clear();
      }
      if (!written) break;
      if (piece.size() >= kGatherBelowBytes) {
        written = write_all(fd, piece);
      } else {
        if (gathered.capacity() == 0) gathered.reserve(kGatherBytes);
        gathered += piece;
      }
    }
    if (written && !gathered.empty()) written = write_all(fd, gathered);
  } catch (...) {
    ::close(fd);
    ::unlink(partial.c_str());
    throw;
  }
  const std::error_code write_error = written ? std::error_code() : last_os_error();
  const bool closed = ::close(fd) == 0;
  const std::error_code reason =
      !written ? write_error : closed ? std::error_code() : last_os_error();
  if (reason) {
    ::unlink(partial.c_str());
    throw OutputError(path.string(), "write", reason);
  }
  if (::rename(partial.c_str(), path.c_str()) != 0) {
    const std::error_code rename_error = last_os_error();
    ::unlink(partial.c_str());
    throw OutputError(path.string(), "write", rename_error);
  }
}

void create_folders(const std::filesystem::path& path) {
  fail_if_injected(path, "create the folder");
  std::error_code reason;
  std::filesystem::create_directories(path, reason);
  if (reason) throw OutputError(path.string(), "create the folder", reason);
}

void fail_writes_past_file_size_limit() { ::signal(SIGXFSZ, SIG_IGN); }

void rename_path(const std::filesystem::path& from, const std::filesystem::path& to) {
  fail_if_injected(from, "rename it to " + to.string());
  fail_if_injected(to, "rename it to " + to.string());
  if (::rename(from.c_str(), to.c_str()) != 0)
    throw OutputError(from.string(), "rename it to " + to.string(), last_os_error());
}

}  // namespace occsim::io
