// Joint drives that make joints follow a prescribed motion: a stiff, critically damped servo
// on the rotation error, with the target's angular velocity fed forward.
//
// Gains per axis: K = I w^2 and D = 2 I w, with I the smaller of the child's and the parent's own
// principal inertia about its centre of mass on that axis (the servo's reaction turns the parent:
// huston17's light neck between the head and the chest) and w = kDriveStepFraction / dt. A
// segment's own inertia is the smallest any mode of the chain can present to the servo (a
// segment held between two driven joints turns about its own centre of mass), so explicit
// integration stays stable: the damping such a
// segment sees is at most 2 * 2 w dt = 0.8 < 2 and its stiffness frequency 1.4 w dt < 2. Heavier
// modes (the whole arm about the shoulder) are followed more softly; the tracking error is about
// the target's angular acceleration over their frequency squared, 1e-4 rad for a Smith-Kane
// move of 90 degrees in 1 s. Drive torques are internal: they change no momentum of the body.
#pragma once

#include <vector>

#include "engine/articulation.h"
#include "engine/force_element.h"
#include "engine/maneuver.h"

namespace occsim::engine {

// The servo's bandwidth times the time step.
inline constexpr double kDriveStepFraction = 0.2;

class JointDrives : public ForceElement {
 public:
  // Drives every joint of `a` that `motion` drives, for integration with time step dt.
  JointDrives(const Articulation& a, const PrescribedMotion& motion, double time_step_s);
  // Adds each driven joint's servo torque toward its target at state.time_s.
  void add_loads(const BodyState& state, Loads& loads) override;

 private:
  struct Drive {
    int link;
    body::Joint joint;
    Eigen::Vector3d stiffness_Nm_per_rad;
    Eigen::Vector3d damping_Nms_per_rad;
  };
  const PrescribedMotion& motion_;
  std::vector<Drive> drives_;
};

}  // namespace occsim::engine
