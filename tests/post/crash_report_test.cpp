// The crash report on channels it cannot judge: a run stopped before its first sample (an
// interrupted occsim run) reports no criterion it has no sample for, and reads nothing past its
// columns (the checked build's sanitizers watch the reads); BrIC in the head's own axes; and the
// head's displacement in a sled test's frame.
#include <doctest/doctest.h>

#include <optional>
#include <string>
#include <vector>

#include "post/crash_report.h"
#include "post/head_response.h"
#include "post/injury_criteria.h"

namespace occsim::post {
namespace {

TEST_CASE("a run stopped before its first sample gets no criteria, not a read past its columns") {
  Channels c;
  c.names = {"time_s",
             "belt_lap_outboard_unfiltered_N",
             "belt_belt_pelvis_right_above_asis_mm",
             "belt_belt_pelvis_right_track_angle_deg",
             "belt_belt_pelvis_right_abdomen_penetration_mm",
             "chest_deflection_unfiltered_mm",
             "head_x_m"};
  const std::vector<SummaryValue> s = add_crash_channels(c);
  for (const SummaryValue& v : s) {
    CAPTURE(v.name);
    // Only the abdomen's penetration (nothing seen: 0) is defined without samples; every peak,
    // angle, criterion and the submarining verdict are missing or not reported.
    if (v.name == "abdomen_penetration_max_mm") continue;
    CHECK_FALSE(v.value.has_value());
  }
  CHECK(add_head_response_channels(c).empty());
}

TEST_CASE("BrIC takes the head's angular velocity about the head's own axes") {
  // The head turned 120 degrees about W's (1, 1, 1) (q = (1/2, 1/2, 1/2, 1/2): its x, y and z
  // axes lie along W's y, z and x) spins about W's x at BrIC's critical z rate: about its own
  // axes that is z, so BrIC is 1 (about W's x it would be 42.87 / 66.25 = 0.65, and with the
  // rotation taken the wrong way, about y, 42.87 / 56.45 = 0.76). A constant passes the CFC 60
  // filter as it is.
  Channels c;
  c.names = {"time_s",  "head_qw",       "head_qx",       "head_qy",
             "head_qz", "head_wx_rad_s", "head_wy_rad_s", "head_wz_rad_s"};
  for (int i = 0; i <= 2000; ++i)
    c.values.insert(c.values.end(), {i * 1e-4, 0.5, 0.5, 0.5, 0.5, kBricCritical_rad_s[2], 0, 0});
  std::optional<double> value;
  for (const SummaryValue& v : add_crash_channels(c))
    if (v.name == "bric") value = v.value;
  REQUIRE(value.has_value());
  CHECK(*value == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("the head's displacement in a sled test's frame is the head's relative to T1") {
  // The head moving forward 0.3 m/s and down 0.1 m/s, T1 forward 0.1 m/s and up 0.05 m/s (SAE z
  // down): the records' frame (x forward, z up, relative to T1) gives 200 mm/s forward and
  // 150 mm/s down.
  Channels c;
  c.names = {"time_s",
             "head_x_m",
             "head_z_m",
             "head_qw",
             "head_qx",
             "head_qy",
             "head_qz",
             "head_wy_rad_s",
             "head_ax_mps2",
             "head_az_mps2",
             "vehicle_ax_unfiltered_g",
             "t1_x_m",
             "t1_z_m"};
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 1e-4;
    c.values.insert(c.values.end(),
                    {t, 0.3 * t, 0.1 * t, 1, 0, 0, 0, 0, 0, 0, 0, 0.1 * t, -0.05 * t});
  }
  REQUIRE_FALSE(add_head_response_channels(c).empty());
  const std::vector<double> t = c.column_values("time_s"), x = c.column_values("head_x_disp_mm"),
                            z = c.column_values("head_z_disp_mm");
  for (std::size_t i = 0; i < t.size(); i += 100) {
    CHECK(x[i] == doctest::Approx(200 * t[i]).epsilon(1e-12));
    CHECK(z[i] == doctest::Approx(-150 * t[i]).epsilon(1e-12));
  }
}

}  // namespace
}  // namespace occsim::post
