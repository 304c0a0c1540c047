// Whole input files read into memory.
#pragma once

#include <optional>
#include <string>

namespace occsim::scenes {

// Returns the contents of the file at path, or nothing if it cannot be opened.
std::optional<std::string> read_text_file(const std::string& path);

// Returns the contents of the input file at path; throws InputError
// "PATH: file: cannot be read (allowed: ALLOWED)" if it cannot be opened.
std::string read_input_file(const std::string& path, const std::string& allowed);

}  // namespace occsim::scenes
