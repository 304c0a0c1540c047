// states.csv: the pose of every segment at each rendered instant, enough to draw a run again
// without simulating it (occsim render). Columns: time_s, then per segment in Hanavan's order
// <segment>_px_m _py_m _pz_m (centre of mass in W) and <segment>_qw _qx _qy _qz (orientation),
// then per drawn point (the belts' points and the impactor's, engine::PoseFrame) drawn_<i>_px_m
// _py_m _pz_m (W).
#pragma once

#include <string>
#include <vector>

#include "engine/articulation.h"
#include "engine/simulation.h"
#include "scenes/scene.h"

namespace occsim::app {

// Returns the poses as CSV text (links of `a`, written in segment order).
std::string states_csv(const engine::Articulation& a, const std::vector<engine::PoseFrame>& poses);

// Returns the poses of a states.csv for the links of `a` and `drawn_points` drawn points; throws
// scenes::InputError naming the file and line for anything else.
std::vector<engine::PoseFrame> read_states_csv(const std::string& text, const std::string& source,
                                               const engine::Articulation& a,
                                               std::size_t drawn_points);

// Returns how many drawn points the poses of a scene's run carry: its belts' points, then its
// impactor's face and arm.
std::size_t drawn_point_count(const scenes::Scene& scene);

}  // namespace occsim::app
