// Scene files: defaults, the resolved scene, overrides.
#include <doctest/doctest.h>

#include <filesystem>

#include "scenes/scene_file.h"
#include "scenes/scene_writer.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

const char* const kShippedScenes[] = {"scenes/spacewalk_yaw.toml", "scenes/spacewalk_pitch.toml",
                                      "scenes/spacewalk_roll.toml", "scenes/swim_vkick.toml",
                                      "scenes/swim_flutter.toml"};

TEST_CASE("an empty scene is valid: every key has a default") {
  const scenes::Scene s = scenes::parse_scene("", "empty.toml", {});
  CHECK(s.name == "empty");
  CHECK(s.occupant.subject == "p50");
  CHECK(s.sim.time_step_s == 1e-4);
  CHECK(s.sim.gravity_mps2.z() == doctest::Approx(9.80665));
  CHECK(s.motion.phases.empty());
  CHECK_FALSE(s.drag.enabled);
}

TEST_CASE("the default joint resistance gives every joint a range, stiffness and damping") {
  for (body::Joint j : body::all_joints()) {
    CAPTURE(body::name_of(j));
    const engine::JointResistance& r = scenes::default_joint_resistance()[body::index_of(j)];
    CHECK(r.damping_Nms_per_rad > 0);
    CHECK(r.stop_stiffness_Nm_per_rad > 0);
    for (const engine::AxisResistance& a : r.axes) {
      CHECK(a.min_rad < a.max_rad);
      CHECK(a.min_rad <= a.neutral_rad);
      CHECK(a.neutral_rad <= a.max_rad);
      CHECK(a.stiffness_Nm_per_rad > 0);
    }
  }
  // Knees and elbows do not hyperextend.
  for (body::Joint j : {body::Joint::r_knee, body::Joint::l_elbow})
    CHECK(scenes::default_joint_resistance()[body::index_of(j)].axes[0].min_rad == 0);
}

TEST_CASE("the resolved scene reads back to the same scene") {
  for (const char* path : kShippedScenes) {
    CAPTURE(path);
    const std::string text = test::read_source_file(path);
    const scenes::Scene s = scenes::parse_scene(text, path, {});
    const std::string resolved = scenes::resolved_scene_toml(s);
    const scenes::Scene again = scenes::parse_scene(resolved, path, {});
    CHECK(scenes::resolved_scene_toml(again) == resolved);
  }
}

TEST_CASE("overrides set numbers, strings without quotes, arrays and array elements") {
  const std::string text = test::read_source_file("scenes/spacewalk_roll.toml");
  const scenes::Scene s = scenes::parse_scene(
      text, "scenes/spacewalk_roll.toml",
      {"sim.duration_s=0.5", "occupant.subject=p95", "sim.gravity_mps2=[0, 0, 1.62]",
       "motion.phase.2.abduction_deg=30", "joints.r_knee.flexion.max_deg=120"});
  CHECK(s.sim.duration_s == 0.5);
  CHECK(s.occupant.subject == "p95");
  CHECK(s.sim.gravity_mps2.z() == 1.62);
  CHECK(*s.motion.phases[3].target_rad[1] == doctest::Approx(30 * M_PI / 180));
  CHECK(s.joints[body::index_of(body::Joint::r_knee)].axes[0].max_rad ==
        doctest::Approx(120 * M_PI / 180));
}

}  // namespace
}  // namespace occsim
