// The NBDL 15 g head-neck validation cases of occsim validate (app/validation.h,
// scenes/validation/nbdl_15g_frontal.toml): T1, driven by each volunteer test's measured motion
// with the sled pulse derived from the same test, follows it; the head's six channels, named and
// signed like the records (post/head_response.h), are rated against that test's own records.
#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "app/validation.h"

namespace occsim {
namespace {

TEST_CASE("each NBDL volunteer test drives T1 and rates the head against its own records") {
  int tests = 0;
  for (const app::ValidationCase& c : app::validation_cases(OCCSIM_SOURCE_DIR)) {
    if (c.name.rfind("nbdl_", 0) != 0) continue;
    ++tests;
    CAPTURE(c.name);
    std::ostringstream warnings;
    const app::CaseResult r = app::validate_case(c, warnings);
    std::string line = c.name + ":";
    for (const auto& [channel, rated] : r.curves)
      line += " " + channel + " " + std::to_string(rated.rating.overall) + " (" +
              rated.rating.grade + ")";
    MESSAGE(line);
    const auto value = [&](const char* key) { return app::summary_value(r, key); };
    const auto& rotation = r.curves.back().second;  // head_y_rotation_deg
    const auto peak = std::max_element(rotation.reference.begin(), rotation.reference.end());
    MESSAGE("  head flexion peak "
            << value("head_rotation_peak_deg") << " deg at " << value("head_rotation_peak_time_ms")
            << " ms (recorded " << *peak << " deg at "
            << 1e3 * rotation.t_s[static_cast<std::size_t>(peak - rotation.reference.begin())]
            << " ms), head x accel min " << value("head_x_accel_min_g") << " g");
    // T1 goes where the test's T1 went: the drive's error under the body's reactions (at most
    // 1.5 mm and 0.21 deg over the seven tests when this was written), bounded with room.
    CHECK(value("t1_drive_error_max_mm") < 2);
    CHECK(value("t1_drive_error_max_deg") < 0.5);
    // Six channels over 0-200 ms of the records (2 kHz: 400 samples and more on the run's
    // 10 kHz instants).
    REQUIRE(r.curves.size() == 6);
    CHECK(r.curves.back().first == "head_y_rotation_deg");
    for (const auto& curve : r.curves) {
      const std::string& channel = curve.first;  // named: clang rejects bindings in CAPTURE
      const app::RatedCurve& rated = curve.second;
      CAPTURE(channel);
      CHECK(rated.t_s.back() == doctest::Approx(0.2));
      CHECK(rated.rating.overall >= 0);
      CHECK(rated.rating.overall <= 1);
    }
    // The head flexes forward over T1 and is at its most flexed within the records' window
    // (volunteers 78-94 deg at 155-171 ms); how closely is the ratings' matter, reported in
    // docs/validation.md, not bounded here.
    CHECK(value("head_rotation_peak_deg") > 45);
    CHECK(value("head_rotation_peak_time_ms") > 100);
    CHECK(value("head_rotation_peak_time_ms") < 200);
  }
  CHECK(tests == 7);
}

}  // namespace
}  // namespace occsim
