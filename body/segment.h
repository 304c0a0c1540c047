// The anatomical segments and joints of occsim's body models, with their names: Hanavan's 15
// segments and 14 joints (hanavan15) and Huston's 17 segments and 16 joints (huston17), which
// add a neck between head and upper torso and a middle torso between upper and lower torso. A
// body::BodyModel lists the ones it has and how they connect (its JointModel parent and child).
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace occsim::body {

// Hanavan's segment numbering minus one (head = segment 1 in the report; even report numbers are
// right-side segments), then Huston's two segments that Hanavan lacks.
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
  neck,          // huston17 only: between the upper torso (C7/T1) and the head (C0/C1)
  middle_torso,  // huston17 only: the lumbar region, between lower and upper torso
};
inline constexpr int kSegmentCount = 17;

// The joints of the articulated bodies, each between a parent and a child segment (the model's
// JointModel says which). The lower torso is the root. Hanavan moves only the limbs; his neck
// (upper torso to head, at T1) and lumbar (lower to upper torso) joints are occsim's addition. In
// huston17, lumbar joins lower and middle torso (L5/S1 side of the lumbar spine), thoracolumbar
// middle and upper torso (T12/L1), neck upper torso and neck (the lower neck, C7/T1) and
// upper_neck neck and head (the occipital condyles, C0/C1).
enum class Joint : int {
  lumbar,
  neck,  // at T1 in both models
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
  thoracolumbar,  // huston17 only
  upper_neck,     // huston17 only
};
inline constexpr int kJointCount = 16;

// Returns the segment's index 0..16 (Hanavan's number minus one for his 15).
constexpr int index_of(Segment s) { return static_cast<int>(s); }
// Returns the joint's index 0..15.
constexpr int index_of(Joint j) { return static_cast<int>(j); }

// Returns every segment of every model, in enum order (a model's own list: BodyModel::segments).
const std::array<Segment, kSegmentCount>& all_segments();
// Returns every joint of every model, in enum order (a model's own list: BodyModel::joints).
const std::array<Joint, kJointCount>& all_joints();

// Returns the segment's snake_case name as used in channels and files (e.g. "r_upper_arm").
std::string_view name_of(Segment s);
// Returns the joint's snake_case name (e.g. "r_knee").
std::string_view name_of(Joint j);
// Returns the segment with this name, or nothing.
std::optional<Segment> segment_named(std::string_view name);

// Returns the joint with this name, or nothing.
std::optional<Joint> joint_named(std::string_view name);

// Returns Hanavan's segment number 1..15 (16, 17 for Huston's neck and middle torso).
constexpr int hanavan_number(Segment s) { return index_of(s) + 1; }
// Returns true for the segments Hanavan lets move (hands, arms, legs, feet), false for the head,
// the neck and the torso segments.
constexpr bool is_movable(Segment s) {
  return index_of(s) >= index_of(Segment::r_hand) && index_of(s) <= index_of(Segment::l_foot);
}
// Returns the same segment on the other side of the body (the head and torso map to themselves).
Segment mirror_of(Segment s);

// Returns the same joint on the other side of the body (the spine joints map to themselves).
Joint mirror_of(Joint j);

}  // namespace occsim::body
