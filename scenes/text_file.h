// Whole input files read into memory as bad input when they cannot serve (io/input_file.h: a
// folder, a device, an empty file, a missing or unreadable one).
#pragma once

#include <string>

namespace occsim::scenes {

// Returns the contents of the input file at path; throws InputError
// "PATH: file: PROBLEM (allowed: ALLOWED)" if it cannot serve as one.
std::string read_input_file(const std::string& path, const std::string& allowed);

}  // namespace occsim::scenes
