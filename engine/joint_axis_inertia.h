// The moment of inertia a joint's resistance drives about each of its anatomical axes, for the
// limits of explicit integration (c dt / I, k dt^2 / I): the smaller of the parent's and the
// child's moments of inertia about that axis through the joint centre, in the joint's zero pose,
// I = u^T I_cm u + m (|r|^2 - (u . r)^2) (parallel axes), r from the segment's centre of mass to
// the joint centre. The limits give each joint half (damping) or a quarter (stiffness) of what a
// segment can take, since a segment between two joints feels both; a terminal child (a hand, a
// foot) feels this joint alone, so its inertia counts twice.
#pragma once

#include "body/body_model.h"

namespace occsim::engine {

// Explicit viscous torque c w on a segment of inertia I is stable while c dt / I < 2, and an
// explicit spring k while k dt^2 / I < 4; a segment between two joints sees both, so each joint
// may use half of the first, a quarter of the second (of the inertia this returns).
inline constexpr double kDampingStabilityLimit = 1.0;    // c dt / I
inline constexpr double kStiffnessStabilityLimit = 1.0;  // k dt^2 / I

// Returns the smaller segment inertia (kg m^2, a terminal child's doubled) about anatomical axis
// `axis` (kFlexion, kAbduction, kTwist) of joint j through the joint centre.
double joint_axis_inertia_kg_m2(const body::BodyModel& model, body::Joint j, int axis);

}  // namespace occsim::engine
