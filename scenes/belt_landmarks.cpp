#include "scenes/belt_landmarks.h"

#include <cmath>

namespace occsim::scenes {
namespace {

// The torso's two solids, where every landmark lies.
struct Torso {
  const body::EllipticalCylinder& upper;
  const body::EllipticalCylinder& lower;
};

// A point on the side surface of an elliptical cylinder: lateral fraction f of the half breadth
// (signed, + right), height fraction h from the top (0) to the bottom (1).
Eigen::Vector3d on_front(const body::EllipticalCylinder& c, double f, double h) {
  return {c.semi_axis_x_m * std::sqrt(1 - f * f), f * c.semi_axis_y_m, (h - 0.5) * c.length_m};
}

// The shoulder on the side `side` (+1 right, -1 left): the top of the upper torso, half way out,
// a little forward; its webbing may roll in to 15 % out.
BeltLandmark shoulder(const Torso& t, double side) {
  const auto top = [&](double out) {
    return Eigen::Vector3d(0.3 * t.upper.semi_axis_x_m, side * out * t.upper.semi_axis_y_m,
                           -0.5 * t.upper.length_m);
  };
  return {body::Segment::upper_torso, top(0.5), top(0.15), 0, ""};
}

// The lower ribs on the side `side`: the upper torso's front, 45 % out, 70 % down.
BeltLandmark chest(const Torso& t, double side) {
  return {body::Segment::upper_torso, on_front(t.upper, side * 0.45, 0.7)};
}

// The pelvis on the side `side`: the lower torso's front, 75 % out, 70 % down; its webbing may
// ride up to 15 % down, past the ASIS at 50 %.
BeltLandmark pelvis(const Torso& t, double side) {
  return {body::Segment::lower_torso, on_front(t.lower, side * 0.75, 0.7),
          on_front(t.lower, side * 0.75, 0.15), (0.7 - 0.5) * t.lower.length_m, "asis"};
}

// Every landmark, in belt_landmark's order: its name, whether it lies on the front of the
// thorax, and where it is.
struct LandmarkEntry {
  const char* name;
  bool thorax_front;
  BeltLandmark (*at)(const Torso&);
};
const LandmarkEntry kLandmarks[] = {
    {"right_shoulder", false, [](const Torso& t) { return shoulder(t, 1); }},
    {"left_shoulder", false, [](const Torso& t) { return shoulder(t, -1); }},
    {"sternum", true,
     [](const Torso& t) {
       return BeltLandmark{body::Segment::upper_torso, on_front(t.upper, 0.0, 0.45)};
     }},
    {"lower_sternum", true,
     [](const Torso& t) {
       return BeltLandmark{body::Segment::upper_torso, on_front(t.upper, 0.0, 0.7)};
     }},
    {"chest_right", true, [](const Torso& t) { return chest(t, 1); }},
    {"chest_left", true, [](const Torso& t) { return chest(t, -1); }},
    {"pelvis_right", false, [](const Torso& t) { return pelvis(t, 1); }},
    {"pelvis_left", false, [](const Torso& t) { return pelvis(t, -1); }}};

}  // namespace

std::optional<BeltLandmark> belt_landmark(const body::BodyModel& model, const std::string& name) {
  for (const LandmarkEntry& l : kLandmarks)
    if (name == l.name)
      return l.at(
          {std::get<body::EllipticalCylinder>(model.segment(body::Segment::upper_torso).solid),
           std::get<body::EllipticalCylinder>(model.segment(body::Segment::lower_torso).solid)});
  return std::nullopt;
}

const std::vector<std::string>& belt_landmark_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const LandmarkEntry& l : kLandmarks) all.emplace_back(l.name);
    return all;
  }();
  return names;
}

const std::vector<std::string_view>& thorax_front_landmark_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> front;
    for (const LandmarkEntry& l : kLandmarks)
      if (l.thorax_front) front.emplace_back(l.name);
    return front;
  }();
  return names;
}

}  // namespace occsim::scenes
