// The built-in composite subjects p5, p25, p50, p75 and p95 of Hanavan's Table IV, compiled in
// from assets/subjects/*.toml so that the occsim binary needs no asset path.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenes/anthropometry_file.h"

namespace occsim::scenes {

// Returns the built-in subject names in percentile order ("p5" ... "p95").
const std::vector<std::string>& builtin_subject_names();

// Returns the built-in subject of this name, parsed, or nothing if there is none.
std::optional<AnthropometryFile> builtin_subject(std::string_view name);

// Returns the percentile of a built-in subject name ("p50" -> 50).
int percentile_of(std::string_view builtin_name);

}  // namespace occsim::scenes
