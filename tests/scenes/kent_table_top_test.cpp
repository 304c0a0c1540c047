// Kent 2004's table-top belt loading (scenes/validation/kent2004_diagonal_belt.toml, a case of
// occsim validate): the supine body on the rigid table, a diagonal belt drawn down at both ends.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "tests/scene_runner.h"

namespace occsim {
namespace {

TEST_CASE("Kent's table carries the body's weight and the belt's pull once the actuator holds") {
  const test::SceneRun run = test::run_scene_file("scenes/validation/kent2004_diagonal_belt.toml");
  const Channels& c = run.result.channels;
  const std::vector<double> table = c.column_values("contact_table_N");
  const std::vector<double> belt = c.column_values("belt_kent_on_body_unfiltered_N");
  const std::vector<double> chest = c.column_values("chest_deflection_unfiltered_mm");
  REQUIRE(!table.empty());
  // The p50's weight: its segments' masses sum to 73.4366 kg (occsim body --subject p50).
  const double weight_N = 73.4366 * 9.80665;
  // Not checked at t = 0: the settled body still rings on the rigid table (settling ends at
  // 0.05 J of kinetic energy; without the belt the table's reaction swings between 620 and
  // 1100 N over the next 50 ms, its mean 2 % above the weight), so one instant's reaction is not
  // the weight (it was within 1 % by chance, and 40 % off when settled to 0.01 J).
  // Held from 60 ms, the body is still: the table's reaction is the weight plus the belt's pull
  // (both ends drawn straight down). 2 %: the resultant is not exactly vertical (the slot's span
  // and the friction along the body lean it) and the table's friction adds to its magnitude.
  const std::size_t last = table.size() - 1;
  MESSAGE("table " << table[last] << " N, belt on body " << belt[last] << " N, weight " << weight_N
                   << " N, chest deflection " << chest[last] << " mm");
  CHECK(table[last] == doctest::Approx(weight_N + belt[last]).epsilon(0.02));
  // The chest deflects while the belt is drawn and keeps its deflection while it is held.
  const double at_60ms = chest[600], most = *std::max_element(chest.begin(), chest.end());
  CHECK(chest[300] > 0.3 * at_60ms);
  CHECK(at_60ms > 10);
  CHECK(chest[last] == doctest::Approx(most).epsilon(0.05));
}

}  // namespace
}  // namespace occsim
