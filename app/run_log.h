// run.log: what a run did, for a person reading it: the command, scene and subject, the settled
// seated pose (H-point, knees, heels, toes, every surface's nearest segment and gap), the steps,
// wall time, the deepest contact onset, and how the run ended.
#pragma once

#include <string>
#include <vector>

#include "engine/simulation.h"
#include "scenes/anthropometry_file.h"
#include "scenes/assembly.h"
#include "scenes/scene.h"

namespace occsim::app {

// Returns the text of run.log for a run of `scene_path` with `sets`; `settled_from` says where
// its settled state came from ("" when it settled itself).
std::string run_log(const std::string& scene_path, const std::vector<std::string>& sets,
                    const scenes::Scene& scene, const scenes::AnthropometryFile& subject,
                    const scenes::Assembly& a, const engine::RunResult& run, double wall_s,
                    const std::string& settled_from);

}  // namespace occsim::app
