// Where every shipped scene's occupant starts (scenes/assembly.h): the joints its posture and
// its joint_angles_deg set, seated where it is seated, before any step.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "engine/joint_angles.h"
#include "engine/joint_resistance.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Checks that each joint of the assembled occupant starts within its range of motion.
void check_starts_within_ranges(const std::string& file, const std::vector<std::string>& sets) {
  const scenes::Scene scene =
      scenes::read_scene_file(std::string(OCCSIM_SOURCE_DIR) + "/" + file, sets);
  const std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
  for (body::Joint j : body::joints_of(scene.occupant.model)) {
    const Eigen::Vector3d& angles_rad = a->seated.joint_angles_rad[body::index_of(j)];
    const engine::JointResistance& r = scene.joints[body::index_of(j)];
    for (int axis = 0; axis < 3; ++axis) {
      const std::string joint_axis =
          std::string(body::name_of(j)) + " " + engine::anatomical_axis_name(axis);
      CAPTURE(joint_axis);
      const double a_deg = angles_rad[axis] * kRadToDeg;
      CAPTURE(a_deg);
      // 1e-6 degrees: the round-off of building a posture's angles from its directions.
      CHECK(a_deg >= engine::range_limit(r.axes[axis], 0, angles_rad).limit_rad * kRadToDeg - 1e-6);
      CHECK(a_deg <= engine::range_limit(r.axes[axis], 1, angles_rad).limit_rad * kRadToDeg + 1e-6);
    }
  }
}

TEST_CASE("every shipped scene's occupant starts with each joint within its range of motion") {
  // A start past a range meets the stop's moment at t = 0: the driver's wrists once started at
  // -124 degrees of flexion (range -70), their stops at 1.9 kN m, because the joints a scene did
  // not set took the posture's directions in the world instead of its joint angles.
  std::vector<std::string> files = test::source_scene_files("scenes");
  for (const std::string& f : test::source_scene_files("scenes/validation")) files.push_back(f);
  CHECK(files.size() >= 20);
  for (const std::string& file : files) {
    CAPTURE(file);
    check_starts_within_ranges(file, {});
  }
}

TEST_CASE("the crash scenes' small and large occupants start within their ranges too") {
  for (const char* file :
       {"scenes/frontal_belted.toml", "scenes/driver_belted_airbag.toml",
        "scenes/sled_rigid_seat_belted.toml", "scenes/validation/forman2009_standard_belt.toml"})
    for (const char* subject : {"p5", "p95"}) {
      CAPTURE(file);
      CAPTURE(subject);
      check_starts_within_ranges(file, {std::string("occupant.subject=") + subject});
    }
}

}  // namespace
}  // namespace occsim
