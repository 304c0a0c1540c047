// A run's scenery as glTF parts (render/gltf_export.h): the segments animated by their poses,
// the interior faces fixed, the mesh files fixed or riding their segment, and each belt's
// webbing as one node per span, a unit ribbon moved, turned and stretched along the span at
// every key, so that a viewer shows the webbing of every frame.
#pragma once

#include <string>
#include <vector>

#include "app/run_scenery.h"
#include "render/gltf_export.h"

namespace occsim::app {

struct GltfRun {
  std::vector<render::GltfMaterial> materials;  // one per colour and sidedness
  std::vector<render::GltfPart> parts;          // scenery pieces in order, then the belts' spans
  std::vector<double> times_s;                  // the keys: the poses' times
};

// Returns the glTF description of a run's scenery over its recorded poses.
GltfRun gltf_run(const RunScenery& scenery, const std::vector<engine::PoseFrame>& poses);

}  // namespace occsim::app
