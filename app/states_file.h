// states.csv: the pose of every segment at each rendered instant, enough to draw a run again
// without simulating it (occsim render). Columns: time_s, then per segment in Hanavan's order
// <segment>_px_m _py_m _pz_m (centre of mass in W) and <segment>_qw _qx _qy _qz (orientation),
// then per drawn point (the belts' points and the impactor's, engine::PoseFrame) drawn_<i>_px_m
// _py_m _pz_m (W). A run whose channels are channels.npz writes its states as states.npz, one
// entry per column of the same names (app/channels_npz.h): copied instead of formatted, 0.07 ms
// for frontal_belted's 201 poses instead of 1.3-2.2 ms, which each case of a sweep spent.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/articulation.h"
#include "engine/simulation.h"
#include "scenes/scene.h"

namespace occsim::app {

// Returns the poses as CSV text (links of `a`, written in segment order).
std::string states_csv(const engine::Articulation& a, const std::vector<engine::PoseFrame>& poses);

// Returns the poses as a states.npz archive (links of `a`, written in segment order).
std::string states_npz(const engine::Articulation& a, const std::vector<engine::PoseFrame>& poses);

// Returns the poses of a states.csv for the links of `a` and `drawn_points` drawn points; throws
// scenes::InputError naming the file and line for anything else.
std::vector<engine::PoseFrame> read_states_csv(const std::string& text, const std::string& source,
                                               const engine::Articulation& a,
                                               std::size_t drawn_points);

// Returns the poses of a states.npz as read_states_csv does; throws scenes::InputError naming
// the file, the entry or the row for anything else.
std::vector<engine::PoseFrame> read_states_npz(std::string_view bytes, const std::string& source,
                                               const engine::Articulation& a,
                                               std::size_t drawn_points);

// Returns the path of a run folder's states: states.npz where there is one, else states.csv.
std::string states_path(const std::string& run_dir);

// Returns the poses of a run folder's states (states_path); throws scenes::InputError naming the
// file if it is missing or not occsim's.
std::vector<engine::PoseFrame> read_run_states(const std::string& run_dir,
                                               const engine::Articulation& a,
                                               std::size_t drawn_points);

// Returns how many drawn points the poses of a scene's run carry: its belts' points, then its
// impactor's face and arm.
std::size_t drawn_point_count(const scenes::Scene& scene);

}  // namespace occsim::app
