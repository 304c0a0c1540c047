// The immutable articulated body computed once from a subject's anthropometry (like MuJoCo's
// mjModel): segments with their solids and mass properties, and the joints between them.
//
// Frames: the body frame B is Hanavan's body axes, origin at the top of the head, x forward,
// y to the right, z down (the SAE J211 occupant axes). Each segment frame S has its origin at
// the segment's centre of mass and its axes on the segment's principal axes: z along the long
// axis, pointing away from the torso for limbs and down for the head and torso; in the standing
// reference posture (Hanavan's elevation = azimuth = 0) every S is parallel to B.
#pragma once

#include <Eigen/Core>
#include <array>

#include "body/anthropometry.h"
#include "body/segment.h"
#include "body/solids.h"

namespace occsim::body {

struct SegmentModel {
  Segment segment{};
  Solid solid;  // shape, centred on the centre of mass, in S
  double mass_kg = 0;
  Eigen::Vector3d principal_inertia_kg_m2;  // about the centre of mass, along S's x, y, z
  double specific_gravity = 0;              // density / water density (Hanavan Table III)
  double com_from_proximal_end_m = 0;       // Hanavan's Y: from the top (R) end along z
};

struct JointModel {
  Joint joint{};
  Eigen::Vector3d pivot_in_parent_m;  // joint centre, in the parent segment frame
  Eigen::Vector3d pivot_in_child_m;   // joint centre, in the child segment frame
};

struct BodyModel {
  Anthropometry anthropometry;  // the subject it was designed from (SI)
  std::array<SegmentModel, kSegmentCount> segments;
  std::array<JointModel, kJointCount> joints;
  double mass_kg = 0;              // sum of segment masses (= anthropometry.body_mass_kg)
  Eigen::Vector3d p_B_root_com_m;  // lower torso centre of mass in B (Hanavan never moves it)
  // Hanavan puts the foot's centre of mass on the lower leg's axis, SPHYH/2 beyond the ankle
  // (his hinge point of the foot, YY(14) = 0); his posture method places it there.
  double foot_com_beyond_ankle_m = 0;
  // Hanavan's X of the centre of gravity is measured from the back plane: B's origin is
  // 2.144323 in + .1521804 WAISD in front of it (his least-squares fit, program MODMOM).
  double back_plane_to_body_axis_m = 0;

  // Returns the segment's model.
  const SegmentModel& segment(Segment s) const { return segments[index_of(s)]; }
  // Returns the joint's model.
  const JointModel& joint(Joint j) const { return joints[index_of(j)]; }
};

}  // namespace occsim::body
