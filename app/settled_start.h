// How a run begins at t = 0: from the scene's occupant.initial_state, from the settle cache
// (app/settle_cache.h) when an earlier run settled the same way, or by settling, whose result
// then goes into the cache. All three give byte-identical channels (engine/settled_state.h). A
// settled state that records where seating put the occupant (scenes/seated_start.h) is assembled
// from it, without seating the occupant again.
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include "engine/simulation.h"
#include "scenes/assembly.h"
#include "scenes/scene.h"
#include "scenes/settled_state_file.h"

namespace occsim::app {

struct SettledRun {
  std::unique_ptr<scenes::Assembly> assembly;
  engine::RunResult run;
  std::string source;  // run.log's settling line: where the state came from ("" if settled here)
};

// Returns the scene assembled and run, started as above; `prepare` adjusts each assembly before
// it runs (settings, checks). Warnings (a cache that cannot be written) go to err. Throws
// InputError at occupant.initial_state if that state does not fit.
SettledRun simulate_settled(const scenes::Scene& scene,
                            const std::function<void(scenes::Assembly&)>& prepare,
                            std::ostream& err);

// Returns the settled-state file of a run that settled (or started from a settled state).
scenes::SettledStateFile settled_state_file(const scenes::Scene& scene, const scenes::Assembly& a,
                                            const engine::RunResult& run);

}  // namespace occsim::app
