// Runs a shipped scene file the way occsim run does, for tests.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/maneuver_summary.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"

namespace occsim::test {

struct SceneRun {
  engine::RunResult result;
  std::map<std::string, double> summary;  // the summary values that are defined
};

// Returns the run of a scene file below the source tree with --set overrides.
inline SceneRun run_scene_file(const std::string& relative_path,
                               const std::vector<std::string>& sets = {}) {
  const scenes::Scene scene =
      scenes::read_scene_file(std::string(OCCSIM_SOURCE_DIR) + "/" + relative_path, sets);
  std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
  SceneRun run{engine::simulate(*a->world, a->elements, a->settings), {}};
  for (const SummaryValue& v : engine::maneuver_summary(run.result, a->motion))
    if (v.value) run.summary[v.name] = *v.value;
  return run;
}

}  // namespace occsim::test
