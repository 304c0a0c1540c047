// Swimming with the drag of Huston eq. 15.7 (section 15.5).
#include <doctest/doctest.h>

#include "tests/scene_runner.h"

namespace occsim {
namespace {

TEST_CASE("the V-kick advances the supine swimmer at the speed Huston reports") {
  const test::SceneRun run = test::run_scene_file("scenes/swim_vkick.toml");
  REQUIRE(run.result.complete);
  const double speed = run.summary.at("torso_speed_mps");
  MESSAGE("V-kick steady torso speed " << speed << " m/s; Huston: about 10 in/s = 0.254 m/s");
  // Huston gives "approximately 10 in/s" from Gallenstein's model, whose drag coefficients and
  // segment data differ from ours; agreement within 30 % is what the comparison can support.
  CHECK(speed == doctest::Approx(0.254).epsilon(0.3));
}

TEST_CASE("removing the feet from the drag model reduces a flutter kick's advance") {
  const test::SceneRun with_feet = test::run_scene_file("scenes/swim_flutter.toml");
  const test::SceneRun without_feet = test::run_scene_file(
      "scenes/swim_flutter.toml",
      {"drag.segments=[\"head\", \"upper_torso\", \"lower_torso\", \"r_hand\", \"l_hand\", "
       "\"r_upper_arm\", \"l_upper_arm\", \"r_forearm\", \"l_forearm\", \"r_thigh\", "
       "\"l_thigh\", \"r_shank\", \"l_shank\"]"});
  const double v_feet = with_feet.summary.at("torso_speed_mps");
  const double v_none = without_feet.summary.at("torso_speed_mps");
  MESSAGE("flutter kick: " << v_feet << " m/s with feet, " << v_none << " m/s without ("
                           << 100 * (1 - v_none / v_feet) << " % less; Huston: nearly 90 %)");
  CHECK(v_feet > 0);
  CHECK(v_none < v_feet);
}

}  // namespace
}  // namespace occsim
