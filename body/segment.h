// Hanavan's 15 segments and the 14 joints that connect them, with their names.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace occsim::body {

// Hanavan's segment numbering minus one (head = segment 1 in the report). Even report numbers
// are right-side segments.
enum class Segment : int {
  head,
  upper_torso,
  lower_torso,
  r_hand,
  l_hand,
  r_upper_arm,
  l_upper_arm,
  r_forearm,
  l_forearm,
  r_thigh,
  l_thigh,
  r_shank,
  l_shank,
  r_foot,
  l_foot,
};
inline constexpr int kSegmentCount = 15;

// The joints of the articulated body, each between a parent and a child segment. The lower torso
// is the root; Hanavan moves only the limbs, the neck and lumbar joints are occsim's addition.
enum class Joint : int {
  lumbar,
  neck,
  r_shoulder,
  l_shoulder,
  r_elbow,
  l_elbow,
  r_wrist,
  l_wrist,
  r_hip,
  l_hip,
  r_knee,
  l_knee,
  r_ankle,
  l_ankle,
};
inline constexpr int kJointCount = 14;

// Returns the segment's index 0..14 (Hanavan's number minus one).
constexpr int index_of(Segment s) { return static_cast<int>(s); }
// Returns the joint's index 0..13.
constexpr int index_of(Joint j) { return static_cast<int>(j); }

// Returns every segment in Hanavan's order.
const std::array<Segment, kSegmentCount>& all_segments();
// Returns every joint, parents before children (lumbar first).
const std::array<Joint, kJointCount>& all_joints();

// Returns the segment's snake_case name as used in channels and files (e.g. "r_upper_arm").
std::string_view name_of(Segment s);
// Returns the joint's snake_case name (e.g. "r_knee").
std::string_view name_of(Joint j);
// Returns the segment with this name, or nothing.
std::optional<Segment> segment_named(std::string_view name);

// Returns the joint with this name, or nothing.
std::optional<Joint> joint_named(std::string_view name);

// Returns Hanavan's segment number 1..15.
constexpr int hanavan_number(Segment s) { return index_of(s) + 1; }
// Returns true for the segments Hanavan lets move (hands, arms, legs, feet), false for the head
// and the two torso segments.
constexpr bool is_movable(Segment s) { return index_of(s) >= index_of(Segment::r_hand); }
// Returns the same segment on the other side of the body (the head and torso map to themselves).
Segment mirror_of(Segment s);

// Returns the segment on the root side of the joint.
Segment parent_of(Joint j);
// Returns the segment the joint moves.
Segment child_of(Joint j);

}  // namespace occsim::body
