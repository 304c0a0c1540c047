#include "scenes/tray.h"

#include <cmath>

#include "body/named_postures.h"
#include "body/whole_body.h"

namespace occsim::scenes {

std::optional<body::TrayPosture> scene_tray_posture(const Scene& scene,
                                                    const body::BodyModel& model) {
  const OccupantSpec& o = scene.occupant;
  if (!(o.tray_kg > 0)) return std::nullopt;
  body::TrayArm arm = body::right_arm(model);
  arm.mass_kg[2] -= o.tray_kg;  // the hand's own mass: the tray is the load
  body::ArmLimits limits;
  const body::Joint joints[] = {body::Joint::r_shoulder, body::Joint::r_elbow,
                                body::Joint::r_wrist};
  for (int i = 0; i < 3; ++i) {
    const engine::AxisResistance& flexion = scene.joints[body::index_of(joints[i])].axes[0];
    limits.min_flexion_rad[i] = flexion.min_rad;
    limits.max_flexion_rad[i] = flexion.max_rad;
    limits.strength_Nm[i] = o.arm_strength_Nm[i];
  }
  // Standing, B's origin at the vertex and z down: the shoulder's depth below the vertex less
  // the eyes'.
  const body::BodyPose pose = body::hanavan_pose(model, body::guide_posture(1));
  const body::JointModel& shoulder = model.joint(body::Joint::r_shoulder);
  const body::SegmentPose& torso = pose[body::index_of(shoulder.parent)];
  const double shoulder_z_m = (torso.p_BScm_m + torso.R_BS * shoulder.pivot_in_parent_m).z();
  const double eye_z_m = (1 - kEyeHeightPerStature) * model.anthropometry.stature_m;
  return body::best_tray_posture(arm, limits, o.tray_kg, scene.sim.gravity_mps2.norm(),
                                 shoulder_z_m - eye_z_m, kTrayReach_m);
}

std::vector<SummaryValue> tray_summary(const body::TrayPosture& p) {
  constexpr double kDegPerRad = 180.0 / M_PI;
  return {{"tray_shoulder_flexion_deg", p.flexion_rad[0] * kDegPerRad},
          {"tray_elbow_flexion_deg", p.flexion_rad[1] * kDegPerRad},
          {"tray_wrist_flexion_deg", p.flexion_rad[2] * kDegPerRad},
          {"tray_shoulder_moment_Nm", p.moment_Nm[0]},
          {"tray_elbow_moment_Nm", p.moment_Nm[1]},
          {"tray_wrist_moment_Nm", p.moment_Nm[2]},
          {"tray_stress_ratio", p.stress_ratio}};
}

}  // namespace occsim::scenes
