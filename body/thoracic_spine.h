// Where a mid-spine accelerometer sits on the body: the centre of the eighth thoracic vertebra
// (T8), where PMHS sled tests mount their mid-spine accelerometer (Forman et al. 2009's
// "mid-spine (T8) resultant 3 ms", the shared biofidelity notes).
//
// Both models' upper torsos begin at T1 (hanavan15's at the shoulder height, the C7/T1 level;
// huston17's at its C7/T1 neck joint). hanavan15's ends at the substernale, the lower edge of the
// breastbone, level with T9 (the xiphisternal joint's vertebral level in anatomy texts);
// huston17's at its thoracolumbar joint, T12/L1. With the vertebrae evenly spaced between, T8's
// centre lies 7/8 (hanavan15) or 7/11 (huston17) of the way down the upper torso. In depth the
// vertebral bodies lie about a quarter of the chest's depth in front of the back: half the
// half depth behind the segment's axis. On the midline.
#pragma once

#include <Eigen/Core>

#include "body/body_model.h"

namespace occsim::body {

// Returns T8's centre in the upper torso's segment frame (m; x forward, z down, origin at the
// centre of mass).
Eigen::Vector3d t8_in_upper_torso_m(const BodyModel& model);

}  // namespace occsim::body
