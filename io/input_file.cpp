#include "io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <system_error>

namespace occsim::io {
namespace {

std::string os_reason() { return std::generic_category().message(errno); }

// Reads the open descriptor to its end; returns nothing with errno set on a read error.
std::optional<std::string> read_all(int fd) {
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::nullopt;
    if (n == 0) return bytes;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
}

// Returns why the file described by `s` is not an input file, or nothing.
std::optional<std::string> kind_problem(const struct stat& s) {
  if (S_ISDIR(s.st_mode)) return "is a folder";
  if (!S_ISREG(s.st_mode)) return "is a device or other special file";
  if (s.st_size == 0) return "is empty";
  if (static_cast<std::uintmax_t>(s.st_size) > kMaxInputBytes) {
    char text[96];
    std::snprintf(text, sizeof text, "is %.1f GiB, more than the 1 GiB an input may be",
                  static_cast<double>(s.st_size) / static_cast<double>(std::uintmax_t{1} << 30));
    return std::string(text);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> input_file_problem(const std::string& path) {
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0)
    return errno == ENOENT ? std::string("does not exist") : "cannot be read: " + os_reason();
  if (std::optional<std::string> problem = kind_problem(s)) return problem;
  if (::access(path.c_str(), R_OK) != 0) return "cannot be read: " + os_reason();
  return std::nullopt;
}

InputFile read_input_file(const std::string& path) {
  // The kind is checked on the opened file (fstat), so that a file swapped for a folder or a
  // device between the check and the read is still refused. O_NONBLOCK keeps open() of a FIFO
  // from waiting for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0)
    return {std::nullopt,
            errno == ENOENT ? std::string("does not exist") : "cannot be read: " + os_reason()};
  struct stat s {};
  std::optional<std::string> problem =
      ::fstat(fd, &s) != 0 ? "cannot be read: " + os_reason() : kind_problem(s);
  std::optional<std::string> bytes;
  if (!problem) {
    bytes = read_all(fd);
    if (!bytes) problem = "cannot be read: " + os_reason();
  }
  ::close(fd);
  if (problem) return {std::nullopt, *problem};
  return {std::move(bytes), ""};
}

std::optional<std::string> read_own_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> bytes = read_all(fd);
  ::close(fd);
  return bytes;
}

}  // namespace occsim::io
