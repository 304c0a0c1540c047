// The settle key: a 64-bit FNV-1a hash of everything a scene's settled state depends on, so
// that runs whose settling is the same share one (occsim run and sweep cache settled states by
// it, app/settle_cache.h). Hashed: this program's build (its GNU build ID: other code settles
// differently), the resolved scene (scenes::resolved_scene_hash) without what acts only from
// t = 0 or only on outputs (pulse, duration, sample rate, channel groups, ISO-MME output,
// rendering, meshes, name, description, occupant.initial_state and seat_position, a label),
// whether a pulse exists at all (it adds a force element), and the anthropometry file's
// contents.
#pragma once

#include <string>

#include "scenes/scene.h"

namespace occsim::app {

// Returns the scene's settle key as 16 hex digits.
std::string settle_key(const scenes::Scene& scene);

// Returns the GNU build ID, in hex, of the object holding occsim's code: the occsim program, or
// the Python module in a Python process ("" if it has none).
std::string build_id();

}  // namespace occsim::app
