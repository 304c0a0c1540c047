// states.csv: the pose of every segment at each rendered instant, enough to draw a run again
// without simulating it (occsim render). Columns: time_s, then per segment in Hanavan's order
// <segment>_px_m _py_m _pz_m (centre of mass in W) and <segment>_qw _qx _qy _qz (orientation).
#pragma once

#include <string>
#include <vector>

#include "engine/articulation.h"
#include "engine/simulation.h"

namespace occsim::app {

// Returns the poses as CSV text (links of `a`, written in segment order).
std::string states_csv(const engine::Articulation& a, const std::vector<engine::PoseFrame>& poses);

// Returns the poses of a states.csv for the links of `a`; throws scenes::InputError naming the
// file and line for anything else.
std::vector<engine::PoseFrame> read_states_csv(const std::string& text, const std::string& source,
                                               const engine::Articulation& a);

}  // namespace occsim::app
