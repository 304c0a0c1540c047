#include "body/huston_design.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "body/hanavan_design.h"
#include "body/units.h"

namespace occsim::body {
namespace {

using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

// Huston's segment numbers 1..17 (index + 1) as occsim segments, and the joint to each one's
// adjacent lower-numbered segment (none for the lower torso, index 0).
constexpr std::array<Segment, kHustonSegmentCount> kSegment = {
    Segment::lower_torso, Segment::middle_torso, Segment::upper_torso, Segment::l_upper_arm,
    Segment::l_forearm,   Segment::l_hand,       Segment::neck,        Segment::head,
    Segment::r_upper_arm, Segment::r_forearm,    Segment::r_hand,      Segment::r_thigh,
    Segment::r_shank,     Segment::r_foot,       Segment::l_thigh,     Segment::l_shank,
    Segment::l_foot};
constexpr std::array<Joint, kHustonSegmentCount> kJoint = {Joint::lumbar /* unused */,
                                                           Joint::lumbar,
                                                           Joint::thoracolumbar,
                                                           Joint::l_shoulder,
                                                           Joint::l_elbow,
                                                           Joint::l_wrist,
                                                           Joint::neck,
                                                           Joint::upper_neck,
                                                           Joint::r_shoulder,
                                                           Joint::r_elbow,
                                                           Joint::r_wrist,
                                                           Joint::r_hip,
                                                           Joint::r_knee,
                                                           Joint::r_ankle,
                                                           Joint::l_hip,
                                                           Joint::l_knee,
                                                           Joint::l_ankle};
enum : std::size_t {
  kLower = 0,
  kMiddle = 1,
  kUpper = 2,
  kNeck = 6,
  kHead = 7,
  kRUpperArm = 8,
  kRThigh = 11,
  kRShank = 12,
  kRFoot = 13
};

// Winter (2009, figure 4.1) and Drillis and Contini (1966): fractions of stature.
constexpr double kAnkleHeightPerStature = 0.039;
constexpr double kFootLengthPerStature = 0.152;
constexpr double kHeadHalfHeightPerStature = 0.065;

Vector3d in_B(const Vector3d& huston) { return {huston.x(), -huston.y(), -huston.z()}; }

double density_kg_m3(const BodyModel& hanavan, Segment s) {
  const SegmentModel& m = hanavan.segment(s);
  return m.mass_kg / volume_m3(m.solid);
}

double taper(const BodyModel& hanavan, Segment s) {
  const Frustum& f = std::get<Frustum>(hanavan.segment(s).solid);
  return f.distal_radius_m / f.proximal_radius_m;
}

// Returns the frustum of this length and radius ratio whose volume holds mass_kg at rho.
Frustum frustum_of_mass(double mass_kg, double rho, double length_m, double mu) {
  const double r = std::sqrt(3.0 * mass_kg / (rho * kPi * length_m * (1.0 + mu + mu * mu)));
  return {r, mu * r, length_m};
}

[[noreturn]] void fail(const std::string& subject, const std::string& what) {
  throw BodyModelError("cannot design huston17 for " + subject + ": " + what);
}

}  // namespace

double HustonSubject::mass_kg() const {
  double sum = 0;
  for (double m : segment_mass_kg) sum += m;
  return sum;
}

HustonSubject huston_subject(const HustonSubjectTable& table) {
  HustonSubject s;
  s.name = std::string(table.name);
  s.female = table.female;
  s.stature_m = units::metres_from_inches(table.dimensions_in[0]);
  s.sitting_height_m = units::metres_from_inches(table.dimensions_in[5]);
  const auto origins = huston_origins_m(table);
  for (std::size_t i = 0; i < kHustonSegmentCount; ++i) {
    s.segment_mass_kg[i] = units::kilograms_from_pounds(table.weight_lb[i]);
    s.origin_m[i] = {origins[i][0], origins[i][1], origins[i][2]};
  }
  return s;
}

HustonSubject huston_subject_from_stature_mass(double stature_m, double mass_kg, bool female) {
  std::vector<HustonSubject> composites;
  for (const HustonSubjectTable& t : huston_tables())
    if (t.female == female) composites.push_back(huston_subject(t));
  std::sort(
      composites.begin(), composites.end(),
      [](const HustonSubject& a, const HustonSubject& b) { return a.stature_m < b.stature_m; });
  std::size_t hi = 1;
  while (hi + 1 < composites.size() && composites[hi].stature_m < stature_m) ++hi;
  const HustonSubject& a = composites[hi - 1];
  const HustonSubject& b = composites[hi];
  const double w = std::clamp((stature_m - a.stature_m) / (b.stature_m - a.stature_m), 0.0, 1.0);
  const double proportions_stature_m = (1 - w) * a.stature_m + w * b.stature_m;
  const double s = stature_m / proportions_stature_m;
  HustonSubject out;
  out.name = "huston17 " + std::string(female ? "woman" : "man") + " of " +
             std::to_string(stature_m) + " m, " + std::to_string(mass_kg) + " kg";
  out.female = female;
  out.stature_m = stature_m;
  out.sitting_height_m = s * ((1 - w) * a.sitting_height_m + w * b.sitting_height_m);
  for (std::size_t i = 0; i < kHustonSegmentCount; ++i) {
    out.segment_mass_kg[i] = mass_kg * ((1 - w) * a.segment_mass_kg[i] / a.mass_kg() +
                                        w * b.segment_mass_kg[i] / b.mass_kg());
    out.origin_m[i] = s * ((1 - w) * a.origin_m[i] + w * b.origin_m[i]);
  }
  return out;
}

BodyModel design_huston_body(const HustonSubject& h, const Anthropometry& proportions) {
  const BodyModel hanavan = design_body(proportions);
  const double stature_m = h.stature_m;
  const double ankle_height_m = kAnkleHeightPerStature * stature_m;
  const auto mass = [&h](std::size_t i) { return h.segment_mass_kg[i]; };

  // Joint centres standing, in B (origin at the vertex, z down); index 0: the pelvis origin.
  std::array<Vector3d, kHustonSegmentCount> p_joint;
  const Vector3d hip_to_ankle =
      in_B(h.origin_m[kRThigh]) + in_B(h.origin_m[kRShank]) + in_B(h.origin_m[kRFoot]);
  p_joint[kLower] = {0, 0, stature_m - ankle_height_m - hip_to_ankle.z()};
  for (std::size_t i = 1; i < kHustonSegmentCount; ++i)
    p_joint[i] = p_joint[static_cast<std::size_t>(huston_parent(static_cast<int>(i) + 1) - 1)] +
                 in_B(h.origin_m[i]);

  std::array<Solid, kHustonSegmentCount> solid;
  std::array<Vector3d, kHustonSegmentCount> p_com;
  // Limbs: frusta from their proximal joint, hands hanging below the wrist.
  for (std::size_t i : {3u, 4u, 8u, 9u, 11u, 12u, 14u, 15u}) {
    const std::size_t child = i + 1;  // the next segment down the limb
    const double length_m = h.origin_m[child].norm();
    const Segment s = kSegment[i];
    const Frustum f =
        frustum_of_mass(mass(i), density_kg_m3(hanavan, s), length_m, taper(hanavan, s));
    solid[i] = f;
    p_com[i] = p_joint[i] + Vector3d(0, 0, centroid_from_proximal_end_m(f));
  }
  for (std::size_t i : {5u, 10u}) {
    const double r = std::cbrt(3.0 * mass(i) / (4.0 * kPi * density_kg_m3(hanavan, kSegment[i])));
    solid[i] = Sphere{r};
    p_com[i] = p_joint[i] + Vector3d(0, 0, r);
  }
  const double heel_radius_m = 0.5 * ankle_height_m;
  for (std::size_t i : {13u, 16u}) {
    solid[i] =
        Frustum{heel_radius_m,
                frustum_radius_ratio_for_centroid(kHanavanFootCentroidFraction) * heel_radius_m,
                kFootLengthPerStature * stature_m};
    p_com[i] = p_joint[i] + Vector3d(0, 0, heel_radius_m);
  }

  // Head and neck.
  const double head_c_m = kHeadHalfHeightPerStature * stature_m;
  const double head_rho = density_kg_m3(hanavan, Segment::head);
  const double head_a_m = std::sqrt(3.0 * mass(kHead) / (4.0 * kPi * head_rho * head_c_m));
  solid[kHead] = Ellipsoid{head_a_m, head_a_m, head_c_m};
  p_com[kHead] = {0, 0, head_c_m};
  if (std::abs(p_joint[kHead].z() - head_c_m) >= head_c_m)
    fail(h.name, "the occipital condyles lie outside the head");
  // The torso and neck: cylinders between their joints (the lower torso down to the seat).
  const auto cylinder = [&](std::size_t i, double top_z_m, double bottom_z_m, double half_breadth_m,
                            double rho) {
    const double length_m = bottom_z_m - top_z_m;
    if (!(length_m > 0)) fail(h.name, std::string(name_of(kSegment[i])) + " has no length");
    const double half_depth_m = mass(i) / (rho * kPi * half_breadth_m * length_m);
    solid[i] = EllipticalCylinder{half_depth_m, half_breadth_m, length_m};
    p_com[i] = {0, 0, 0.5 * (top_z_m + bottom_z_m)};
  };
  const double neck_length_m = p_joint[kHead].z() - p_joint[kNeck].z();
  cylinder(kNeck, p_joint[kHead].z(), p_joint[kNeck].z(),
           std::sqrt(mass(kNeck) / (head_rho * kPi * std::abs(neck_length_m))), head_rho);
  const double upper_rho = density_kg_m3(hanavan, Segment::upper_torso);
  const double lower_rho = density_kg_m3(hanavan, Segment::lower_torso);
  cylinder(kUpper, p_joint[kNeck].z(), p_joint[kUpper].z(), std::abs(p_joint[kRUpperArm].y()),
           upper_rho);
  cylinder(kMiddle, p_joint[kUpper].z(), p_joint[kMiddle].z(), 0.5 * proportions.waist_breadth_m,
           0.5 * (upper_rho + lower_rho));
  const double thigh_radius_m = std::get<Frustum>(solid[kRThigh]).proximal_radius_m;
  if (p_joint[kRThigh].z() >= h.sitting_height_m)
    fail(h.name, "the hip joints lie below the seat plane (sitting height too short)");
  cylinder(kLower, p_joint[kMiddle].z(), h.sitting_height_m,
           std::abs(p_joint[kRThigh].y()) + thigh_radius_m, lower_rho);

  BodyModel model;
  model.kind = ModelKind::huston17;
  model.anthropometry = proportions;
  model.foot_com_beyond_ankle_m = heel_radius_m;
  model.back_plane_to_body_axis_m = hanavan.back_plane_to_body_axis_m;
  std::array<std::size_t, kSegmentCount> number{};
  for (std::size_t i = 0; i < kHustonSegmentCount; ++i) number[index_of(kSegment[i])] = i;
  for (Segment s : segments_of(ModelKind::huston17)) {
    const std::size_t i = number[index_of(s)];
    model.set(uniform_segment(s, solid[i], mass(i)));
  }
  for (Joint j : joints_of(ModelKind::huston17)) {
    const std::size_t i =
        static_cast<std::size_t>(std::find(kJoint.begin() + 1, kJoint.end(), j) - kJoint.begin());
    const std::size_t parent = static_cast<std::size_t>(huston_parent(static_cast<int>(i) + 1) - 1);
    const bool foot = kSegment[i] == Segment::r_foot || kSegment[i] == Segment::l_foot;
    // The standing foot's frame has y up (Hanavan's): its centre of mass hangs below the ankle.
    model.set(JointModel{j, kSegment[parent], kSegment[i], p_joint[i] - p_com[parent],
                         foot ? Vector3d(0, heel_radius_m, 0) : Vector3d(p_joint[i] - p_com[i])});
  }
  model.mass_kg = 0;
  for (const SegmentModel& s : model.segments) model.mass_kg += s.mass_kg;
  model.p_B_root_com_m = p_com[kLower];
  check_body_model(model);
  return model;
}

}  // namespace occsim::body
