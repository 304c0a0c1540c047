// The NBDL 15 g head-neck validation (scenes/validation/nbdl_15g_frontal.toml): T1, driven by each
// volunteer test's measured motion with the sled pulse derived from the same test, follows it;
// the head's responses, named and signed like the records (post/head_response.h), are rated
// against that test's own records by ISO/TS 18571 over 0-200 ms.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "app/channels_csv.h"
#include "io/input_file.h"
#include "post/head_response.h"
#include "post/objective_rating.h"
#include "tests/scene_runner.h"

namespace occsim {
namespace {

const char* const kTests[] = {"1635", "1636", "1637", "1638", "1639", "1641", "1644"};
const char* const kChannels[] = {"head_x_accel_g", "head_z_accel_g", "head_y_angular_accel_rad_s2",
                                 "head_x_disp_mm", "head_z_disp_mm", "head_y_rotation_deg"};
constexpr double kRatedUntil_s = 0.2;  // the records diverge between tests after about 200 ms

std::string data(const std::string& file) {
  return std::string(OCCSIM_SOURCE_DIR) + "/assets/validation/nbdl/" + file;
}

struct Rated {
  std::map<std::string, post::Rating> rating;  // per channel
  std::map<std::string, double> summary;
  double drive_mm = 0, drive_deg = 0;
  double recorded_peak_deg = 0, recorded_peak_ms = 0;
};

// Runs one test and rates the six head channels against its records.
Rated rate(const std::string& test) {
  test::SceneRun run =
      test::run_scene_file("scenes/validation/nbdl_15g_frontal.toml",
                           {"t1_motion.table=" + data("t1_motion_" + test + ".csv"),
                            "pulse.table=" + data("sled_pulse_" + test + ".csv")});
  Channels& c = run.result.channels;
  Rated r;
  for (const SummaryValue& v : post::add_head_response_channels(c))
    if (v.value) r.summary[v.name] = *v.value;
  for (const char* n : {"t1_drive_error_mm", "t1_drive_error_deg"}) {
    const std::vector<double> e = c.column_values(n);
    REQUIRE(!e.empty());
    (n[15] == 'm' ? r.drive_mm : r.drive_deg) = *std::max_element(e.begin(), e.end());
  }
  const std::vector<double> t_all = c.column_values("time_s");
  const std::size_t n = static_cast<std::size_t>(
      std::upper_bound(t_all.begin(), t_all.end(), kRatedUntil_s + 1e-9) - t_all.begin());
  const std::vector<double> t(t_all.begin(), t_all.begin() + static_cast<long>(n));
  for (const char* channel : kChannels) {
    const std::string file = data(std::string(channel) + ".csv");
    const io::InputFile text = io::read_input_file(file);
    REQUIRE_MESSAGE(text.bytes, file);
    const Channels records = app::read_channels_csv(*text.bytes, file);
    const std::vector<double> recorded =
        post::resampled(records.column_values("time_s"), records.column_values("test_" + test), t);
    std::vector<double> simulated = c.column_values(channel);
    simulated.resize(n);
    r.rating[channel] = post::objective_rating(simulated, recorded);
    if (std::string(channel) == "head_y_rotation_deg") {
      const auto peak = std::max_element(recorded.begin(), recorded.end());
      r.recorded_peak_deg = *peak;
      r.recorded_peak_ms = 1e3 * t[static_cast<std::size_t>(peak - recorded.begin())];
    }
  }
  return r;
}

TEST_CASE("each NBDL volunteer test drives T1 and rates the head against its own records") {
  for (const char* name : kTests) {
    const std::string test = name;
    CAPTURE(test);
    const Rated r = rate(test);
    std::string line = "test " + test + ":";
    for (const char* channel : kChannels)
      line += " " + std::string(channel) + " " + std::to_string(r.rating.at(channel).overall) +
              " (" + r.rating.at(channel).grade + ")";
    MESSAGE(line);
    MESSAGE("  head flexion peak "
            << r.summary.at("head_rotation_peak_deg") << " deg at "
            << r.summary.at("head_rotation_peak_time_ms") << " ms (recorded " << r.recorded_peak_deg
            << " deg at " << r.recorded_peak_ms << " ms), head x accel min "
            << r.summary.at("head_x_accel_min_g") << " g; drive error " << r.drive_mm << " mm, "
            << r.drive_deg << " deg");
    // T1 goes where the test's T1 went: the drive's error under the body's reactions (about
    // 1 mm and 0.15 deg in test 1635), bounded with room.
    CHECK(r.drive_mm < 2);
    CHECK(r.drive_deg < 0.5);
    // The head flexes forward over T1 and is at its most flexed within the records' window
    // (volunteers 78-94 deg at 155-171 ms); how closely is the ratings' matter, reported in
    // docs/validation.md, not bounded here.
    CHECK(r.summary.at("head_rotation_peak_deg") > 45);
    CHECK(r.summary.at("head_rotation_peak_time_ms") > 100);
    CHECK(r.summary.at("head_rotation_peak_time_ms") < 200);
    for (const char* channel : kChannels) {
      CHECK(r.rating.at(channel).overall >= 0);
      CHECK(r.rating.at(channel).overall <= 1);
    }
  }
}

}  // namespace
}  // namespace occsim
