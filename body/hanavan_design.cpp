#include "body/hanavan_design.h"

#include <cmath>
#include <sstream>

#include "body/barter.h"
#include "body/units.h"

namespace occsim::body {
namespace {

using Eigen::Vector3d;
using units::kPi;

// Dempster's densities of the lower and upper torso, 1.01 and .92 (Hanavan Eq. 3g): the torso
// mass is split between the two cylinders in proportion to volume times density.
constexpr double kLowerToUpperTorsoDensityRatio = 1.01 / 0.92;
// Back plane to body axis, Hanavan's fit X = 2.144323 in + .1521804 WAISD (program MODMOM).
constexpr double kBackPlaneOffset_in = 2.144323;
constexpr double kBackPlanePerWaistDepth = 0.1521804;

double radius_from_circumference(double circumference_m) { return circumference_m / (2.0 * kPi); }

// Returns the left twin of a right-side joint pivot (mirror in the sagittal plane).
Vector3d mirrored(const Vector3d& p) { return {p.x(), 0.0 - p.y(), p.z()}; }

void design_segments(const Anthropometry& a, BodyModel& model) {
  const BarterMasses barter = barter_masses(a.body_mass_kg);
  auto set = [&model](Segment s, const Solid& solid, double mass_kg) {
    model.set(uniform_segment(s, solid, mass_kg));
    if (is_movable(s)) model.set(uniform_segment(mirror_of(s), solid, mass_kg));
  };

  // Head: ellipsoid of revolution, vertical semi-axis R = (STAT - SHLDH)/2, RR = HEADC/2pi (Eq. 2).
  const double head_mass_kg = kHeadMassFraction * a.body_mass_kg;
  const double head_rr_m = radius_from_circumference(a.head_circumference_m);
  set(Segment::head, Ellipsoid{head_rr_m, head_rr_m, 0.5 * (a.stature_m - a.shoulder_height_m)},
      head_mass_kg);

  // Torso: two elliptical cylinders (Eq. 3, 4), breadth along y, depth along x.
  const EllipticalCylinder upper{0.25 * (a.chest_depth_m + a.waist_depth_m),
                                 0.5 * a.chest_breadth_m,
                                 a.shoulder_height_m - a.substernale_height_m};
  const EllipticalCylinder lower{0.25 * (a.waist_depth_m + a.buttock_depth_m),
                                 0.5 * a.hip_breadth_m,
                                 a.sitting_height_m - (a.stature_m - a.substernale_height_m)};
  const double torso_mass_kg = barter.head_neck_trunk_kg - head_mass_kg;
  const double upper_density =
      torso_mass_kg / (volume_m3(upper) + kLowerToUpperTorsoDensityRatio * volume_m3(lower));
  const double upper_mass_kg = upper_density * volume_m3(upper);
  set(Segment::upper_torso, upper, upper_mass_kg);
  set(Segment::lower_torso, lower, torso_mass_kg - upper_mass_kg);

  // Limbs (Eq. 5-10); each regression covers both sides.
  set(Segment::r_hand, Sphere{radius_from_circumference(a.fist_circumference_m)},
      0.5 * barter.hands_kg);
  set(Segment::r_upper_arm,
      Frustum{radius_from_circumference(a.axillary_arm_circumference_m),
              radius_from_circumference(a.elbow_circumference_m), a.upper_arm_length_m},
      0.5 * barter.upper_arms_kg);
  set(Segment::r_forearm,
      Frustum{radius_from_circumference(a.elbow_circumference_m),
              radius_from_circumference(a.wrist_circumference_m), a.forearm_length_m},
      0.5 * barter.forearms_kg);
  set(Segment::r_thigh,
      Frustum{radius_from_circumference(a.thigh_circumference_m),
              radius_from_circumference(a.knee_circumference_m),
              a.stature_m - a.sitting_height_m - a.tibiale_height_m},
      0.5 * barter.upper_legs_kg);
  set(Segment::r_shank,
      Frustum{radius_from_circumference(a.knee_circumference_m),
              radius_from_circumference(a.ankle_circumference_m),
              a.tibiale_height_m - a.sphyrion_height_m},
      0.5 * barter.lower_legs_kg);
  const double heel_radius_m = 0.5 * a.sphyrion_height_m;
  set(Segment::r_foot,
      Frustum{heel_radius_m,
              frustum_radius_ratio_for_centroid(kHanavanFootCentroidFraction) * heel_radius_m,
              a.foot_length_m},
      0.5 * barter.feet_kg);
}

// Joint centres from Hanavan's hinge points and sockets (Chapter II, SUBROUTINE DESIGN). The neck
// and lumbar joints, which Hanavan does not have, sit on the midline at the head/upper-torso and
// upper/lower-torso boundaries.
void design_joints(const Anthropometry& a, BodyModel& model) {
  auto length = [&model](Segment s) { return axial_length_m(model.segment(s).solid); };
  auto com_depth = [&model](Segment s) { return model.segment(s).com_from_proximal_end_m; };
  auto proximal_radius = [&model](Segment s) {
    return std::get<Frustum>(model.segment(s).solid).proximal_radius_m;
  };
  auto set = [&model](Joint j, Segment parent, Segment child, const Vector3d& in_parent,
                      const Vector3d& in_child) {
    model.set(JointModel{j, parent, child, in_parent, in_child});
  };
  auto set_pair = [&set](Joint right, Segment parent, Segment child, const Vector3d& in_parent,
                         const Vector3d& in_child) {
    set(right, parent, child, in_parent, in_child);
    set(mirror_of(right), mirror_of(parent), mirror_of(child), mirrored(in_parent),
        mirrored(in_child));
  };
  const double upper_torso_m = length(Segment::upper_torso);
  const double lower_torso_m = length(Segment::lower_torso);

  set(Joint::lumbar, Segment::lower_torso, Segment::upper_torso, {0, 0, -0.5 * lower_torso_m},
      {0, 0, 0.5 * upper_torso_m});
  set(Joint::neck, Segment::upper_torso, Segment::head, {0, 0, -0.5 * upper_torso_m},
      {0, 0, 0.5 * length(Segment::head)});

  // Shoulder socket: R(6) below the top and R(6) outside the side of the upper torso; the upper
  // arm's hinge is R(6) below its top end (YY(6) = Y(6) - R(6)).
  const double r6 = proximal_radius(Segment::r_upper_arm);
  set_pair(Joint::r_shoulder, Segment::upper_torso, Segment::r_upper_arm,
           {0, 0.5 * a.chest_breadth_m + r6, r6 - 0.5 * upper_torso_m},
           {0, 0, -(com_depth(Segment::r_upper_arm) - r6)});
  set_pair(Joint::r_elbow, Segment::r_upper_arm, Segment::r_forearm,
           {0, 0, length(Segment::r_upper_arm) - com_depth(Segment::r_upper_arm)},
           {0, 0, -com_depth(Segment::r_forearm)});
  set_pair(Joint::r_wrist, Segment::r_forearm, Segment::r_hand,
           {0, 0, length(Segment::r_forearm) - com_depth(Segment::r_forearm)},
           {0, 0, -com_depth(Segment::r_hand)});

  // Hip socket: DELSH = SITH - (STAT - TROCH) above the lower end of the lower torso and R(10)
  // inside its side; the thigh's hinge is DELSH above its top end (YY(10) = Y(10) + DELSH).
  const double delsh_m = a.sitting_height_m - (a.stature_m - a.trochanteric_height_m);
  const double r10 = proximal_radius(Segment::r_thigh);
  set_pair(Joint::r_hip, Segment::lower_torso, Segment::r_thigh,
           {0, 0.5 * a.hip_breadth_m - r10, 0.5 * lower_torso_m - delsh_m},
           {0, 0, -(com_depth(Segment::r_thigh) + delsh_m)});
  set_pair(Joint::r_knee, Segment::r_thigh, Segment::r_shank,
           {0, 0, length(Segment::r_thigh) - com_depth(Segment::r_thigh)},
           {0, 0, -com_depth(Segment::r_shank)});
  // Ankle: at the lower end of the lower leg. The foot's centre of mass is SPHYH/2 below it in
  // the standing posture, where both feet have elevation = azimuth = 90 deg and so both foot
  // frames have y pointing up: the foot-side pivot is the same for both sides, not mirrored.
  const Vector3d ankle_in_foot{0, model.foot_com_beyond_ankle_m, 0};
  const Vector3d ankle_in_shank{0, 0, length(Segment::r_shank) - com_depth(Segment::r_shank)};
  set(Joint::r_ankle, Segment::r_shank, Segment::r_foot, ankle_in_shank, ankle_in_foot);
  set(Joint::l_ankle, Segment::l_shank, Segment::l_foot, ankle_in_shank, ankle_in_foot);
}

std::string describe(const Vector3d& v) {
  std::ostringstream out;
  out << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return out.str();
}

}  // namespace

BodyModel design_body(const Anthropometry& anthropometry) {
  std::string errors;
  for (const DimensionProblem& p : find_problems(anthropometry, UnitSystem::metre_kilogram))
    if (!p.is_warning) errors += (errors.empty() ? "" : "; ") + p.symbol + ": " + p.message;
  if (!errors.empty()) throw BodyModelError("cannot design a body: " + errors);

  BodyModel model;
  model.anthropometry = anthropometry;
  model.foot_com_beyond_ankle_m = 0.5 * anthropometry.sphyrion_height_m;
  model.back_plane_to_body_axis_m = units::metres_from_inches(kBackPlaneOffset_in) +
                                    kBackPlanePerWaistDepth * anthropometry.waist_depth_m;
  design_segments(anthropometry, model);
  design_joints(anthropometry, model);
  model.mass_kg = 0;
  for (const SegmentModel& s : model.segments) model.mass_kg += s.mass_kg;
  model.p_B_root_com_m = {0, 0,
                          axial_length_m(model.segment(Segment::head).solid) +
                              axial_length_m(model.segment(Segment::upper_torso).solid) +
                              model.segment(Segment::lower_torso).com_from_proximal_end_m};
  check_body_model(model);
  return model;
}

void check_body_model(const BodyModel& model) {
  auto fail = [](const SegmentModel& s, const std::string& what) {
    throw BodyModelError("segment " + std::string(name_of(s.segment)) + ": " + what);
  };
  for (const SegmentModel& s : model.segments) {
    if (!(std::isfinite(s.mass_kg) && s.mass_kg > 0))
      fail(s, "mass " + std::to_string(s.mass_kg) + " kg is not positive");
    const Vector3d& i = s.principal_inertia_kg_m2;
    if (!i.allFinite() || (i.array() <= 0).any())
      fail(s, "principal inertia " + describe(i) + " kg*m^2 is not positive and finite");
    // A rigid body's principal moments obey I_a <= I_b + I_c; the tolerance allows for rounding
    // in the thin-disc and slender-rod limits where equality holds.
    const double slack = 1e-12 * i.sum();
    if (i.x() > i.y() + i.z() + slack || i.y() > i.x() + i.z() + slack ||
        i.z() > i.x() + i.y() + slack)
      fail(s, "principal inertia " + describe(i) + " kg*m^2 violates the triangle inequality");
    if (!std::isfinite(s.specific_gravity) || !std::isfinite(s.com_from_proximal_end_m))
      fail(s, "specific gravity or centre of mass is not finite");
  }
  for (const JointModel& j : model.joints)
    if (!j.pivot_in_parent_m.allFinite() || !j.pivot_in_child_m.allFinite())
      throw BodyModelError("joint " + std::string(name_of(j.joint)) + ": pivot is not finite");
  if (std::abs(model.mass_kg - model.anthropometry.body_mass_kg) >
      1e-9 * model.anthropometry.body_mass_kg)
    throw BodyModelError("segment masses sum to " + std::to_string(model.mass_kg) +
                         " kg, not the body mass " +
                         std::to_string(model.anthropometry.body_mass_kg) + " kg");
}

}  // namespace occsim::body
