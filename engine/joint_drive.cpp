#include "engine/joint_drive.h"

#include "engine/joint_angles.h"
#include "engine/so3.h"

namespace occsim::engine {

JointDrives::JointDrives(const Articulation& a, const PrescribedMotion& motion, double time_step_s)
    : motion_(motion) {
  const double w = kDriveStepFraction / time_step_s;
  for (std::size_t k = 1; k < a.links.size(); ++k) {
    const body::Joint j = *a.links[k].joint;
    if (!motion.drives(j)) continue;
    // The lighter of the two segments, axis by axis: the drive's reaction turns the parent.
    const Eigen::Vector3d inertia = a.links[k].principal_inertia_kg_m2.cwiseMin(
        a.links[static_cast<std::size_t>(a.links[k].parent)].principal_inertia_kg_m2);
    drives_.push_back({static_cast<int>(k), j, inertia * w * w, inertia * 2 * w});
  }
}

void JointDrives::add_loads(const BodyState& state, Loads& loads) {
  for (const Drive& d : drives_) {
    const JointTarget target = motion_.target(d.joint, state.time_s);
    const Eigen::Matrix3d P = anatomical_from_joint_coordinates(d.joint);
    const Eigen::Vector3d q_target = P.transpose() * target.angles_rad;
    const Eigen::Matrix3d R_target =
        zero_rotation(d.joint) * rotation_from_joint_coordinates(q_target);
    const JointState& js = state.joints[d.link];
    // Rotation from the actual child frame to the target one, and the target's angular
    // velocity expressed in the actual child frame.
    const Eigen::Matrix3d R_error = js.R_PC.transpose() * R_target;
    const Eigen::Vector3d w_target =
        R_error * (joint_velocity_map(q_target) * (P.transpose() * target.rates_rad_s));
    loads.joint_torque_C_Nm[d.link] +=
        d.stiffness_Nm_per_rad.cwiseProduct(rotation_vector(R_error)) +
        d.damping_Nms_per_rad.cwiseProduct(w_target - js.w_PC_in_child_rad_s);
  }
}

}  // namespace occsim::engine
