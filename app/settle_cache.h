// The settle cache: settled states kept between runs, one file per settle key (app/settle_key.h),
// so that runs and sweep cases whose settling is the same settle once. The folder is
// $OCCSIM_SETTLE_CACHE ("off": no cache), else $XDG_CACHE_HOME/occsim/settled, else
// $HOME/.cache/occsim/settled. Entries are settled-state files (scenes/settled_state_file.h),
// written atomically; one that cannot be read or does not fit is ignored and replaced.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "engine/articulation.h"
#include "scenes/settled_state_file.h"

namespace occsim::app {

// Returns the cache folder, or nothing when the cache is off or no folder is known.
std::optional<std::filesystem::path> settle_cache_folder();

// Returns the cache entry's path for a settle key.
std::filesystem::path settle_cache_entry(const std::filesystem::path& folder,
                                         const std::string& key);

// Returns the cached settled state for the key, if the cache holds a readable one whose key
// matches (nothing otherwise); read once by a process while the file's size and time stay.
std::optional<scenes::SettledStateFile> cached_settled_state(const std::string& key,
                                                             const engine::Articulation& a);

// Stores the settled state under its key; returns "" or a warning saying why it could not.
std::string store_settled_state(const scenes::SettledStateFile& f, const engine::Articulation& a);

}  // namespace occsim::app
