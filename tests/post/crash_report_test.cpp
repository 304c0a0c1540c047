// The crash report on channels it cannot judge: a run stopped before its first sample (an
// interrupted occsim run) reports no criterion it has no sample for, and reads nothing past its
// columns (the checked build's sanitizers watch the reads).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "post/crash_report.h"
#include "post/head_response.h"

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

}  // namespace
}  // namespace occsim::post
