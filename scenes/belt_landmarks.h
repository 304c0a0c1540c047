// Named belt routing points on the torso's Hanavan solids: where a shoulder belt crosses the
// shoulder and the lower chest, and where a lap belt lies across the pelvis.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/body_model.h"

namespace occsim::scenes {

struct BeltLandmark {
  body::Segment segment;    // the segment it lies on
  Eigen::Vector3d point_m;  // on the solid's surface, in the segment frame
  // Where webbing there may ride to across the body (on the surface, segment frame; none for
  // points that stay), and a landmark on that track to report the webbing against.
  std::optional<Eigen::Vector3d> track_end_m{};
  double mark_m = 0;   // its distance from point_m along the track
  std::string mark{};  // its name, "" for none
};

// Returns the landmark of this name on the model's solids, or nothing for an unknown name:
//   right_shoulder, left_shoulder: the top of the upper torso, halfway out and a little forward
//     (the belt over the clavicle); webbing there may roll in toward the neck, to 15 % out;
//   sternum: the front of the upper torso on the midline, 45 % of the way down (mid-sternum,
//     where a diagonal belt crosses it and chest deflection is measured);
//   lower_sternum: the front of the upper torso on the midline, 70 % of the way down (the level
//     of chest_right and chest_left: a lower-thorax impactor's target);
//   chest_right, chest_left: the front of the upper torso, 45 % of its half breadth to the side,
//     70 % of the way down (the diagonal belt over the lower sternum and ribs);
//   pelvis_right, pelvis_left: the front of the lower torso, 75 % of its half breadth to the
//     side, 70 % of the way down (the lap belt low on the pelvis, below the anterior superior
//     iliac spines); webbing there may ride up the front to 15 % of the way down (the abdomen),
//     past the ASIS at 50 % (the mark "asis": a lap belt above it has submarined).
std::optional<BeltLandmark> belt_landmark(const body::BodyModel& model, const std::string& name);

// Returns the names of every landmark belt_landmark knows, in the order above: what a [[belt]]
// `through` entry may name with `at`.
const std::vector<std::string>& belt_landmark_names();
// Returns the names of the landmarks on the front of the upper torso (sternum, lower_sternum,
// chest_right, chest_left), the thorax the [chest] law describes: an [impactor]'s targets.
const std::vector<std::string_view>& thorax_front_landmark_names();

}  // namespace occsim::scenes
