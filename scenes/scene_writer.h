// The resolved scene: a scene written back as TOML with every default filled in, so that a run
// documents all of its input data (Huston's Table 14.3) and can be repeated from it alone.
#pragma once

#include <cstdint>
#include <string>

#include "scenes/scene.h"

namespace occsim::scenes {

// Returns the scene as a complete TOML document that parse_scene reads back to the same scene.
std::string resolved_scene_toml(const Scene& scene);

// Returns a 64-bit FNV-1a hash (io::ContentHash) of every key and value resolved_scene_toml
// writes, in its order, without formatting them: each value's kind and then its bits (numbers)
// or bytes (texts), so two scenes hash alike exactly when they resolve to the same document.
std::uint64_t resolved_scene_hash(const Scene& scene);

}  // namespace occsim::scenes
