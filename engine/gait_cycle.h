// A prescribed walking gait: the sagittal hip, knee and ankle flexion of the right leg over one
// stride as functions of the stride's fraction f (heel strike at f = 0), c(f), the left leg the
// same half a stride later, c(f + 1/2). Between the table's rows each angle follows a periodic
// cubic spline (engine/periodic_spline.h): continuous angular accelerations, which the joint
// servos must produce. A run starts from the initial posture q0 at rest and blends into the
// gait over the first stride,
//   q(t) = q0 + r(t / T) (c(t / T) - q0),   r = the Smith-Kane rise from 0 to 1 (eq. 15.5),
// T the stride time, so that the legs start with zero rate and acceleration; from t = T on the
// legs follow the table. Twist keeps its initial angle, and so does abduction, but for the
// sideways sway: where the table carries one, u(f) (the lower torso's shift to the right over the
// stride, engine/walk_plan.h), the lower torso moves by r(t / T) u(t / T) and the hips tilt both
// legs back under it, the feet staying where they stand:
//   right hip abduction q0 - atan(u / L), left hip abduction q0 + atan(u / L),
// L the standing leg's length from hip joint to sole (docs/conventions.md: abduction takes a
// foot away from the midline).
#pragma once

#include <array>
#include <vector>

#include "body/segment.h"
#include "engine/periodic_spline.h"

namespace occsim::engine {

// One stride's table: rows at stride fractions in [0, 1), angles in rad.
struct GaitTable {
  std::vector<double> fraction;
  std::vector<double> hip_rad, knee_rad, ankle_rad;  // flexion (docs/conventions.md signs)
  double stride_s = 0;                               // 0: no gait
  double toe_off_fraction = 0.6;  // each foot's stance: [0, toe_off) of its stride
  // The sideways sway: the lower torso's shift (m, W y: to the right) at the fractions k / n of
  // the stride (none: no sway), and the legs' length from hip joint to sole that turns it into
  // hip abduction.
  std::vector<double> sway_m;
  double leg_length_m = 1;
};

// Returns true if the joint is one a gait drives (hips, knees, ankles).
bool is_gait_joint(body::Joint j);

class GaitCycle {
 public:
  GaitCycle() = default;
  // Fits the table's splines (at least three rows, stride_s > 0).
  explicit GaitCycle(const GaitTable& table);
  // Returns the flexion (rad) and its rate (rad/s) that leg joint j follows at time t (s), the
  // run's start blended from the initial flexion q0 (rad); q0 before t = 0.
  std::array<double, 2> flexion(body::Joint j, double t_s, double q0_rad) const;
  // Returns the hip abduction (rad) and its rate (rad/s) that hip j follows at t, from its
  // initial abduction q0 (rad): q0 without sway.
  std::array<double, 2> abduction(body::Joint j, double t_s, double q0_rad) const;
  // Returns the lower torso's sideways shift (m, W y) and its rate (m/s) at t.
  std::array<double, 2> sway(double t_s) const;
  // Returns the stride time (s).
  double stride_s() const { return stride_s_; }

 private:
  // Returns the blend r(t / T) and its rate.
  std::array<double, 2> blend(double t_s) const;
  std::array<PeriodicSpline, 3> curves_;  // hip, knee, ankle over the fraction
  PeriodicSpline sway_;                   // over the fraction, if sways_
  bool sways_ = false;
  double leg_length_m_ = 1;
  double stride_s_ = 0;
};

}  // namespace occsim::engine
