// Runs a shipped scene file the way occsim run does, for tests.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/erect_stance.h"
#include "engine/maneuver_summary.h"
#include "engine/walking_ground.h"
#include "post/crash_report.h"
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
  for (const SummaryValue& v : engine::reaction_summary(run.result.channels, a->model))
    if (v.value) run.summary[v.name] = *v.value;
  if (scene.motion.gait.stride_s > 0)
    for (const SummaryValue& v : engine::add_walking_channels(
             run.result.channels, a->model, scene.motion.gait, scene.sim.gravity_mps2.norm()))
      if (v.value) run.summary[v.name] = *v.value;
  return run;
}

// Returns the summary of a crash scene file's run with --set overrides, the crash report's
// criteria included (link post/ to use it).
inline std::map<std::string, double> crash_summary(const std::string& relative_path,
                                                   const std::vector<std::string>& sets = {}) {
  SceneRun run = run_scene_file(relative_path, sets);
  if (!run.result.complete) return {};
  for (const SummaryValue& v : post::add_crash_channels(run.result.channels))
    if (v.value) run.summary[v.name] = *v.value;
  return run.summary;
}

}  // namespace occsim::test
