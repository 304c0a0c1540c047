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
#include <vector>

#include "body/anthropometry.h"
#include "body/model_kind.h"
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

// Returns the model of segment s as a uniform solid of this mass: its inertia, specific gravity
// and centre of mass from the solid.
SegmentModel uniform_segment(Segment s, const Solid& solid, double mass_kg);

struct BodyModel;
// Adds a load carried by segment s (kg) as a point mass at its centre of mass: the segment's
// mass grows, its inertia about its centre of mass does not, and its specific gravity stays the
// tissue's (the load is not tissue). Design time only.
void add_segment_load(BodyModel& model, Segment s, double load_kg);

struct JointModel {
  Joint joint{};
  Segment parent{};                   // the segment on the root side
  Segment child{};                    // the segment the joint moves
  Eigen::Vector3d pivot_in_parent_m;  // joint centre, in the parent segment frame
  Eigen::Vector3d pivot_in_child_m;   // joint centre, in the child segment frame
};

struct BodyModel {
  ModelKind kind = ModelKind::hanavan15;
  // The Hanavan dimensions it was designed from (SI): the subject's own for hanavan15; for
  // huston17 the stature-and-mass subject whose proportions shape its cross-sections.
  Anthropometry anthropometry;
  std::vector<SegmentModel> segments;  // the model's segments, in enum (Hanavan's) order
  std::vector<JointModel> joints;      // the model's joints, parents before children
  double mass_kg = 0;                  // sum of segment masses (= anthropometry.body_mass_kg)
  Eigen::Vector3d p_B_root_com_m;  // lower torso centre of mass in B (Hanavan never moves it)
  // Hanavan puts the foot's centre of mass on the lower leg's axis, SPHYH/2 beyond the ankle
  // (his hinge point of the foot, YY(14) = 0); his posture method places it there.
  double foot_com_beyond_ankle_m = 0;
  // Hanavan's X of the centre of gravity is measured from the back plane: B's origin is
  // 2.144323 in + .1521804 WAISD in front of it (his least-squares fit, program MODMOM).
  double back_plane_to_body_axis_m = 0;

  // Returns the segment's model; throws std::out_of_range if the model lacks it.
  const SegmentModel& segment(Segment s) const;
  // Returns the joint's model; throws std::out_of_range if the model lacks it.
  const JointModel& joint(Joint j) const;
  // Returns true if no joint has s as its parent (a hand, a foot; hanavan15's head).
  bool is_terminal(Segment s) const;

  // Adds or replaces a segment (design time only).
  void set(const SegmentModel& s);
  // Adds or replaces a joint (design time only); joints are kept in the order first set.
  void set(const JointModel& j);

 private:
  std::array<int, kSegmentCount> segment_slot = filled(-1);  // index into segments, -1: absent
  std::array<int, kJointCount> joint_slot =
      filled<kJointCount>(-1);  // index into joints, -1: absent
  template <int N = kSegmentCount>
  static constexpr std::array<int, N> filled(int v) {
    std::array<int, N> a{};
    for (int& x : a) x = v;
    return a;
  }
};

}  // namespace occsim::body
