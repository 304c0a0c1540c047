// Haffner's lower-thorax pendulum (scenes/validation/haffner1996_pendulum.toml, a case of occsim
// validate), stepped by the engine with the whole body: what the impactor loses, the body gains.
#include <doctest/doctest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "tests/scene_runner.h"

namespace occsim {
namespace {

TEST_CASE("the pendulum's momentum goes into the struck body, less the seat's friction") {
  const test::SceneRun run =
      test::run_scene_file("scenes/validation/haffner1996_pendulum.toml",
                           {"output.channels=[\"segments\", \"whole_body\", \"crash\"]"});
  std::vector<std::vector<double>> columns;
  for (const char* name : {"time_s", "impactor_force_unfiltered_N", "impactor_speed_mps",
                           "momentum_x_Ns", "contact_seat_cushion_N", "contact_floor_N"}) {
    columns.push_back(run.result.channels.column_values(name));
    CAPTURE(name);
    REQUIRE(!columns.back().empty());
  }
  const auto& [t, force, speed, p_x, seat, floor] =
      std::tie(columns[0], columns[1], columns[2], columns[3], columns[4], columns[5]);
  // The first sample after the face has let go.
  std::size_t end = 1;
  while (end < force.size() && !(force[end] == 0 && force[end - 1] > 0)) ++end;
  REQUIRE(end < force.size());
  const double dt = t[1] - t[0];
  // Along the impactor's axis (-x) the body's only loads besides the impactor's are the seat's
  // and the floor's friction, at most mu N each (the scene's 0.3 and 0.5; gravity and the
  // contacts' normal forces are vertical): their impulse bounds the difference.
  double friction_Ns = 0;
  for (std::size_t i = 0; i < end; ++i) friction_Ns += (0.3 * seat[i] + 0.5 * floor[i]) * dt;
  const double impactor_lost_Ns = 23.5 * (speed[0] - speed[end]);
  const double body_gained_Ns = -(p_x[end] - p_x[0]);
  MESSAGE("impactor lost " << impactor_lost_Ns << " N s, body gained " << body_gained_Ns
                           << " N s, friction at most " << friction_Ns << " N s, contact "
                           << 1e3 * t[end] << " ms");
  CHECK(impactor_lost_Ns > 50);  // most of its 101 N s: the torso takes it in the 40 ms
  CHECK(std::abs(body_gained_Ns - impactor_lost_Ns) <= friction_Ns);
}

}  // namespace
}  // namespace occsim
