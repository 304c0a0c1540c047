// Whole-body mass properties of a posed body: centre of gravity, inertia tensor, principal axes.
#pragma once

#include <Eigen/Core>
#include <array>

#include "body/body_model.h"
#include "body/posture.h"

namespace occsim::body {

// Where a segment is in the posed body.
struct SegmentPose {
  Eigen::Matrix3d R_BS;      // rotation from the segment frame S to the body frame B
  Eigen::Vector3d p_BScm_m;  // segment centre of mass in B (origin at the top of the head)
};
using BodyPose = std::array<SegmentPose, kSegmentCount>;

// Returns every segment's pose in B for a posture, by Hanavan's method (SUBROUTINE MODMOM): the
// torso and head fixed, each limb hinged at the end of the previous one.
BodyPose hanavan_pose(const BodyModel& model, const Posture& posture);

struct MassProperties {
  double mass_kg = 0;
  Eigen::Vector3d p_BCm_m;        // whole-body centre of mass in B
  Eigen::Matrix3d I_BCm_B_kg_m2;  // inertia tensor about it, B axes (off-diagonals -sum m x y)
  Eigen::Vector3d principal_moments_kg_m2;  // ascending
  Eigen::Matrix3d principal_axes_B;         // column i: unit axis of moment i in B; det = +1
};

// Returns the whole body's mass properties in a pose: segment inertias rotated into B plus the
// parallel-axis terms, diagonalised by Eigen's self-adjoint eigensolver.
MassProperties whole_body_mass_properties(const BodyModel& model, const BodyPose& pose);

}  // namespace occsim::body
