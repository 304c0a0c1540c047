#include "body/named_postures.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include "body/units.h"

namespace occsim::body {
namespace {

using S = Segment;

// Sets a right segment and its left twin to the same direction.
void both(Posture& p, S right, double elevation_deg, double azimuth_deg) {
  p.set_degrees(right, elevation_deg, azimuth_deg);
  p.set_degrees(mirror_of(right), elevation_deg, azimuth_deg);
}
// Sets a right segment and its left twin to mirrored directions (left elevation negated).
void spread(Posture& p, S right, double elevation_deg) {
  p.set_degrees(right, elevation_deg, 0);
  p.set_degrees(mirror_of(right), -elevation_deg, 0);
}

constexpr std::array<std::string_view, 6> kUpperBody = {
    "arms at attention",
    "arms directly overhead",
    "arms spread in cruciform position",
    "arms extended in front of body",
    "arms bent 90 deg at elbow, forearms in front of body",
    "upper arms at shoulder level, forearms extended in front of body"};
constexpr std::array<std::string_view, 5> kLowerBody = {"standing", "kneeling", "sitting",
                                                        "sitting, legs extended forward",
                                                        "standing, legs at 30 deg"};

// SUBROUTINE EULER of program GUIDE (Appendix H), upper-body configurations K = 1..6.
void apply_upper_body(Posture& p, int k) {
  switch (k) {
    case 1:
      break;
    case 2:
      for (S s : {S::r_hand, S::r_upper_arm, S::r_forearm}) both(p, s, 180, 0);
      break;
    case 3:
      for (S s : {S::r_hand, S::r_upper_arm, S::r_forearm}) spread(p, s, 90);
      break;
    case 4:
      for (S s : {S::r_hand, S::r_upper_arm, S::r_forearm}) both(p, s, 90, 90);
      break;
    case 5:
      for (S s : {S::r_hand, S::r_forearm}) both(p, s, 90, 90);
      break;
    case 6:
      // The listing's "THETA(J-1,J)" is THETA(I-1,J), and its "GO TO 15" is GO TO 18.
      for (S s : {S::r_hand, S::r_forearm}) both(p, s, 90, 90);
      spread(p, S::r_upper_arm, 90);
      break;
    default:
      throw std::invalid_argument("upper-body configuration must be 1..6");
  }
}

// Lower-body configurations KK = 1..5 (label 18 onwards of the same subroutine).
void apply_lower_body(Posture& p, int kk) {
  switch (kk) {
    case 1:
      both(p, S::r_foot, 90, 90);
      break;
    case 2:
      both(p, S::r_shank, 90, -90);  // lower legs point back; the feet keep hanging (0, 0)
      break;
    case 3:
      for (S s : {S::r_thigh, S::r_foot}) both(p, s, 90, 90);
      break;
    case 4:
      for (S s : {S::r_thigh, S::r_shank}) both(p, s, 90, 90);
      both(p, S::r_foot, 180, 0);  // soles forward, toes up
      break;
    case 5:
      for (S s : {S::r_thigh, S::r_shank}) spread(p, s, 30);
      both(p, S::r_foot, 90, 90);
      break;
    default:
      throw std::invalid_argument("lower-body configuration must be 1..5");
  }
}

// The Mercury configuration (K = 7). This copy of GUIDE's listing reads 60 deg for the hands,
// forearms and thighs; program MODEL's listing reads 80 deg, and only 80 deg gives Appendix D's
// 100 deg back-thigh and 112 deg thigh-leg angles with the lower legs at 12 deg: the 6 is an
// OCR misreading of 8.
void apply_mercury(Posture& p) {
  for (S s : {S::r_hand, S::r_forearm, S::r_thigh}) both(p, s, 80, 90);
  both(p, S::r_shank, 12, 90);
  both(p, S::r_foot, 90, 90);
}

// SUBROUTINE EULER of program MODEL (Appendix E): step k changes the posture left by step k-1.
void apply_naa_step(Posture& p, int k, const BodyModel& model) {
  switch (k) {
    case 1: {
      // Standing: legs converge from the hip hinges so that the feet meet on the midline,
      // THETA = -atan((H(10,2) - R(14)) / (DELSH + SL(10) + SL(12) + R(14))).
      const Anthropometry& a = model.anthropometry;
      const double delsh_m = a.sitting_height_m - (a.stature_m - a.trochanteric_height_m);
      const double hip_y_m = model.joint(Joint::r_hip).pivot_in_parent_m.y();
      const double foot_r_m = std::get<Frustum>(model.segment(S::r_foot).solid).proximal_radius_m;
      const double leg_m = delsh_m + axial_length_m(model.segment(S::r_thigh).solid) +
                           axial_length_m(model.segment(S::r_shank).solid);
      const double tilt_deg =
          units::degrees_from_radians(std::atan((hip_y_m - foot_r_m) / (leg_m + foot_r_m)));
      spread(p, S::r_thigh, -tilt_deg);
      spread(p, S::r_shank, -tilt_deg);
      both(p, S::r_foot, 90, 90);
      break;
    }
    case 2:
      apply_upper_body(p, 2);  // arms over head, as GUIDE's configuration 2
      break;
    case 3:
      for (S s : {S::r_hand, S::r_upper_arm, S::r_forearm}) spread(p, s, 135);
      for (S s : {S::r_thigh, S::r_shank}) {
        p.set_degrees(s, 30, 0);
        p.set_degrees(mirror_of(s), 30, 180);
      }
      break;
    case 4:
      for (S s : {S::r_hand, S::r_forearm, S::r_thigh}) both(p, s, 90, 90);
      for (S s : {S::r_upper_arm, S::r_shank}) both(p, s, 0, 0);
      break;
    case 5:
      for (S s : {S::r_hand, S::r_forearm}) both(p, s, 0, 0);
      break;
    case 6:
      for (S s : {S::r_hand, S::r_forearm}) both(p, s, 90, 90);
      both(p, S::r_thigh, 145, 90);
      break;
    case 7:
      for (S s : {S::r_hand, S::r_forearm, S::r_thigh}) both(p, s, 80, 90);
      both(p, S::r_shank, 12, 90);
      break;
    default:
      throw std::invalid_argument("N.A.A. position must be 1..7");
  }
}

constexpr std::array<std::string_view, kNaaPositionCount> kNaaDescriptions = {
    "standing, arms at the sides, feet together",
    "standing, arms over head",
    "spread eagle: arms at 45 deg and legs at 30 deg to the z axis",
    "sitting: upper legs and forearms parallel to x, upper arms and lower legs parallel to z",
    "sitting, forearms down",
    "sitting, thighs elevated",
    "Mercury configuration: 100 deg back-thigh angle, 112 deg thigh-leg angle"};

}  // namespace

Posture guide_posture(int position) {
  if (position < 1 || position > kGuidePositionCount)
    throw std::invalid_argument("design-guide position must be 1..31");
  Posture p;
  p.name = "guide_" + std::to_string(position);
  if (position == kGuidePositionCount) {
    p.description = "Mercury configuration";
    apply_mercury(p);
    return p;
  }
  const int k = (position - 1) / 5 + 1;
  const int kk = (position - 1) % 5 + 1;
  p.description = std::string(kUpperBody[k - 1]) + "; " + std::string(kLowerBody[kk - 1]);
  apply_upper_body(p, k);
  apply_lower_body(p, kk);
  return p;
}

Posture naa_posture(int position, const BodyModel& model) {
  if (position < 1 || position > kNaaPositionCount)
    throw std::invalid_argument("N.A.A. position must be 1..7");
  Posture p;
  for (int k = 1; k <= position; ++k) apply_naa_step(p, k, model);
  p.name = "naa_" + std::to_string(position);
  p.description = std::string(kNaaDescriptions[position - 1]);
  return p;
}

std::vector<std::string> posture_names() {
  std::vector<std::string> names;
  for (int i = 1; i <= kGuidePositionCount; ++i) names.push_back("guide_" + std::to_string(i));
  for (int i = 1; i <= kNaaPositionCount; ++i) names.push_back("naa_" + std::to_string(i));
  return names;
}

std::optional<Posture> named_posture(std::string_view name, const BodyModel& model) {
  for (int i = 1; i <= kGuidePositionCount; ++i)
    if (name == "guide_" + std::to_string(i)) return guide_posture(i);
  for (int i = 1; i <= kNaaPositionCount; ++i)
    if (name == "naa_" + std::to_string(i)) return naa_posture(i, model);
  return std::nullopt;
}

}  // namespace occsim::body
