// The vehicle sections of a scene file: [pulse], [t1_motion], [impactor], [settle], [[column]],
// [[grip]], [[surface]] and [[mesh]].
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "scenes/scene.h"
#include "scenes/toml_reader.h"

namespace occsim::scenes {

// Reads [pulse] (a table file is resolved against the scene file's folder and read).
void read_pulse(TomlReader& in, const toml::table& t, const std::string& scene_file,
                PulseFileSpec& out);

// Reads [t1_motion] (a table file is resolved against the scene file's folder and read).
void read_t1_motion(TomlReader& in, const toml::table& t, const std::string& scene_file,
                    T1MotionFileSpec& out);

// Reads [impactor].
void read_impactor(TomlReader& in, const toml::table& t, ImpactorFileSpec& out);

// Reads [settle].
void read_settle(TomlReader& in, const toml::table& t, SettleSpec& out);

// Reads the [[column]] array of tables (absent: no collapsing columns), before the surfaces.
void read_columns(TomlReader& in, const toml::node* array, Scene& out);

// Reads the [[grip]] array of tables (absent: no hand holds the wheel).
void read_grips(TomlReader& in, const toml::node* array, Scene& out);

// Reads the [[surface]] array of tables (absent: no surfaces).
void read_surfaces(TomlReader& in, const toml::node* array, Scene& out);

// Reads the [[mesh]] array of tables (absent: no meshes); files are resolved against the scene.
void read_meshes(TomlReader& in, const toml::node* array, const std::string& scene_file,
                 const std::vector<SurfaceSpec>& surfaces, std::vector<MeshSpec>& out);

// Returns the front face of a surface of the scene file (unit normal with the tilt applied,
// in-plane axis, half sizes), in W.
engine::ContactFace front_face(const SurfaceSpec& s);

// Returns the engine's contact surface for a surface of the scene file: its front face, or the
// six faces of a closed box when depth_m > 0.
engine::ContactSurface contact_surface(const SurfaceSpec& s);

// Returns a surface of the scene where the run has it: the seat's cushion and back
// (occupant.seat_cushion, occupant.seat_back) moved along x by occupant.seat_track_m.
SurfaceSpec surface_on_track(const Scene& scene, const SurfaceSpec& s);

}  // namespace occsim::scenes
