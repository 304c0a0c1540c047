// The text of assets/subjects/*.toml, generated into builtin_subjects_data.cpp by CMake.
#pragma once

#include <array>
#include <string_view>

namespace occsim::scenes {

struct EmbeddedFile {
  std::string_view name;  // file stem, e.g. "p50"
  std::string_view text;  // file contents
};
extern const std::array<EmbeddedFile, 5> kBuiltinSubjectFiles;

}  // namespace occsim::scenes
