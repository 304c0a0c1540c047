// The passive joint moments occsim validate compares with Anderson's curves and Riener and
// Edrich's seated hip (app/passive_moment_check.h): the published side mapped onto occsim's signs,
// the onset angles where the curves reach 10 N m, and occsim's side taken from the joint
// resistance.
#include <doctest/doctest.h>

#include <cmath>

#include "app/passive_moment_check.h"
#include "body/units.h"
#include "scenes/scene_file.h"

namespace occsim {
namespace {

using body::units::degrees_from_radians;

const app::PassiveMomentCurve& curve_of(const std::vector<app::PassiveMomentCurve>& curves,
                                        const std::string& joint, const std::string& axis) {
  for (const app::PassiveMomentCurve& c : curves)
    if (c.joint == joint && c.axis == axis) return c;
  FAIL("no curve " << joint << " " << axis);
  return curves.front();
}

// The onsets are found on a 0.5 degree grid: the first sample at or past the crossing.
constexpr double kGridDeg = 0.5;

TEST_CASE("Anderson's knee resists flexion past 137 degrees in occsim's signs (flexion +)") {
  // Anderson counts knee flexion negative: his second term, 11.03 exp(-11.33 (q + 2.4)),
  // reaches 10 N m at q = -2.4 + ln(11.03 / 10) / 11.33 rad; occsim's angle is -q and the moment
  // on it resists (negative).
  const auto curves = app::passive_moment_curves(scenes::default_joint_resistance());
  const app::PassiveMomentCurve& knee = curve_of(curves, "r_knee", "flexion");
  const double onset_deg = degrees_from_radians(2.4 - std::log(11.03 / 10) / 11.33);
  CHECK(knee.published_onset_deg[1] >= onset_deg);
  CHECK(knee.published_onset_deg[1] < onset_deg + kGridDeg);
  for (std::size_t i = 0; i < knee.angle_deg.size(); ++i)
    if (knee.angle_deg[i] > onset_deg) CHECK(knee.published_Nm[i] <= -10);
}

TEST_CASE("a joint shaped like Anderson's hip reaches his onsets") {
  // A hip with no elastic stiffness and stops of Anderson's form at his angles: S(e) =
  // M0 (exp(e / g) - 1) with M0 = his K and g = 1 / |K'|. S lacks his curve's M0 at the limit
  // itself, which moves the 10 N m onset by g ln((10 + M0) / 10): under 0.4 degree for the
  // extension end (M0 1.51 N m, g 1/21.88 rad), 1.6 degrees for the flexion end (2.44, 1/5.05).
  std::array<engine::JointResistance, body::kJointCount> joints =
      scenes::default_joint_resistance();
  engine::AxisResistance& flexion =
      joints[static_cast<std::size_t>(static_cast<int>(body::Joint::r_hip))].axes[0];
  flexion.stiffness_Nm_per_rad = 0;
  flexion.min_rad = -0.6981;
  flexion.max_rad = 1.81;
  flexion.stop = {engine::StopEnd{1.51, 1 / 21.88}, engine::StopEnd{2.44, 1 / 5.05}};
  joints[static_cast<std::size_t>(static_cast<int>(body::Joint::r_hip))].stop_max_moment_Nm = 1e4;
  const std::vector<app::PassiveMomentCurve> curves = app::passive_moment_curves(joints);
  const app::PassiveMomentCurve& hip = curve_of(curves, "r_hip", "flexion");
  // Both onsets lie on the grid, each within one step past its crossing.
  const double shift_low_deg = degrees_from_radians(std::log(11.51 / 10) / 21.88);
  const double shift_high_deg = degrees_from_radians(std::log(12.44 / 10) / 5.05);
  CHECK(std::abs(hip.occsim_onset_deg[0] - (hip.published_onset_deg[0] - shift_low_deg)) <=
        kGridDeg);
  CHECK(std::abs(hip.occsim_onset_deg[1] - (hip.published_onset_deg[1] + shift_high_deg)) <=
        kGridDeg);
}

TEST_CASE("the seated hip follows Riener and Edrich at a 90-degree knee from their zero on") {
  // The notes give their formula's values at a seated knee: hip 0 -> 10.8, 90 -> 0.3,
  // 120 -> -11.3 N m (to the 0.05 of their rounding). It falls through zero near 91 degrees,
  // where occsim's seated hip (its elastic neutral there) is at rest too.
  const auto curves = app::passive_moment_curves(scenes::default_joint_resistance());
  const app::PassiveMomentCurve& hip = curve_of(curves, "r_hip", "flexion_seated");
  const auto at = [&](const std::vector<double>& moment, double angle_deg) {
    for (std::size_t i = 0; i < hip.angle_deg.size(); ++i)
      if (hip.angle_deg[i] == angle_deg) return moment[i];
    FAIL("no sample at " << angle_deg);
    return 0.0;
  };
  CHECK(at(hip.published_Nm, 0) == doctest::Approx(10.8).epsilon(0.005));
  CHECK(at(hip.published_Nm, 90) == doctest::Approx(0.3).scale(1).epsilon(0.05));
  CHECK(at(hip.published_Nm, 120) == doctest::Approx(-11.3).epsilon(0.005));
  CHECK(hip.neutral_deg > 90);
  CHECK(hip.neutral_deg < 92);
  // Between the samples either side of the neutral both curves change sign.
  const double below = std::floor(hip.neutral_deg / kGridDeg) * kGridDeg;
  CHECK(at(hip.published_Nm, below) > 0);
  CHECK(at(hip.published_Nm, below + kGridDeg) < 0);
  CHECK(at(hip.occsim_Nm, below) > 0);
  CHECK(at(hip.occsim_Nm, below + kGridDeg) < 0);
  // The onsets are measured from the neutral: occsim's elastic stiffness k reaches 10 N m
  // 10 / k rad toward extension (the default's one radian, short of its extension stop).
  const double k = scenes::default_joint_resistance()[static_cast<std::size_t>(
                                                          static_cast<int>(body::Joint::r_hip))]
                       .axes[0]
                       .stiffness_Nm_per_rad;
  CHECK(std::abs(hip.occsim_onset_deg[0] - (hip.neutral_deg - degrees_from_radians(10 / k))) <=
        kGridDeg);
  CHECK(hip.published_onset_deg[1] > hip.neutral_deg);
}

TEST_CASE("the curves keep the angles where either moment is within 100 N m") {
  for (const app::PassiveMomentCurve& c :
       app::passive_moment_curves(scenes::default_joint_resistance())) {
    CAPTURE(c.joint);
    CAPTURE(c.axis);
    REQUIRE(!c.angle_deg.empty());
    for (std::size_t i = 0; i < c.angle_deg.size(); ++i)
      CHECK(std::min(std::abs(c.occsim_Nm[i]), std::abs(c.published_Nm[i])) <= app::kSpanMoment_Nm);
  }
}

}  // namespace
}  // namespace occsim
