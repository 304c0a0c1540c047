#include "body/whole_body.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace occsim::body {

BodyPose hanavan_pose(const BodyModel& model, const Posture& posture) {
  BodyPose pose;
  for (Segment s : all_segments())
    pose[index_of(s)].R_BS = rotation_body_from_segment(posture.direction(s));
  pose[index_of(Segment::lower_torso)].p_BScm_m = model.p_B_root_com_m;
  // A model lists parents before children, so each parent is placed before its child.
  for (const JointModel& j : model.joints) {
    const SegmentPose& parent = pose[index_of(j.parent)];
    SegmentPose& child = pose[index_of(j.child)];
    const Eigen::Vector3d p_B_pivot_m = parent.p_BScm_m + parent.R_BS * j.pivot_in_parent_m;
    const bool is_ankle = j.joint == Joint::r_ankle || j.joint == Joint::l_ankle;
    child.p_BScm_m =
        is_ankle ? Eigen::Vector3d(p_B_pivot_m + parent.R_BS.col(2) * model.foot_com_beyond_ankle_m)
                 : Eigen::Vector3d(p_B_pivot_m - child.R_BS * j.pivot_in_child_m);
  }
  return pose;
}

MassProperties whole_body_mass_properties(const BodyModel& model, const BodyPose& pose) {
  MassProperties mp;
  mp.p_BCm_m.setZero();
  for (const SegmentModel& s : model.segments) {
    mp.mass_kg += s.mass_kg;
    mp.p_BCm_m += s.mass_kg * pose[index_of(s.segment)].p_BScm_m;
  }
  mp.p_BCm_m /= mp.mass_kg;

  mp.I_BCm_B_kg_m2.setZero();
  for (const SegmentModel& s : model.segments) {
    const SegmentPose& sp = pose[index_of(s.segment)];
    const Eigen::Vector3d r = sp.p_BScm_m - mp.p_BCm_m;
    const Eigen::Matrix3d parallel_axis =
        s.mass_kg * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    mp.I_BCm_B_kg_m2 +=
        sp.R_BS * s.principal_inertia_kg_m2.asDiagonal() * sp.R_BS.transpose() + parallel_axis;
  }

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(mp.I_BCm_B_kg_m2);
  mp.principal_moments_kg_m2 = solver.eigenvalues();
  mp.principal_axes_B = solver.eigenvectors();
  if (mp.principal_axes_B.determinant() < 0) mp.principal_axes_B.col(2) *= -1.0;
  return mp;
}

}  // namespace occsim::body
