// Huston's spacewalk maneuvers (section 15.2): internal motion only, so momentum stays zero, the
// centre of mass stays put, and the net reorientation is geometric: reversing the maneuver
// undoes it and repeating it multiplies it.
#include <doctest/doctest.h>

#include "tests/scene_runner.h"

namespace occsim {
namespace {

// Rotation angles below 1e-3 deg count as "no rotation about that axis": the maneuvers are
// symmetric about the other axes or nearly so, and the integrator's drift is 1e-4 of the
// segments' momenta.
constexpr double kMomentumDriftLimit = 1e-4;  // the requirement

void check_conserves_momentum(const test::SceneRun& run) {
  CHECK(run.result.complete);
  CHECK(run.summary.at("angular_momentum_drift_ratio") < kMomentumDriftLimit);
  // Linear momentum: drive torques are internal, so only the integrator's O(dt) readout error
  // (1e-3 N s against segment momenta of about 10 N s) remains.
  CHECK(run.summary.at("linear_momentum_max_Ns") < 1e-2);
  // The centre of mass moves by that momentum over the body's mass and the run's duration.
  CHECK(run.summary.at("com_displacement_max_m") < 1e-4);
}

TEST_CASE("spacewalk roll: momentum stays zero and the body twists about its long axis") {
  const test::SceneRun run = test::run_scene_file("scenes/spacewalk_roll.toml");
  check_conserves_momentum(run);
  const double roll = run.summary.at("roll_deg");
  CHECK(std::abs(roll) > 5);
  // The other axes turn by less than 3 % of the roll (the arms' asymmetric swing couples a
  // little into them).
  CHECK(std::abs(run.summary.at("yaw_deg")) < 0.03 * std::abs(roll));
  CHECK(std::abs(run.summary.at("pitch_deg")) < 0.03 * std::abs(roll));
}

TEST_CASE("spacewalk roll: the time-reversed maneuver turns the body back by the same angle") {
  const test::SceneRun forward = test::run_scene_file("scenes/spacewalk_roll.toml");
  const test::SceneRun reversed =
      test::run_scene_file("scenes/spacewalk_roll.toml", {"motion.reverse=true"});
  check_conserves_momentum(reversed);
  // Geometric phase: the same loop traversed backwards gives the inverse rotation. The drives'
  // tracking error (1e-4 rad) and the integrator's drift bound the mismatch to well below 1 %.
  for (const char* axis : {"yaw_deg", "pitch_deg", "roll_deg"})
    CHECK(reversed.summary.at(axis) ==
          doctest::Approx(-forward.summary.at(axis)).epsilon(0.01).scale(0.01));
}

TEST_CASE("spacewalk roll: three repetitions turn the body three times as far") {
  const test::SceneRun once = test::run_scene_file("scenes/spacewalk_roll.toml");
  const test::SceneRun thrice =
      test::run_scene_file("scenes/spacewalk_roll.toml", {"motion.repeat=3", "sim.duration_s=6.1"});
  check_conserves_momentum(thrice);
  CHECK(thrice.summary.at("roll_deg") ==
        doctest::Approx(3 * once.summary.at("roll_deg")).epsilon(0.01));
}

TEST_CASE("spacewalk pitch: arms over the head somersault the body face-down") {
  const test::SceneRun run = test::run_scene_file("scenes/spacewalk_pitch.toml");
  check_conserves_momentum(run);
  // Face-down is a negative rotation about SAE y (which points right). The maneuver is
  // symmetric about the sagittal plane, so yaw and roll stay at round-off.
  CHECK(run.summary.at("pitch_deg") < -5);
  CHECK(std::abs(run.summary.at("yaw_deg")) < 1e-6);
  CHECK(std::abs(run.summary.at("roll_deg")) < 1e-6);
}

TEST_CASE("spacewalk yaw: a right arm and leg loop cartwheels the body about its forward axis") {
  const test::SceneRun run = test::run_scene_file("scenes/spacewalk_yaw.toml");
  check_conserves_momentum(run);
  // Huston: an arm maneuver gives only a small turn, repeated as often as needed. The loop lies
  // in the frontal plane, so pitch and roll stay at round-off.
  CHECK(std::abs(run.summary.at("yaw_deg")) > 0.3);
  CHECK(std::abs(run.summary.at("pitch_deg")) < 1e-6);
  CHECK(std::abs(run.summary.at("roll_deg")) < 1e-6);
}

}  // namespace
}  // namespace occsim
