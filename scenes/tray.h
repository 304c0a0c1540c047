// The waiter's tray (occupant.tray_kg): Huston's waitron problem (body/tray_posture.h) for the
// occupant's right arm, standing, with the tray held level at eye height. Eye height is 0.938 of
// stature above the soles: Huston's Table A.1.1, eye height over stature, 0.934-0.946 for his
// six subjects; and at least kTrayReach_m ahead of the shoulder. The arm's flexion ranges are the
// scene's joints'; the strengths are occupant.arm_strength_Nm (docs/scenes.md gives the defaults'
// reasoning).
#pragma once

#include <optional>
#include <vector>

#include "body/body_model.h"
#include "body/tray_posture.h"
#include "channels/summary_value.h"
#include "scenes/scene.h"

namespace occsim::scenes {

inline constexpr double kEyeHeightPerStature = 0.938;
// The tray's centre at least this far ahead of the shoulder: half a 0.4 m tray, so that its near
// edge clears the face (the head's front lies about 0.1 m ahead of the shoulder joints).
inline constexpr double kTrayReach_m = 0.2;

// Huston's waitron problem as the scene poses it: the right arm without the tray, its ranges and
// strengths, the tray's load, gravity, the eye height above the shoulder and the reach.
struct TrayProblem {
  body::TrayArm arm;
  body::ArmLimits limits;
  double load_kg = 0;
  double gravity_mps2 = 0;
  double height_m = 0;  // eye level above the shoulder joint, standing
  double reach_m = kTrayReach_m;
};

// Returns the scene's tray problem (the model carries the tray on its right hand), or nothing if
// the scene has no tray.
std::optional<TrayProblem> scene_tray_problem(const Scene& scene, const body::BodyModel& model);

// Returns the best posture for the scene's tray, or nothing if the scene has no tray or no
// posture in the ranges reaches eye height.
std::optional<body::TrayPosture> scene_tray_posture(const Scene& scene,
                                                    const body::BodyModel& model);

// Returns the tray's summary values: tray_{shoulder,elbow,wrist}_flexion_deg, tray_{shoulder,
// elbow,wrist}_moment_Nm and tray_stress_ratio (the largest moment over its joint's strength).
std::vector<SummaryValue> tray_summary(const body::TrayPosture& posture);

}  // namespace occsim::scenes
