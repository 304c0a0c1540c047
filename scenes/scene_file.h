// Scene files: TOML with the sections scene, occupant, sim, joints, motion, drag and output
// (docs/scenes.md). Every key has a default; unknown keys are errors.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenes/input_error.h"
#include "scenes/scene.h"

namespace occsim::scenes {

// Returns the scene in `toml_text`, read from `source` (a path: relative anthropometry paths are
// resolved against its folder), with the `overrides` ("dotted.key=value", as given to --set)
// applied first. Throws InputError listing every problem with file, line, key and allowed range.
Scene parse_scene(std::string_view toml_text, const std::string& source,
                  const std::vector<std::string>& overrides);

// Returns the scene file at `path` with the overrides applied; throws InputError as parse_scene
// and if the file cannot be read.
Scene read_scene_file(const std::string& path, const std::vector<std::string>& overrides);

// Returns the model's default joint resistance (assets/joints/resistance.toml and, for huston17,
// joints/huston17_spine.toml over it; compiled in), as set for the built-in p50's body.
const std::array<engine::JointResistance, body::kJointCount>& default_joint_resistance(
    body::ModelKind model = body::ModelKind::hanavan15);
// Returns the mass (kg) of the body the default joint resistance was set for: the built-in p50
// (hanavan15), whose figures the defaults' reasoning uses; other bodies get them scaled to their
// mass (engine::scaled_joint_resistance).
double default_joint_resistance_mass_kg();

}  // namespace occsim::scenes
