// --set overrides: "dotted.key=value" merged into a parsed TOML table before it is read.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "scenes/input_error.h"

namespace occsim::scenes {

// Sets each "dotted.key=value" in `root`, creating tables on the way; a numeric key part indexes
// an array (motion.phase.2.end_s). The value is TOML (1e-3, true, [0, 0, 9.81], "text"); text
// that is not TOML counts as a string, so --set occupant.subject=p95 works unquoted. Returns the
// problems (malformed overrides); `keys` receives the dotted key of every override applied.
std::vector<Diagnostic> apply_overrides(toml::table& root,
                                        const std::vector<std::string>& overrides,
                                        std::vector<std::string>& keys);

}  // namespace occsim::scenes
