#include "app/passive_moment_check.h"

#include <cmath>
#include <limits>

#include "app/number_format.h"
#include "body/units.h"
#include "engine/joint_angles.h"
#include "io/output_file.h"

namespace occsim::app {
namespace {

constexpr double kStepDeg = 0.5;

// One of Anderson's fits (the notes' table), with the sign s that maps it onto occsim's angle.
struct AndersonFit {
  const char* joint;
  int axis;  // occsim's: 0 flexion, 1 abduction, 2 twist
  double s;
  double K1, K2, K3, K4, th1_rad, th2_rad;
};

constexpr AndersonFit kFits[] = {
    {"r_hip", 0, 1, -2.44, 5.05, 1.51, -21.88, -0.6981, 1.81},
    {"r_hip", 1, 1, -0.03, 14.94, 0.03, -14.94, -0.5, 0.5},
    {"r_hip", 2, 1, -0.03, 14.94, 0.03, -14.94, -0.92, 0.92},
    {"r_knee", 0, -1, -6.09, 33.94, 11.03, -11.33, -2.4, 0.13},
    {"r_ankle", 0, 1, -2.03, 38.11, 0.18, -12.12, -0.74, 0.52},
    {"lumbar", 0, -1, -0.35, 30.72, 0.25, -20.36, -0.5236, 0.17},
    {"lumbar", 1, 1, -0.25, 20.36, 0.25, -20.36, -0.349, 0.349},
    {"lumbar", 2, 1, -0.25, 20.36, 0.25, -20.36, -0.349, 0.349},
};

// Returns Anderson's moment in occsim's signs (N m) at occsim's angle a (rad).
double anderson_Nm(const AndersonFit& f, double a_rad) {
  const double q = f.s * a_rad;
  return f.s * (f.K1 * std::exp(f.K2 * (q - f.th2_rad)) + f.K3 * std::exp(f.K4 * (q - f.th1_rad)));
}

// Returns the first angle (deg) from `from_deg` toward `direction` (+1, -1) where -direction * M
// reaches kOnsetMoment_Nm, NaN if none within 180 degrees.
template <class Moment>
double onset_deg(const Moment& moment_Nm, int direction, double from_deg) {
  for (double a = 0; a <= 180; a += kStepDeg) {
    const double at_deg = from_deg + direction * a;
    if (-direction * moment_Nm(body::units::radians_from_degrees(at_deg)) >= kOnsetMoment_Nm)
      return at_deg;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Riener and Edrich's passive hip moment (N m, flexion positive) at hip and knee flexion (deg).
double riener_edrich_hip_Nm(double hip_deg, double knee_deg) {
  return std::exp(1.4655 - 0.0034 * knee_deg - 0.0750 * hip_deg) -
         std::exp(1.3403 - 0.0226 * knee_deg + 0.0305 * hip_deg) + 8.072;
}

constexpr double kSeatedKneeDeg = 90;

// Returns the hip angle (deg) where Riener and Edrich's moment at the seated knee is zero (it
// falls with the hip's flexion): 91.2 degrees.
double riener_edrich_seated_neutral_deg() {
  double lo = 0, hi = 180;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (riener_edrich_hip_Nm(mid, kSeatedKneeDeg) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Returns the curve of occsim's moment about one axis against a published one, the onsets
// measured from `neutral_deg`.
template <class Occsim, class Published>
PassiveMomentCurve curve(const std::string& joint, const std::string& axis,
                         const std::string& source, double neutral_deg, const Occsim& occsim_Nm,
                         const Published& published_Nm) {
  PassiveMomentCurve c{joint, axis, source, neutral_deg, {}, {}, {}, {}, {}};
  for (double a = -180; a <= 180; a += kStepDeg) {
    const double a_rad = body::units::radians_from_degrees(a);
    const double mine = occsim_Nm(a_rad), theirs = published_Nm(a_rad);
    if (std::abs(mine) > kSpanMoment_Nm && std::abs(theirs) > kSpanMoment_Nm) continue;
    c.angle_deg.push_back(a);
    c.occsim_Nm.push_back(mine);
    c.published_Nm.push_back(theirs);
  }
  c.occsim_onset_deg = {onset_deg(occsim_Nm, -1, neutral_deg),
                        onset_deg(occsim_Nm, 1, neutral_deg)};
  c.published_onset_deg = {onset_deg(published_Nm, -1, neutral_deg),
                           onset_deg(published_Nm, 1, neutral_deg)};
  return c;
}

// Returns occsim's passive moment about one axis of a joint at rest (N m), the others at zero.
double occsim_moment_Nm(const engine::JointResistance& r, int axis, double a_rad) {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  a[axis] = a_rad;
  return engine::anatomical_moment_Nm(r, a, Eigen::Vector3d::Zero())[axis];
}

}  // namespace

std::vector<PassiveMomentCurve> passive_moment_curves(
    const std::array<engine::JointResistance, body::kJointCount>& resistance) {
  const auto of = [&](const char* joint) -> const engine::JointResistance& {
    return resistance[static_cast<std::size_t>(body::index_of(*body::joint_named(joint)))];
  };
  std::vector<PassiveMomentCurve> curves;
  for (const AndersonFit& f : kFits)
    curves.push_back(curve(
        f.joint, engine::anatomical_axis_name(f.axis), "Anderson 1999", 0,
        [&](double a_rad) { return occsim_moment_Nm(of(f.joint), f.axis, a_rad); },
        [&](double a_rad) { return anderson_Nm(f, a_rad); }));
  const double seated_deg = riener_edrich_seated_neutral_deg();
  engine::JointResistance seated = of("r_hip");
  seated.axes[0].neutral_rad = body::units::radians_from_degrees(seated_deg);
  curves.push_back(curve(
      "r_hip", "flexion_seated", "Riener and Edrich 1999 (knee at 90 deg)", seated_deg,
      [&](double a_rad) { return occsim_moment_Nm(seated, 0, a_rad); },
      [&](double a_rad) {
        return riener_edrich_hip_Nm(body::units::degrees_from_radians(a_rad), kSeatedKneeDeg);
      }));
  return curves;
}

void write_passive_moments(const std::string& dir, const std::vector<PassiveMomentCurve>& curves) {
  std::string table = "joint,axis,angle_deg,occsim_Nm,published_Nm\n";
  std::string onsets = "joint,axis,end,occsim_deg,published_deg,source\n";
  for (const PassiveMomentCurve& c : curves) {
    for (std::size_t i = 0; i < c.angle_deg.size(); ++i)
      table += c.joint + "," + c.axis + "," + significant(c.angle_deg[i], 6) + "," +
               significant(c.occsim_Nm[i], 6) + "," + significant(c.published_Nm[i], 6) + "\n";
    for (int end = 0; end < 2; ++end)
      onsets += c.joint + "," + c.axis + "," + (end == 0 ? "low" : "high") + "," +
                significant(c.occsim_onset_deg[end], 4) + "," +
                significant(c.published_onset_deg[end], 4) + "," + c.source + "\n";
  }
  io::create_folders(dir);
  io::write_file(dir + "/joint_moments.csv", table);
  io::write_file(dir + "/joint_moment_onsets.csv", onsets);
}

}  // namespace occsim::app
