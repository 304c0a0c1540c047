// Asset files compiled into occsim (built-in subjects, joint-resistance defaults), so that the
// binary runs from anywhere. CMake generates the data from the files under assets/.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace occsim::scenes {

struct EmbeddedFile {
  std::string_view path;  // below assets/, e.g. "subjects/p50.toml"
  std::string_view text;  // file contents
};

// Returns every embedded asset, in the order CMake lists them.
const std::vector<EmbeddedFile>& embedded_assets();

// Returns the text of the embedded asset at `path` (below assets/), or nothing.
std::optional<std::string_view> embedded_asset(std::string_view path);

}  // namespace occsim::scenes
