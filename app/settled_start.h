// How a run begins at t = 0: from the scene's occupant.initial_state, from the settle cache
// (app/settle_cache.h) when an earlier run settled the same way, or by settling, whose result
// then goes into the cache. All three give byte-identical channels (engine/settled_state.h).
#pragma once

#include <ostream>
#include <string>

#include "engine/simulation.h"
#include "scenes/assembly.h"
#include "scenes/scene.h"
#include "scenes/settled_state_file.h"

namespace occsim::app {

// Returns the run of the assembled scene, started as above; run.log's settling line goes to
// `source` ("" when the run settled itself or did not settle). Warnings (a cache that cannot be
// written) go to err. Throws InputError at occupant.initial_state if that state does not fit.
engine::RunResult simulate_settled(scenes::Assembly& a, const scenes::Scene& scene,
                                   std::string& source, std::ostream& err);

// Returns the settled-state file of a run that settled (or started from a settled state).
scenes::SettledStateFile settled_state_file(const scenes::Scene& scene,
                                            const engine::RunResult& run);

}  // namespace occsim::app
