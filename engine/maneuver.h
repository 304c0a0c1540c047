// Prescribed joint motion: phases in which joints move to target anatomical angles along the
// Smith-Kane function, composed into a maneuver that can be repeated and time-reversed.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "body/segment.h"
#include "engine/gait_cycle.h"

namespace occsim::engine {

// One move of one joint: from wherever the joint is at start_s to the target angles at end_s.
struct MotionPhase {
  body::Joint joint{};
  double start_s = 0;
  double end_s = 0;
  std::array<std::optional<double>, 3> target_rad;  // flexion, abduction, twist; none = hold
};

struct Maneuver {
  std::vector<MotionPhase> phases;  // times within one cycle [0, period]
  int repeat = 1;                   // cycles run back to back
  bool reverse = false;             // run every cycle backwards in time
  double period_s = 0;              // cycle length; 0 means the last phase's end
  bool hold_other_joints = false;   // joints without phases are held at their initial angles
  GaitTable gait;                   // hips, knees and ankles walking (engine/gait_cycle.h)
};

// A problem with a maneuver, naming the phase (index into phases; -1 for the whole maneuver).
struct ManeuverProblem {
  int phase = -1;
  std::string key;      // "start_s", "end_s", "period_s", ...
  std::string message;  // what is wrong and what is allowed
};

// Returns every problem: non-increasing times, overlapping phases of a joint, a period shorter
// than the phases, (for repeat > 1 or reverse) a joint that does not end where it started, and
// a phase of a joint the gait drives.
// initial_angles_rad[j] are the joint angles at t = 0.
std::vector<ManeuverProblem> find_maneuver_problems(
    const Maneuver& m, const std::array<Eigen::Vector3d, body::kJointCount>& initial_angles_rad);

// Anatomical angles and rates (rad, rad/s) a driven joint must follow at one instant.
struct JointTarget {
  Eigen::Vector3d angles_rad;
  Eigen::Vector3d rates_rad_s;
};

// The time functions of every driven joint (immutable once built).
class PrescribedMotion {
 public:
  PrescribedMotion() = default;
  // Builds the motion of a valid maneuver (see find_maneuver_problems).
  PrescribedMotion(const Maneuver& m,
                   const std::array<Eigen::Vector3d, body::kJointCount>& initial_angles_rad);
  // Returns true if the joint follows a time function.
  bool drives(body::Joint j) const { return driven_[body::index_of(j)]; }
  // Returns the angles and rates a driven joint must have at time t (s).
  JointTarget target(body::Joint j, double t_s) const;
  // Returns the cycle length (s).
  double period_s() const { return period_s_; }
  // Returns the time at which the last cycle ends (s).
  double end_s() const { return period_s_ * repeat_; }
  // Returns the gait the hips, knees and ankles walk with, if any.
  const GaitCycle* gait() const { return walks_ ? &gait_ : nullptr; }

 private:
  // Returns the target at time t within one forward cycle.
  JointTarget forward_target(body::Joint j, double t_cycle_s) const;

  std::array<bool, body::kJointCount> driven_{};
  GaitCycle gait_;
  bool walks_ = false;
  std::array<Eigen::Vector3d, body::kJointCount> initial_rad_{};
  // Per joint, its phases in time order with the angles each starts from.
  struct Move {
    double start_s, end_s;
    Eigen::Vector3d from_rad, to_rad;
  };
  std::array<std::vector<Move>, body::kJointCount> moves_;
  double period_s_ = 0;
  int repeat_ = 1;
  bool reverse_ = false;
};

}  // namespace occsim::engine
