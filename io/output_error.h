// A file-system failure while writing the program's outputs: the path, what was being done, and
// the operating system's reason (errno). The occsim command reports it as one line,
// "occsim: PATH: cannot ACTION: REASON", and exits with kExitOutputFailed.
#pragma once

#include <stdexcept>
#include <string>
#include <system_error>

namespace occsim::io {

class OutputError : public std::runtime_error {
 public:
  // `action` is a verb phrase ("write", "create the folder", "rename to X"); `reason` the OS's.
  OutputError(std::string path, std::string action, std::error_code reason);

  // Returns the path the failure concerns, as the caller named it.
  const std::string& path() const { return path_; }
  // Returns what was being done, e.g. "write".
  const std::string& action() const { return action_; }
  // Returns the operating system's reason.
  const std::error_code& reason() const { return reason_; }

 private:
  std::string path_;
  std::string action_;
  std::error_code reason_;
};

// Returns an error code for the current errno.
std::error_code last_os_error();

}  // namespace occsim::io
