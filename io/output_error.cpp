#include "io/output_error.h"

#include <cerrno>

namespace occsim::io {

OutputError::OutputError(std::string path, std::string action, std::error_code reason)
    : std::runtime_error(path + ": cannot " + action + ": " + reason.message()),
      path_(std::move(path)),
      action_(std::move(action)),
      reason_(reason) {}

std::error_code last_os_error() { return {errno, std::generic_category()}; }

}  // namespace occsim::io
