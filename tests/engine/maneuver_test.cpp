// Maneuvers: phases in sequence, repetition, time reversal and their validation.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/maneuver.h"

namespace occsim::engine {
namespace {

using body::Joint;

std::array<Eigen::Vector3d, body::kJointCount> zeros() {
  std::array<Eigen::Vector3d, body::kJointCount> z;
  for (auto& v : z) v.setZero();
  return z;
}

// Out and back: r_elbow flexes to 1 rad over [0, 1] s and returns over [1, 2] s.
Maneuver elbow_out_and_back() {
  Maneuver m;
  MotionPhase out{Joint::r_elbow, 0.0, 1.0, {}};
  out.target_rad[0] = 1.0;
  MotionPhase back{Joint::r_elbow, 1.0, 2.0, {}};
  back.target_rad[0] = 0.0;
  m.phases = {out, back};
  return m;
}

TEST_CASE("a driven joint follows the Smith-Kane function through its phases and then holds") {
  const PrescribedMotion motion(elbow_out_and_back(), zeros());
  CHECK(motion.drives(Joint::r_elbow));
  CHECK_FALSE(motion.drives(Joint::l_elbow));
  CHECK(motion.period_s() == 2.0);
  CHECK(motion.target(Joint::r_elbow, 0.5).angles_rad.x() == doctest::Approx(0.5));
  CHECK(motion.target(Joint::r_elbow, 1.0).angles_rad.x() == doctest::Approx(1.0));
  CHECK(motion.target(Joint::r_elbow, 1.0).rates_rad_s.x() == doctest::Approx(0.0));
  // The rate at mid-move is twice the mean rate: (1 - cos pi) / T.
  CHECK(motion.target(Joint::r_elbow, 0.5).rates_rad_s.x() == doctest::Approx(2.0));
  CHECK(motion.target(Joint::r_elbow, 5.0).angles_rad.x() == doctest::Approx(0.0));
}

TEST_CASE("a repeated maneuver runs its cycles back to back and a reversed one runs backwards") {
  Maneuver m = elbow_out_and_back();
  m.repeat = 3;
  const PrescribedMotion repeated(m, zeros());
  CHECK(repeated.end_s() == 6.0);
  CHECK(repeated.target(Joint::r_elbow, 4.3).angles_rad.x() ==
        doctest::Approx(repeated.target(Joint::r_elbow, 0.3).angles_rad.x()));
  m.repeat = 1;
  m.reverse = true;
  const PrescribedMotion reversed(m, zeros());
  const PrescribedMotion forward(elbow_out_and_back(), zeros());
  for (double t : {0.2, 0.9, 1.4}) {
    CHECK(reversed.target(Joint::r_elbow, t).angles_rad.x() ==
          doctest::Approx(forward.target(Joint::r_elbow, 2.0 - t).angles_rad.x()));
    CHECK(reversed.target(Joint::r_elbow, t).rates_rad_s.x() ==
          doctest::Approx(-forward.target(Joint::r_elbow, 2.0 - t).rates_rad_s.x()));
  }
}

TEST_CASE("maneuver problems name the phase: overlap, bad times, an open loop that repeats") {
  Maneuver m = elbow_out_and_back();
  m.phases[1].start_s = 0.5;
  std::vector<ManeuverProblem> p = find_maneuver_problems(m, zeros());
  REQUIRE(p.size() == 1);
  CHECK(p[0].phase == 1);
  CHECK(p[0].key == "start_s");

  m = elbow_out_and_back();
  m.phases[0].end_s = 0.0;
  p = find_maneuver_problems(m, zeros());
  REQUIRE(p.size() == 1);
  CHECK(p[0].key == "end_s");

  m = elbow_out_and_back();
  m.phases.pop_back();
  m.repeat = 2;
  p = find_maneuver_problems(m, zeros());
  REQUIRE(p.size() == 1);
  CHECK(p[0].key == "joint");
  CHECK(p[0].message.find("r_elbow ends the cycle away from its starting angles") == 0);
}

}  // namespace
}  // namespace occsim::engine
