// occsim's passive joint moments against the published curves its defaults follow: Anderson's
// double exponentials (Anderson 1999, as used by open predictive-gait codes; the shared
// biofidelity notes' table), fitted to relaxed-muscle passive moments of the hip, knee, ankle
// and lumbar spine:
//   tau(q) = K1 exp(K2 (q - th2)) + K3 exp(K4 (q - th1))   (q rad, tau N m),
// in Anderson's signs (hip flexion +, knee flexion -, ankle dorsiflexion +, lumbar extension +),
// mapped onto occsim's anatomical angle a = s q and its moment M = s tau (s = -1 for the knee and
// the lumbar spine's flexion). occsim's side is its joint resistance at rest
// (engine/joint_resistance.h: elastic moment about the neutral plus the stops, no damping), the
// other two axes at zero.
//
// And the seated hip: Riener and Edrich's passive hip moment coupled to the knee (J. Biomech.
// 32:539, 1999; the notes' formula, degrees and N m, flexion positive),
//   M(H, K) = exp(1.4655 - 0.0034 K - 0.0750 H) - exp(1.3403 - 0.0226 K + 0.0305 H) + 8.072,
// at a 90-degree knee (K = 90), a seated occupant's; it crosses zero at H = 91.2 degrees. occsim's
// side is its hip with that angle as the elastic neutral, as a seated scene's initial pose makes
// it (occupant.neutral = "initial"); the axis is named "flexion_seated".
//
// Each curve is compared by its onset angles: where, going away from its neutral (zero, or the
// seated hip's 91.2 degrees) along the axis, the resisting moment first reaches
// kOnsetMoment_Nm, at either end. Anderson's exponentials explode past the walking ranges they
// were fitted to, so curves are kept where |tau| <= kSpanMoment_Nm.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "body/segment.h"
#include "engine/joint_resistance.h"

namespace occsim::app {

constexpr double kOnsetMoment_Nm = 10;  // a moment a relaxed subject notices: Riener and
                                        // Edrich's mid-range moments are 2-10 N m
constexpr double kSpanMoment_Nm = 100;  // past it Anderson's fits are extrapolations

struct PassiveMomentCurve {
  std::string joint;  // occsim's joint name (the right side; the left mirrors it)
  std::string axis;   // flexion, abduction, twist; flexion_seated (the hip at a 90-degree knee)
  std::string source;                                      // the published curve's
  double neutral_deg = 0;                                  // where the onsets are measured from
  std::vector<double> angle_deg, occsim_Nm, published_Nm;  // occsim's signs
  // Onset angles (deg) at the low and the high end: where the moment first reaches
  // +kOnsetMoment_Nm below the neutral and -kOnsetMoment_Nm above it (NaN: not within 180 deg).
  std::array<double, 2> occsim_onset_deg, published_onset_deg;
};

// Returns the curves of every joint axis Anderson fitted and of the seated hip, from the joints'
// `resistance` (indexed by body::Joint).
std::vector<PassiveMomentCurve> passive_moment_curves(
    const std::array<engine::JointResistance, body::kJointCount>& resistance);

// Writes DIR/joint_moments.csv (joint, axis, angle_deg, occsim_Nm, published_Nm) and
// DIR/joint_moment_onsets.csv (joint, axis, end, occsim_deg, published_deg, source), creating
// DIR.
void write_passive_moments(const std::string& dir, const std::vector<PassiveMomentCurve>& curves);

}  // namespace occsim::app
