#include "scenes/assembly.h"

#include <Eigen/Geometry>
#include <cmath>

#include "body/hanavan_design.h"
#include "body/named_postures.h"
#include "body/whole_body.h"
#include "engine/fluid_drag_field.h"
#include "engine/joint_angles.h"
#include "engine/joint_drive.h"
#include "engine/passive_joints.h"
#include "engine/uniform_field.h"
#include "scenes/builtin_subjects.h"

namespace occsim::scenes {

AnthropometryFile occupant_anthropometry(const OccupantSpec& o, const std::string& scene_file) {
  if (!o.anthropometry.empty()) return read_anthropometry_file(o.anthropometry_path);
  std::optional<AnthropometryFile> subject = builtin_subject(o.subject);
  if (!subject) {
    std::string names;
    for (const std::string& n : builtin_subject_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError({{scene_file, 0, "occupant.subject",
                       "\"" + o.subject + "\" is not a built-in subject (allowed: " + names +
                           ", or occupant.anthropometry = \"file.toml\")"}});
  }
  return *subject;
}

std::array<Eigen::Vector3d, body::kJointCount> initial_joint_angles_rad(
    const body::BodyModel& model, const OccupantSpec& o) {
  const body::BodyPose pose = body::hanavan_pose(model, *body::named_posture(o.posture, model));
  std::array<Eigen::Vector3d, body::kJointCount> angles;
  for (body::Joint j : body::all_joints()) {
    const int i = body::index_of(j);
    const Eigen::Matrix3d R_PC = pose[body::index_of(body::parent_of(j))].R_BS.transpose() *
                                 pose[body::index_of(body::child_of(j))].R_BS;
    angles[i] =
        o.joint_angles_rad[i] ? *o.joint_angles_rad[i] : engine::anatomical_angles_rad(j, R_PC);
  }
  return angles;
}

Eigen::Matrix3d orientation_from_roll_pitch_yaw(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::unique_ptr<Assembly> assemble(const Scene& scene) {
  auto a = std::make_unique<Assembly>();
  a->model = body::design_body(occupant_anthropometry(scene.occupant, scene.file).anthropometry);
  a->articulation = engine::full_body_articulation(a->model);
  const std::array<Eigen::Vector3d, body::kJointCount> angles =
      initial_joint_angles_rad(a->model, scene.occupant);
  a->pose = engine::initial_pose_from_angles(
      a->articulation, angles, orientation_from_roll_pitch_yaw(scene.occupant.orientation_rad),
      scene.occupant.position_m);
  a->motion = engine::PrescribedMotion(scene.motion, angles);
  a->world = std::make_unique<engine::World>(a->model, a->articulation, a->pose,
                                             scene.sim.time_step_s, scene.sim.colliders);
  if (scene.sim.gravity_mps2 != Eigen::Vector3d::Zero())
    a->elements.push_back(
        std::make_unique<engine::UniformField>(a->articulation, scene.sim.gravity_mps2));
  a->elements.push_back(
      std::make_unique<engine::PassiveJoints>(a->articulation, scene.joints, a->motion));
  a->elements.push_back(
      std::make_unique<engine::JointDrives>(a->articulation, a->motion, scene.sim.time_step_s));
  if (scene.drag.enabled)
    a->elements.push_back(std::make_unique<engine::FluidDragField>(
        a->model, a->articulation, scene.drag.fluid, scene.drag.segments));
  a->settings.duration_s = scene.sim.duration_s;
  a->settings.steps_per_sample =
      static_cast<int>(std::lround(1.0 / (scene.sim.sample_rate_hz * scene.sim.time_step_s)));
  a->settings.channels = scene.output;
  a->settings.limits = scene.sim.limits;
  return a;
}

}  // namespace occsim::scenes
