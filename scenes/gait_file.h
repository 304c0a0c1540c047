// The [gait] section of a scene file: a walking stride's joint angles from a CSV table
// (engine/gait_cycle.h), `table` = percent,hip_flexion_deg,knee_flexion_deg,
// ankle_dorsiflexion_deg (the right leg, heel strike at 0 %, rows below 100 %), `stride_s` the
// stride's time, `toe_off_percent` where each foot's stance ends, `floor` the [[surface]] the
// walker walks on (engine/walk_plan.h: the floor's reaction follows from the motion).
#pragma once

#include <toml++/toml.h>

#include <string>

#include "engine/gait_cycle.h"
#include "scenes/scene.h"
#include "scenes/toml_reader.h"

namespace occsim::scenes {

// Reads [gait] into `out` (the file as written and resolved) and `table` (stride_s 0: no gait).
void read_gait(TomlReader& in, const toml::table& t, const std::string& scene_file,
               GaitFileSpec& out, engine::GaitTable& table);

}  // namespace occsim::scenes
