// The scalar results of a free-space run (a maneuver, swimming) for summary.json: whole-body
// reorientation, momentum drift, centre-of-mass travel and swimming speed. Crash runs report
// their criteria instead (post/crash_report.h).
//
// Reorientation is the base (lower torso) rotation from start to end, R = R0^T R1 in the
// starting base frame, as a rotation vector: yaw about the forward axis x, pitch about the
// lateral axis y, roll about the long axis z (Huston's names in section 15.2: yaw is a
// cartwheel, pitch a somersault, roll a twist), right-handed in SAE axes (x forward, y right,
// z down). A maneuver that ends in its starting shape reorients the whole body by exactly this.
#pragma once

#include <optional>
#include <vector>

#include "channels/summary_value.h"
#include "engine/maneuver.h"
#include "engine/simulation.h"

namespace occsim::engine {

// Returns the maneuver's summary values of a run with prescribed motion `motion`.
std::vector<SummaryValue> maneuver_summary(const RunResult& run, const PrescribedMotion& motion);

// Returns the mean speed (m/s) of the base along `direction_W` over the last full cycles of the
// motion (the later half of the completed cycles, at least one), or nothing if no cycle
// completed within the samples.
std::optional<double> mean_speed_over_last_cycles(const RunStatistics& s,
                                                  const PrescribedMotion& motion,
                                                  const Eigen::Vector3d& direction_W);

}  // namespace occsim::engine
