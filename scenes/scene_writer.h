// The resolved scene: a scene written back as TOML with every default filled in, so that a run
// documents all of its input data (Huston's Table 14.3) and can be repeated from it alone.
#pragma once

#include <string>

#include "scenes/scene.h"

namespace occsim::scenes {

// Returns the scene as a complete TOML document that parse_scene reads back to the same scene.
std::string resolved_scene_toml(const Scene& scene);

}  // namespace occsim::scenes
