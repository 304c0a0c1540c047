// Every shipped scene runs with occupant.model = huston17: the crash scenes report upper-neck
// loads at the head-neck joint and lower-neck loads at the neck-chest joint; the spacewalk
// maneuvers keep momentum at zero and turn the body as hanavan15's do; the swimmers swim.
#include <doctest/doctest.h>

#include <cmath>

#include "tests/scene_runner.h"

namespace occsim {
namespace {

const std::vector<std::string> kHuston = {"occupant.model=huston17"};

TEST_CASE("every shipped crash scene runs with huston17 and reports upper and lower neck loads") {
  // Belted: the torso is held and the head swings forward on the neck alone.
  for (const auto& [file, belted] : {std::pair{"scenes/frontal_belted.toml", true},
                                     {"scenes/frontal_belted_airbag.toml", true},
                                     {"scenes/frontal_unbelted.toml", false},
                                     {"scenes/frontal_unbelted_airbag.toml", false},
                                     {"scenes/driver_belted_airbag.toml", true},
                                     {"scenes/sled_rigid_seat_belted.toml", true},
                                     {"scenes/validation/forman2009_standard_belt.toml", true},
                                     {"scenes/validation/forman2009_limited_belt.toml", true},
                                     {"scenes/validation/nbdl_15g_frontal.toml", true}}) {
    const std::string scene = file;
    CAPTURE(scene);
    const std::map<std::string, double> s = test::crash_summary(scene, kHuston);
    REQUIRE(!s.empty());  // the run completed
    CHECK(std::isfinite(s.at("hic15")));
    CHECK(s.count("nij") == 1);
    // A frontal crash pulls the head forward: both neck sections in tension.
    CHECK(s.at("neck_tension_peak_N") > 0);
    CHECK(s.at("lower_neck_tension_peak_N") > 0);
    // With the head loaded by its own inertia only (belted), the lower neck carries the upper
    // neck's moment plus the head's shear times the neck's length: more flexion moment. An
    // unbelted head that strikes the interior is loaded on the face instead.
    if (belted)
      CHECK(s.at("lower_neck_flexion_moment_peak_Nm") > s.at("neck_flexion_moment_peak_Nm"));
  }
}

TEST_CASE("huston17 maneuvers: spacewalks keep momentum at zero and turn as hanavan15's do") {
  for (const auto& [file, angle] : {std::pair{"scenes/spacewalk_pitch.toml", "pitch_deg"},
                                    {"scenes/spacewalk_roll.toml", "roll_deg"},
                                    {"scenes/spacewalk_yaw.toml", "yaw_deg"}}) {
    const std::string scene = file;
    CAPTURE(scene);
    const test::SceneRun huston = test::run_scene_file(file, kHuston);
    const test::SceneRun hanavan = test::run_scene_file(file);
    REQUIRE(huston.result.complete);
    // The free-floating tests' bounds (tests/scenes/free_floating_test.cpp).
    CHECK(huston.summary.at("angular_momentum_drift_ratio") < 1e-4);
    CHECK(huston.summary.at("com_displacement_max_m") < 1e-4);
    // The turn is geometric, set by the limbs' share of the body's inertia, which the two
    // models give within a few per cent: the same direction, within 25 %.
    CHECK(huston.summary.at(angle) == doctest::Approx(hanavan.summary.at(angle)).epsilon(0.25));
  }
}

TEST_CASE("huston17 maneuvers: the swimmers swim forward") {
  for (const char* file : {"scenes/swim_flutter.toml", "scenes/swim_vkick.toml"}) {
    const std::string scene = file;
    CAPTURE(scene);
    const test::SceneRun huston = test::run_scene_file(file, kHuston);
    const test::SceneRun hanavan = test::run_scene_file(file);
    REQUIRE(huston.result.complete);
    // The kick drives the body head-first (+x of the torso) in both models.
    CHECK(huston.summary.at("torso_speed_mps") > 0);
    CHECK(huston.summary.at("torso_speed_mps") * hanavan.summary.at("torso_speed_mps") > 0);
  }
}

}  // namespace
}  // namespace occsim
