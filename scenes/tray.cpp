#include "scenes/tray.h"

#include <cmath>

#include "body/named_postures.h"
#include "body/whole_body.h"

namespace occsim::scenes {

std::optional<TrayProblem> scene_tray_problem(const Scene& scene, const body::BodyModel& model) {
  const OccupantSpec& o = scene.occupant;
  if (!(o.tray_kg > 0)) return std::nullopt;
  TrayProblem p;
  p.arm = body::right_arm(model);
  p.arm.mass_kg[2] -= o.tray_kg;  // the hand's own mass: the tray is the load
  const body::Joint joints[] = {body::Joint::r_shoulder, body::Joint::r_elbow,
                                body::Joint::r_wrist};
  for (int i = 0; i < 3; ++i) {
    const engine::AxisResistance& flexion = scene.joints[body::index_of(joints[i])].axes[0];
    p.limits.min_flexion_rad[i] = flexion.min_rad;
    p.limits.max_flexion_rad[i] = flexion.max_rad;
    p.limits.strength_Nm[i] = o.arm_strength_Nm[i];
  }
  // Standing, B's origin at the vertex and z down: the shoulder's depth below the vertex less
  // the eyes'.
  const body::BodyPose pose = body::hanavan_pose(model, body::guide_posture(1));
  const body::JointModel& shoulder = model.joint(body::Joint::r_shoulder);
  const body::SegmentPose& torso = pose[body::index_of(shoulder.parent)];
  const double shoulder_z_m = (torso.p_BScm_m + torso.R_BS * shoulder.pivot_in_parent_m).z();
  const double eye_z_m = (1 - kEyeHeightPerStature) * model.anthropometry.stature_m;
  p.load_kg = o.tray_kg;
  p.gravity_mps2 = scene.sim.gravity_mps2.norm();
  p.height_m = shoulder_z_m - eye_z_m;
  return p;
}

std::optional<body::TrayPosture> scene_tray_posture(const Scene& scene,
                                                    const body::BodyModel& model) {
  const std::optional<TrayProblem> p = scene_tray_problem(scene, model);
  if (!p) return std::nullopt;
  return body::best_tray_posture(p->arm, p->limits, p->load_kg, p->gravity_mps2, p->height_m,
                                 p->reach_m);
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
