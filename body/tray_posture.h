// Huston's waitron and tray (Principles of Biomechanics, 15.9.3): the arm posture that carries a
// tray with the least uncomfortable load sharing.
//
// Planar, in the sagittal plane: the upper arm (1), forearm (2) and hand (3) at angles theta_i
// above the forward horizontal, the tray's load L on the palm (at the hand's centre of mass).
// Static balance (Huston's eq. 15.18-15.20, L at r3 instead of l3):
//   M3 = (m3 g + L) r3 cos theta3
//   M2 = M3 + m2 g r2 cos theta2 + (m3 g + L) l2 cos theta2
//   M1 = M2 + m1 g r1 cos theta1 + (m2 g + m3 g + L) l1 cos theta1
// with l_i joint to joint and r_i joint to centre of mass, and the tray at height h above the
// shoulder (eq. 15.21, h = 0 there): l1 sin theta1 + l2 sin theta2 + r3 sin theta3 = h, and at
// least a reach c ahead of it, l1 cos theta1 + l2 cos theta2 + r3 cos theta3 >= c (Huston's
// equations alone fold the hand back against the face, where no tray fits).
// Huston shares the load at uniform muscle stress, M_i = k A_i. occsim minimises the largest
// joint moment over that joint's strength, max_i |M_i| / S_i, over the postures that meet the
// height inside the joints' ranges: a minimax optimum equalises the ratios it can move, which is
// Huston's criterion with A_i the strengths. Joint flexion angles (docs/conventions.md): the
// shoulder theta1 + 90 deg, the elbow theta2 - theta1, the wrist theta3 - theta2.
#pragma once

#include <array>
#include <optional>

#include "body/body_model.h"

namespace occsim::body {

// One arm's segments for the problem, SI.
struct TrayArm {
  std::array<double, 3> mass_kg{};           // upper arm, forearm, hand
  std::array<double, 3> length_m{};          // joint to joint (the hand's: wrist to its centre)
  std::array<double, 3> com_from_joint_m{};  // proximal joint to the centre of mass
};

// Maximal static joint moments (N m) and flexion ranges (rad) of shoulder, elbow, wrist.
struct ArmLimits {
  std::array<double, 3> strength_Nm{};
  std::array<double, 3> min_flexion_rad{};
  std::array<double, 3> max_flexion_rad{};
};

struct TrayPosture {
  std::array<double, 3> theta_rad{};    // segment angles above the horizontal
  std::array<double, 3> flexion_rad{};  // shoulder, elbow, wrist flexion
  std::array<double, 3> moment_Nm{};    // M1, M2, M3 (positive: holding the arm up)
  double stress_ratio = 0;              // max |M_i| / S_i
};

// Returns the right arm of the model (the left is its mirror image).
TrayArm right_arm(const BodyModel& model);

// Returns the posture for segment angles theta (rad), with its moments and stress ratio.
TrayPosture tray_posture_at(const TrayArm& arm, const ArmLimits& limits, double load_kg,
                            double gravity_mps2, const std::array<double, 3>& theta_rad);

// Returns the posture that minimises the stress ratio with the tray's load `load_kg` at
// `height_m` above the shoulder joint and at least `reach_m` ahead of it, or nothing if no
// posture inside the ranges reaches it.
std::optional<TrayPosture> best_tray_posture(const TrayArm& arm, const ArmLimits& limits,
                                             double load_kg, double gravity_mps2, double height_m,
                                             double reach_m);

}  // namespace occsim::body
