// The NBDL 15 g head-neck validation cases of occsim validate (app/validation.h,
// scenes/validation/nbdl_15g_frontal.toml): T1, driven by each volunteer test's measured motion
// with the sled pulse derived from the same test, follows it; the head's six channels, named and
// signed like the records (post/head_response.h), are rated against that test's own records.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "app/channels_csv.h"
#include "app/validation.h"
#include "engine/linear_table.h"
#include "scenes/text_file.h"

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

// Returns a records file's time column and one test's column (NaN where it is empty).
std::pair<std::vector<double>, std::vector<double>> records(const std::string& file,
                                                            const std::string& column) {
  const std::string path = std::string(OCCSIM_SOURCE_DIR) + "/assets/validation/nbdl/" + file;
  const Channels c = app::read_channels_csv(scenes::read_input_file(path, "records"), path);
  return {c.column_values("time_s"), c.column_values(column)};
}

// Returns y integrated twice from rest over its samples (trapezoids), at every sample.
std::vector<double> twice_integrated(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> v(t.size(), 0), x(t.size(), 0);
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double dt = t[i] - t[i - 1];
    v[i] = v[i - 1] + 0.5 * dt * (y[i] + y[i - 1]);
    x[i] = x[i - 1] + 0.5 * dt * (v[i] + v[i - 1]);
  }
  return x;
}

TEST_CASE(
    "the NBDL records give the head's displacement relative to T1, its rotation and "
    "accelerations relative to the sled and ground") {
  // The records' own kinematics, integrated: the head's x acceleration less the sled's (the
  // sled pulse derived from the same test's T1 records) twice is the head's displacement
  // relative to the sled; its z acceleration (no gravity, the sled moving level) likewise; its
  // angular acceleration twice its rotation. In every test the first two equal the recorded head
  // displacement plus the recorded T1 displacement, not the head displacement alone (T1 moves
  // 40-115 mm forward by 150 ms), and the third the recorded head rotation, not head plus T1
  // (T1 turns 15-28 degrees): so occsim rates the head's displacement relative to T1 and its
  // rotation relative to the sled (post/head_response.h). Tolerances: 4 mm and 5 degrees, the
  // records' own consistency (2 mm and 4 degrees at most when this was written) with room for
  // the integration's rounding; T1's motion is 10 times that.
  constexpr double kG = 9.80665;
  for (const std::string test : {"1635", "1636", "1637", "1638", "1639", "1641", "1644"}) {
    CAPTURE(test);
    const std::string col = "test_" + test;
    const auto [t, ax] = records("head_x_accel_g.csv", col);
    const std::vector<double> az = records("head_z_accel_g.csv", col).second;
    const std::vector<double> alpha = records("head_y_angular_accel_rad_s2.csv", col).second;
    const std::vector<double> hx = records("head_x_disp_mm.csv", col).second;
    const std::vector<double> hz = records("head_z_disp_mm.csv", col).second;
    const std::vector<double> rot = records("head_y_rotation_deg.csv", col).second;
    const std::vector<double> tx = records("t1_x_disp_mm.csv", col).second;
    const std::vector<double> tz = records("t1_z_disp_mm.csv", col).second;
    const std::vector<double> t1_rot = records("t1_y_rotation_deg.csv", col).second;
    const std::string pulse_path =
        std::string(OCCSIM_SOURCE_DIR) + "/assets/validation/nbdl/sled_pulse_" + test + ".csv";
    const Channels pulse =
        app::read_channels_csv(scenes::read_input_file(pulse_path, "pulse"), pulse_path);
    const std::vector<double> pt = pulse.column_values("time_s"),
                              pa = pulse.column_values("accel_g");
    std::vector<double> rel_x(t.size()), up(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      rel_x[i] = 1e3 * kG * (ax[i] - engine::linear_table_clamped(pt, pa, t[i]));
      up[i] = 1e3 * kG * az[i];
    }
    const std::vector<double> x = twice_integrated(t, rel_x), z = twice_integrated(t, up),
                              turn = twice_integrated(t, alpha);
    for (const double at_s : {0.1, 0.15, 0.2}) {
      const std::size_t i =
          static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), at_s - 1e-9) - t.begin());
      CAPTURE(at_s);
      CHECK(std::abs(x[i] - (hx[i] + tx[i])) < 4);
      CHECK(std::abs(z[i] - (hz[i] + tz[i])) < 4);
      CHECK(std::abs(turn[i] * 180 / M_PI - rot[i]) < 5);
      if (at_s == 0.15) {
        // The alternatives are far off where T1 is furthest out (74-115 mm, 15-28 degrees at
        // 150 ms; by 200 ms T1 has turned back).
        CHECK(std::abs(x[i] - hx[i]) > 30);
        CHECK(std::abs(turn[i] * 180 / M_PI - (rot[i] + t1_rot[i])) > 8);
      }
    }
  }
}

}  // namespace
}  // namespace occsim
