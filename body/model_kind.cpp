#include "body/model_kind.h"

#include <string>

namespace occsim::body {

std::string_view name_of(ModelKind kind) {
  return kind == ModelKind::huston17 ? "huston17" : "hanavan15";
}

std::optional<ModelKind> model_named(std::string_view name) {
  for (ModelKind k : {ModelKind::hanavan15, ModelKind::huston17})
    if (name_of(k) == name) return k;
  return std::nullopt;
}

std::string_view model_names() { return "hanavan15, huston17"; }

const std::vector<Segment>& segments_of(ModelKind kind) {
  static const std::vector<Segment> hanavan = [] {
    std::vector<Segment> s;
    for (Segment x : all_segments())
      if (x != Segment::neck && x != Segment::middle_torso) s.push_back(x);
    return s;
  }();
  static const std::vector<Segment> huston(all_segments().begin(), all_segments().end());
  return kind == ModelKind::huston17 ? huston : hanavan;
}

const std::vector<Joint>& joints_of(ModelKind kind) {
  using J = Joint;
  static const std::vector<Joint> hanavan = {
      J::lumbar,  J::neck,  J::r_shoulder, J::l_shoulder, J::r_elbow, J::l_elbow, J::r_wrist,
      J::l_wrist, J::r_hip, J::l_hip,      J::r_knee,     J::l_knee,  J::r_ankle, J::l_ankle};
  static const std::vector<Joint> huston = {
      J::lumbar,  J::thoracolumbar, J::neck,    J::upper_neck, J::r_shoulder, J::l_shoulder,
      J::r_elbow, J::l_elbow,       J::r_wrist, J::l_wrist,    J::r_hip,      J::l_hip,
      J::r_knee,  J::l_knee,        J::r_ankle, J::l_ankle};
  return kind == ModelKind::huston17 ? huston : hanavan;
}

std::string joint_names_of(ModelKind kind) {
  std::string list;
  for (Joint j : joints_of(kind)) list += (list.empty() ? "" : ", ") + std::string(name_of(j));
  return list;
}

}  // namespace occsim::body
