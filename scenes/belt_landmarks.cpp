#include "scenes/belt_landmarks.h"

#include <cmath>

namespace occsim::scenes {
namespace {

// Every landmark, in belt_landmark's order, and whether it lies on the front of the thorax.
struct LandmarkName {
  const char* name;
  bool thorax_front;
};
constexpr LandmarkName kLandmarks[] = {{"right_shoulder", false}, {"left_shoulder", false},
                                       {"sternum", true},         {"lower_sternum", true},
                                       {"chest_right", true},     {"chest_left", true},
                                       {"pelvis_right", false},   {"pelvis_left", false}};

// A point on the side surface of an elliptical cylinder: lateral fraction f of the half breadth
// (signed, + right), height fraction h from the top (0) to the bottom (1).
Eigen::Vector3d on_front(const body::EllipticalCylinder& c, double f, double h) {
  return {c.semi_axis_x_m * std::sqrt(1 - f * f), f * c.semi_axis_y_m, (h - 0.5) * c.length_m};
}

}  // namespace

std::optional<BeltLandmark> belt_landmark(const body::BodyModel& model, const std::string& name) {
  const auto& upper =
      std::get<body::EllipticalCylinder>(model.segment(body::Segment::upper_torso).solid);
  const auto& lower =
      std::get<body::EllipticalCylinder>(model.segment(body::Segment::lower_torso).solid);
  const double side = name.find("right") != std::string::npos ? 1.0 : -1.0;
  if (name == "right_shoulder" || name == "left_shoulder") {
    const auto top = [&](double out) {
      return Eigen::Vector3d(0.3 * upper.semi_axis_x_m, side * out * upper.semi_axis_y_m,
                             -0.5 * upper.length_m);
    };
    return BeltLandmark{body::Segment::upper_torso, top(0.5), top(0.15), 0, ""};
  }
  if (name == "sternum")
    return BeltLandmark{body::Segment::upper_torso, on_front(upper, 0.0, 0.45)};
  if (name == "lower_sternum")
    return BeltLandmark{body::Segment::upper_torso, on_front(upper, 0.0, 0.7)};
  if (name == "chest_right" || name == "chest_left")
    return BeltLandmark{body::Segment::upper_torso, on_front(upper, side * 0.45, 0.7)};
  if (name == "pelvis_right" || name == "pelvis_left")
    return BeltLandmark{body::Segment::lower_torso, on_front(lower, side * 0.75, 0.7),
                        on_front(lower, side * 0.75, 0.15), (0.7 - 0.5) * lower.length_m, "asis"};
  return std::nullopt;
}

const std::vector<std::string>& belt_landmark_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const LandmarkName& l : kLandmarks) all.emplace_back(l.name);
    return all;
  }();
  return names;
}

const std::vector<std::string_view>& thorax_front_landmark_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> front;
    for (const LandmarkName& l : kLandmarks)
      if (l.thorax_front) front.emplace_back(l.name);
    return front;
  }();
  return names;
}

}  // namespace occsim::scenes
