#include "body/segment.h"

namespace occsim::body {
namespace {

constexpr std::array<std::string_view, kSegmentCount> kSegmentNames = {
    "head",        "upper_torso", "lower_torso", "r_hand",  "l_hand",      "r_upper_arm",
    "l_upper_arm", "r_forearm",   "l_forearm",   "r_thigh", "l_thigh",     "r_shank",
    "l_shank",     "r_foot",      "l_foot",      "neck",    "middle_torso"};

constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "lumbar",  "neck",    "r_shoulder",    "l_shoulder", "r_elbow", "l_elbow",
    "r_wrist", "l_wrist", "r_hip",         "l_hip",      "r_knee",  "l_knee",
    "r_ankle", "l_ankle", "thoracolumbar", "upper_neck"};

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

Joint mirror_of(Joint j) {
  const int i = index_of(j);
  if (i < index_of(Joint::r_shoulder) || i > index_of(Joint::l_ankle)) return j;
  // Right joints have even indices from r_shoulder on; the left twin follows each.
  return static_cast<Joint>(i % 2 == 0 ? i + 1 : i - 1);
}

}  // namespace occsim::body
