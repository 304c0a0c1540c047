// The postures of Hanavan's programs: GUIDE's 31 design-guide positions and MODEL's seven North
// American Aviation (N.A.A.) test positions.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/body_model.h"
#include "body/posture.h"

namespace occsim::body {

inline constexpr int kGuidePositionCount = 31;
inline constexpr int kNaaPositionCount = 7;

// Returns design-guide position 1..31 ("guide_N"): position 5(K-1)+KK combines upper-body
// configuration K = 1..6 with lower-body configuration KK = 1..5; 31 is the Mercury position.
Posture guide_posture(int position);

// Returns N.A.A. position 1..7 ("naa_N") for this body: program MODEL sets them in sequence, each
// changing the previous one, and the standing legs converge so that the feet touch.
Posture naa_posture(int position, const BodyModel& model);

// Returns the names of every named posture, guide positions first.
std::vector<std::string> posture_names();

// Returns the named posture for this body, or nothing if the name is unknown.
std::optional<Posture> named_posture(std::string_view name, const BodyModel& model);

}  // namespace occsim::body
