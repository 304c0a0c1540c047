#include "app/settled_start.h"

#include <stdexcept>

#include "app/settle_cache.h"
#include "app/settle_key.h"
#include "scenes/assembly.h"
#include "scenes/input_error.h"
#include "scenes/occupant_model.h"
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

// Returns the scene assembled from the file's seated pose if it has one, else seated anew.
std::unique_ptr<scenes::Assembly> assembled(const scenes::Scene& scene,
                                            const scenes::SettledStateFile* from,
                                            const std::function<void(scenes::Assembly&)>& prepare) {
  std::unique_ptr<scenes::Assembly> a =
      scenes::assemble(scene, from && from->seated ? &*from->seated : nullptr);
  prepare(*a);
  return a;
}

}  // namespace

SettledRun simulate_settled(const scenes::Scene& scene,
                            const std::function<void(scenes::Assembly&)>& prepare,
                            std::ostream& err) {
  SettledRun r;
  const scenes::OccupantSpec& o = scene.occupant;
  // The articulation a settled-state file is read for: the body's, before assembling it (made
  // only where a file is read).
  const auto articulation = [&] {
    return scenes::occupant_articulation(scene, scenes::occupant_model(o, scene.file));
  };
  if (!o.initial_state.empty()) {
    const scenes::SettledStateFile f =
        scenes::read_settled_state_file(o.initial_state_path, articulation());
    r.assembly = assembled(scene, &f, prepare);
    try {
      r.run = simulate_from(*r.assembly, f.state);
      r.source = "occupant.initial_state " + o.initial_state_path;
      return r;
    } catch (const std::invalid_argument& e) {
      scenes::Diagnostic d = o.initial_state_given_at;
      d.problem = "\"" + o.initial_state + "\" does not fit this scene: " + e.what() +
                  " (allowed: a state occsim settle wrote for this scene)";
      throw scenes::InputError({d});
    }
  }
  if (scene.settle.max_s <= 0) {
    r.assembly = assembled(scene, nullptr, prepare);
    r.run = engine::simulate(*r.assembly->world, r.assembly->elements, r.assembly->settings);
    return r;
  }
  const std::string key = settle_key(scene);
  const engine::Articulation body = articulation();
  if (const auto cached = cached_settled_state(key, body)) {
    r.assembly = assembled(scene, &*cached, prepare);
    try {
      r.run = simulate_from(*r.assembly, cached->state);
      r.source = "the settle cache, " + settle_cache_entry(*settle_cache_folder(), key).string();
      return r;
    } catch (const std::invalid_argument&) {
      // Does not fit after all: seat and settle anew, and replace it.
    }
  }
  r.assembly = assembled(scene, nullptr, prepare);
  r.run = engine::simulate(*r.assembly->world, r.assembly->elements, r.assembly->settings);
  if (r.run.settled) {
    if (const std::string warning =
            store_settled_state(settled_state_file(scene, *r.assembly, r.run), body);
        !warning.empty())
      err << "occsim: warning: " << warning << '\n';
  }
  return r;
}

scenes::SettledStateFile settled_state_file(const scenes::Scene& scene, const scenes::Assembly& a,
                                            const engine::RunResult& run) {
  return {scene.name, settle_key(scene), run.settled.value_or(engine::SettledState{}), a.seated};
}

}  // namespace occsim::app
