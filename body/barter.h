// Barter's (1957) regressions of segment weight on body weight, as used by Hanavan (Eq. 1a-1g).
#pragma once

namespace occsim::body {

// Segment-group masses in kilograms after Hanavan's proportional correction, which scales every
// regression so that they sum exactly to the body mass. Limb groups are for both sides together.
struct BarterMasses {
  double head_neck_trunk_kg = 0;  // HNT
  double upper_arms_kg = 0;       // BUA
  double forearms_kg = 0;         // BFO
  double hands_kg = 0;            // BH
  double upper_legs_kg = 0;       // BUL
  double lower_legs_kg = 0;       // BLL
  double feet_kg = 0;             // BF
};

// Returns Barter's segment-group masses for a body of this mass, corrected to sum to it.
BarterMasses barter_masses(double body_mass_kg);

// Returns the body mass below which some regression gives a non-positive weight (upper arms,
// .08 W - 2.9 lb, vanish at W = 36.25 lb), in kilograms.
double barter_minimum_body_mass_kg();

// Hanavan's head weight fraction: SW(1) = .079 W (Eq. 2e), not corrected.
inline constexpr double kHeadMassFraction = 0.079;

}  // namespace occsim::body
