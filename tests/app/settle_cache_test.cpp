// The settle cache's entries as one process reads them (app/settle_cache.h): a sweep's worker
// or a Python session reads an entry once, and anew when the file has changed.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/settle_cache.h"
#include "app/settle_key.h"
#include "app/settled_start.h"
#include "scenes/occupant_model.h"
#include "scenes/scene_file.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;

TEST_CASE("a settle cache entry changed after a process read it is read anew") {
  const fs::path cache = fs::temp_directory_path() / "occsim_settle_cache_test";
  fs::remove_all(cache);
  ::setenv("OCCSIM_SETTLE_CACHE", cache.c_str(), 1);
  const scenes::Scene scene = scenes::read_scene_file(
      std::string(OCCSIM_SOURCE_DIR) + "/scenes/sled_rigid_seat_belted.toml",
      {"sim.duration_s=0.001"});
  std::ostringstream err;
  app::simulate_settled(
      scene, [](scenes::Assembly&) {}, err);  // settles and stores the entry
  const std::string key = app::settle_key(scene);
  const engine::Articulation a =
      engine::full_body_articulation(scenes::occupant_model(scene.occupant, scene.file));
  const auto first = app::cached_settled_state(key, a);
  REQUIRE(first);
  CHECK(app::cached_settled_state(key, a)->state.settle_steps == first->state.settle_steps);
  // The entry rewritten with another step count (one digit longer: the file's size changes too).
  const fs::path entry = app::settle_cache_entry(cache, key);
  std::stringstream text;
  text << std::ifstream(entry).rdbuf();
  std::string toml = text.str();
  const std::string steps = "settle_steps = " + std::to_string(first->state.settle_steps);
  const long changed = first->state.settle_steps * 10 + 7;
  REQUIRE(toml.find(steps) != std::string::npos);
  toml.replace(toml.find(steps), steps.size(), "settle_steps = " + std::to_string(changed));
  std::ofstream(entry) << toml;
  const auto second = app::cached_settled_state(key, a);
  REQUIRE(second);
  CHECK(second->state.settle_steps == changed);
  ::unsetenv("OCCSIM_SETTLE_CACHE");
  fs::remove_all(cache);
}

}  // namespace
}  // namespace occsim
