#include "body/segment.h"

namespace occsim::body {
namespace {

constexpr std::array<std::string_view, kSegmentCount> kSegmentNames = {
    "head",        "upper_torso", "lower_torso", "r_hand",    "l_hand",
    "r_upper_arm", "l_upper_arm", "r_forearm",   "l_forearm", "r_thigh",
    "l_thigh",     "r_shank",     "l_shank",     "r_foot",    "l_foot"};

constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "lumbar",  "neck",  "r_shoulder", "l_shoulder", "r_elbow", "l_elbow", "r_wrist",
    "l_wrist", "r_hip", "l_hip",      "r_knee",     "l_knee",  "r_ankle", "l_ankle"};

struct JointEnds {
  Segment parent;
  Segment child;
};
constexpr std::array<JointEnds, kJointCount> kJointEnds = {{
    {Segment::lower_torso, Segment::upper_torso},
    {Segment::upper_torso, Segment::head},
    {Segment::upper_torso, Segment::r_upper_arm},
    {Segment::upper_torso, Segment::l_upper_arm},
    {Segment::r_upper_arm, Segment::r_forearm},
    {Segment::l_upper_arm, Segment::l_forearm},
    {Segment::r_forearm, Segment::r_hand},
    {Segment::l_forearm, Segment::l_hand},
    {Segment::lower_torso, Segment::r_thigh},
    {Segment::lower_torso, Segment::l_thigh},
    {Segment::r_thigh, Segment::r_shank},
    {Segment::l_thigh, Segment::l_shank},
    {Segment::r_shank, Segment::r_foot},
    {Segment::l_shank, Segment::l_foot},
}};

template <typename E, std::size_t N>
std::array<E, N> enumerate() {
  std::array<E, N> all{};
  for (std::size_t i = 0; i < N; ++i) all[i] = static_cast<E>(i);
  return all;
}

}  // namespace

const std::array<Segment, kSegmentCount>& all_segments() {
  static const auto all = enumerate<Segment, kSegmentCount>();
  return all;
}

const std::array<Joint, kJointCount>& all_joints() {
  static const auto all = enumerate<Joint, kJointCount>();
  return all;
}

std::string_view name_of(Segment s) { return kSegmentNames[index_of(s)]; }
std::string_view name_of(Joint j) { return kJointNames[index_of(j)]; }

std::optional<Segment> segment_named(std::string_view name) {
  for (Segment s : all_segments())
    if (name_of(s) == name) return s;
  return std::nullopt;
}

std::optional<Joint> joint_named(std::string_view name) {
  for (Joint j : all_joints())
    if (name_of(j) == name) return j;
  return std::nullopt;
}

Segment mirror_of(Segment s) {
  if (!is_movable(s)) return s;
  const int i = index_of(s);
  // Right segments have odd indices (even Hanavan numbers); the left twin follows each.
  return static_cast<Segment>(i % 2 == 1 ? i + 1 : i - 1);
}

Segment parent_of(Joint j) { return kJointEnds[index_of(j)].parent; }
Segment child_of(Joint j) { return kJointEnds[index_of(j)].child; }

}  // namespace occsim::body
