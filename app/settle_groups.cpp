#include "app/settle_groups.h"

#include "app/settle_cache.h"
#include "app/settle_key.h"
#include "scenes/input_error.h"
#include "scenes/scene_file.h"

namespace occsim::app {

const std::string& SettleGroups::key_of(const SweepCase& c, std::size_t index) {
  if (const auto found = keys_.find(index); found != keys_.end()) return found->second;
  std::string key;
  if (settle_cache_folder()) {
    try {
      const scenes::Scene scene = scenes::read_scene_file(scene_path_, c.sets);
      if (scene.settle.max_s > 0 && scene.occupant.initial_state.empty()) key = settle_key(scene);
    } catch (const scenes::InputError&) {
      // The case fails on its own when it runs.
    }
  }
  return keys_[index] = key;
}

bool SettleGroups::may_start(const SweepCase& c, std::size_t index) {
  const std::string& key = key_of(c, index);
  if (key.empty()) return true;
  for (const auto& [running, settling] : settling_)
    if (settling == key) return false;
  std::error_code ec;
  if (!std::filesystem::exists(settle_cache_entry(*settle_cache_folder(), key), ec))
    settling_[index] = key;
  return true;
}

void SettleGroups::finished(std::size_t index) {
  settling_.erase(index);
  keys_.erase(index);
}

}  // namespace occsim::app
