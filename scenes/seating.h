// Seating an occupant before the run (placement = "seat" or "cushion"): the posed body is moved
// onto the seat cushion and against the seat back, and its legs are posed so that the heels rest
// on a floor and the soles against a toe pan. Positions come from forward kinematics of the posed
// articulation (engine/initial_pose.h); the body then settles under gravity in the run.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "body/body_model.h"
#include "engine/articulation.h"
#include "engine/body_state.h"
#include "engine/contact.h"
#include "engine/joint_resistance.h"

namespace occsim::scenes {

// Returns the translation (W, m) that puts a body in state s on the seat: its lower torso and
// thighs gap_m above the cushion's plane and its torsos gap_m in front of the back's plane,
// moving only in x and z.
Eigen::Vector3d seat_placement_shift_m(const body::BodyModel& model, const engine::Articulation& a,
                                       const engine::BodyState& s,
                                       const engine::ContactFace& cushion,
                                       const engine::ContactFace& back, double gap_m);

// Returns the translation (W, m) along the cushion's normal that puts the lower torso and thighs
// of a body in state s gap_m above the cushion.
Eigen::Vector3d cushion_placement_shift_m(const body::BodyModel& model,
                                          const engine::Articulation& a, const engine::BodyState& s,
                                          const engine::ContactFace& cushion, double gap_m);

// Where the feet rest: the face under the heels and the face the soles lean on (either may be
// absent), with the gap left to each.
struct FootRests {
  std::optional<engine::ContactFace> heel;
  std::optional<engine::ContactFace> sole;
  double gap_m = 0.002;
};

// Returns the joint angles (rad) with each knee's and ankle's flexion chosen, within their ranges
// of motion, so that the foot rests rests.gap_m from the nearer of the two rests (the knee on the
// extended side of the shank's lowest swing; that lowest swing if they are out of reach: a long
// leg's heel lands on the toe pan, a short one's on the floor) and its toes rests.gap_m from
// rests.sole, pressing into neither (the ankle nearest to its posed angle; the posed angle if
// the face is out of reach); the base's pose is R_W_base, p_W_base_m. Every other angle is kept.
std::array<Eigen::Vector3d, body::kJointCount> rest_feet(
    const body::BodyModel& model, const engine::Articulation& a,
    std::array<Eigen::Vector3d, body::kJointCount> angles, const Eigen::Matrix3d& R_W_base,
    const Eigen::Vector3d& p_W_base_m,
    const std::array<engine::JointResistance, body::kJointCount>& ranges, const FootRests& rests);

}  // namespace occsim::scenes
