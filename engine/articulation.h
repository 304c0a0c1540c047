// A tree of body segments joined by spherical joints, described without Bullet: which segment
// each link carries, its parent and where the joint centre is in both segment frames.
//
// A joint may also slide: its centre, where the child turns, then moves in the parent's frame
// from pivot_in_parent_m along some of the parent's axes x, y, z, by the slide
// JointState::slide_P_m, which the force Loads::joint_slide_force_P_N along those axes drives
// (the neck's cervical column, compliant along the upper torso's axis, under the law of
// engine/joint_slides.h). The World carries each such axis as a Bullet prismatic joint before
// the spherical one (world.h).
//
// Rest pose: every segment frame is parallel to the base frame (Hanavan's reference posture,
// all angles zero). Link frames are the segments' centres of mass and principal axes.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "body/body_model.h"
#include "engine/body_state.h"

namespace occsim::engine {

struct Link {
  body::Segment segment{};
  int parent = -1;                    // index into Articulation::links; -1 for the base
  std::optional<body::Joint> joint;   // the joint to the parent; none for the base
  Eigen::Vector3d pivot_in_parent_m;  // joint centre in the parent segment frame
  Eigen::Vector3d pivot_in_child_m;   // joint centre in this segment's frame
  double mass_kg = 0;
  Eigen::Vector3d principal_inertia_kg_m2;  // about the centre of mass, segment axes
  std::array<bool, 3> slides{};  // the joint centre slides along the parent's x, y, z (above)
  // Returns true if the joint slides along any axis.
  bool slides_at_all() const { return slides[0] || slides[1] || slides[2]; }
};

struct Articulation {
  std::vector<Link> links;  // links[0] is the base; parents come before children
  bool fixed_base = false;  // the base is welded to the world

  // Returns the index of the link carrying segment s, or -1 if the articulation lacks it.
  int link_of(body::Segment s) const;
  // Returns the index of the link whose joint to its parent is j, or -1.
  int link_of(body::Joint j) const;
};

// Returns the centre of link k's joint to its parent in state s, in W (m).
Eigen::Vector3d joint_centre_W_m(const Articulation& a, const BodyState& s, int k);

// Returns the whole body: the lower torso as the floating base and one link per joint, in the
// model's joint order (parents before children).
Articulation full_body_articulation(const body::BodyModel& model);

// Returns an articulation of one free segment (for tests of what acts on a single segment).
Articulation single_segment_articulation(const body::BodyModel& model, body::Segment s);

// Returns a two-segment articulation for one joint: the joint's parent segment as a base welded
// to the world, the child segment hanging from it (for tests of a single joint).
Articulation single_joint_articulation(const body::BodyModel& model, body::Joint joint);

}  // namespace occsim::engine
