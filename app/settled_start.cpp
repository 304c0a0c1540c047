#include "app/settled_start.h"

#include <stdexcept>

#include "app/settle_cache.h"
#include "app/settle_key.h"
#include "scenes/input_error.h"
#include "scenes/settled_state_file.h"

namespace occsim::app {

namespace {

// Returns the run of the assembled scene started from the settled state s; throws
// std::invalid_argument if s does not fit it (the assembly's settings are not changed).
engine::RunResult simulate_from(scenes::Assembly& a, const engine::SettledState& s) {
  engine::SimulationSettings settings = a.settings;
  settings.start_from = &s;
  return engine::simulate(*a.world, a.elements, settings);
}

}  // namespace

engine::RunResult simulate_settled(scenes::Assembly& a, const scenes::Scene& scene,
                                   std::string& source, std::ostream& err) {
  source.clear();
  const scenes::OccupantSpec& o = scene.occupant;
  if (!o.initial_state.empty()) {
    const scenes::SettledStateFile f =
        scenes::read_settled_state_file(o.initial_state_path, a.articulation);
    try {
      engine::RunResult run = simulate_from(a, f.state);
      source = "occupant.initial_state " + o.initial_state_path;
      return run;
    } catch (const std::invalid_argument& e) {
      scenes::Diagnostic d = o.initial_state_given_at;
      d.problem = "\"" + o.initial_state + "\" does not fit this scene: " + e.what() +
                  " (allowed: a state occsim settle wrote for this scene)";
      throw scenes::InputError({d});
    }
  }
  if (a.settings.settle_max_s <= 0) return engine::simulate(*a.world, a.elements, a.settings);
  const std::string key = settle_key(scene);
  if (const auto cached = cached_settled_state(key, a.articulation)) {
    try {
      engine::RunResult run = simulate_from(a, cached->state);
      source = "the settle cache, " + settle_cache_entry(*settle_cache_folder(), key).string();
      return run;
    } catch (const std::invalid_argument&) {
      // Does not fit after all: settle, and replace it.
    }
  }
  engine::RunResult run = engine::simulate(*a.world, a.elements, a.settings);
  if (run.settled) {
    scenes::SettledStateFile f{scene.name, key, *run.settled};
    if (const std::string warning = store_settled_state(f, a.articulation); !warning.empty())
      err << "occsim: warning: " << warning << '\n';
  }
  return run;
}

scenes::SettledStateFile settled_state_file(const scenes::Scene& scene,
                                            const engine::RunResult& run) {
  return {scene.name, settle_key(scene), run.settled.value_or(engine::SettledState{})};
}

}  // namespace occsim::app
