// Whole input files read into memory as bad input when they cannot serve (io/input_file.h: a
// folder, a device, an empty file, a missing or unreadable one), and the files a scene names.
#pragma once

#include <toml++/toml.h>

#include <optional>
#include <string>

#include "scenes/toml_reader.h"

namespace occsim::scenes {

// Returns the contents of the input file at path; throws InputError
// "PATH: file: PROBLEM (allowed: ALLOWED)" if it cannot serve as one.
std::string read_input_file(const std::string& path, const std::string& allowed);

// Returns a path named in a scene file, relative to that file's folder (absolute ones as given).
std::string resolve(const std::string& scene_file, const std::string& path);

// Returns the contents of the table file `name` given at key `key` (`node` where it is written):
// one named on the command line is relative to the working folder, one in a file to the file's
// folder; sets `path`; reports a missing or unreadable file (`allowed` says what it should be).
std::optional<std::string> table_file(TomlReader& in, const toml::node* node,
                                      const std::string& key, const std::string& name,
                                      const std::string& scene_file, const std::string& allowed,
                                      std::string& path);

}  // namespace occsim::scenes
