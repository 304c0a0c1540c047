// Named belt routing points on the torso's Hanavan solids: where a shoulder belt crosses the
// shoulder and the lower chest, and where a lap belt lies across the pelvis.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "body/body_model.h"

namespace occsim::scenes {

struct BeltLandmark {
  body::Segment segment;    // the segment it lies on
  Eigen::Vector3d point_m;  // on the solid's surface, in the segment frame
};

// Returns the landmark of this name on the model's solids, or nothing for an unknown name:
//   right_shoulder, left_shoulder: the top of the upper torso, halfway out and a little forward
//     (the belt over the clavicle);
//   sternum: the front of the upper torso on the midline, 45 % of the way down (mid-sternum,
//     where a diagonal belt crosses it and chest deflection is measured);
//   chest_right, chest_left: the front of the upper torso, 45 % of its half breadth to the side,
//     70 % of the way down (the diagonal belt over the lower sternum and ribs);
//   pelvis_right, pelvis_left: the front of the lower torso, 75 % of its half breadth to the
//     side, 70 % of the way down (the lap belt over the anterior superior iliac spines).
std::optional<BeltLandmark> belt_landmark(const body::BodyModel& model, const std::string& name);

}  // namespace occsim::scenes
