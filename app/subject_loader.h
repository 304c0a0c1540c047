// Loads the subject named on the command line: a built-in composite or an anthropometry file.
#pragma once

#include <string>

#include "scenes/anthropometry_file.h"

namespace occsim::app {

// Returns the built-in subject `builtin_name` if `anthropometry_path` is empty, else the parsed
// file. Throws scenes::InputError for an unknown name or a bad file.
scenes::AnthropometryFile load_subject(const std::string& builtin_name,
                                       const std::string& anthropometry_path);

}  // namespace occsim::app
