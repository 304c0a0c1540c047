// Where the seating search puts the feet (scenes/seating.h), as a seating engineer checks it.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/contact.h"
#include "engine/seated_pose.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"

namespace occsim {
namespace {

// Returns the gap (m) between a surface and the segment nearest to it in a seated pose.
double gap_m(const engine::SeatedPose& p, const std::string& surface) {
  for (const engine::SurfaceClearance& c : p.clearances)
    if (c.surface == surface) return c.clearance_m;
  return INFINITY;
}

TEST_CASE("the seated feet move steadily with stature, the toes resting on the toe pan") {
  // frontal_belted's passenger from 1.70 to 1.80 m (75 kg), 5 mm apart, as assembled at t = 0:
  // the toes on the 45-degree toe pan at the ankle nearest its posed 0 degrees, the heel on the
  // floor once the legs are long enough to reach both (1.74 m here; shorter, the heel is lifted,
  // less the taller the body).
  std::vector<double> heel_x_m, floor_gap_m;
  for (int mm = 1700; mm <= 1800; mm += 5) {
    const std::string stature = "occupant.stature_m=" + std::to_string(mm / 1000.0);
    const std::unique_ptr<scenes::Assembly> a = scenes::assemble(
        scenes::read_scene_file(std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml",
                                {stature, "occupant.mass_kg=75"}));
    const engine::Contacts* contacts = nullptr;
    for (const auto& e : a->elements)
      if (const auto* c = dynamic_cast<const engine::Contacts*>(e.get())) contacts = c;
    REQUIRE(contacts != nullptr);
    const engine::SeatedPose p =
        engine::seated_pose(a->model, a->articulation, a->world->state(), contacts->surfaces());
    CAPTURE(stature);
    // The search leaves 2 mm to each rest it rests on (its tolerances are micrometres; the pose's
    // gap is the nearest point of the foot's solid, the search's the lowest point of its rims).
    CHECK(std::abs(gap_m(p, "toe_pan") - 0.002) < 1e-4);
    CHECK(gap_m(p, "floor") > 0.002 - 1e-4);
    if (mm >= 1740) CHECK(gap_m(p, "floor") < 0.002 + 1e-4);
    heel_x_m.push_back(p.heel_W_m[0].x());
    floor_gap_m.push_back(gap_m(p, "floor"));
  }
  // No jumps: from one body to the next (5 mm taller) the heels move forward by at most 20 mm
  // (the steepest of the smooth trend is 16 mm, where the heel comes down onto the floor) and
  // back by at most 3 mm (the knee's 1-degree grid, where the heel is lifted). When round-off
  // chose among the ankles that rest the toes (they rest over a range of ankles) the heels moved
  // from 25 mm back to 36 mm forward. The lifted heel comes down steadily.
  for (std::size_t i = 1; i < heel_x_m.size(); ++i) {
    const double step_m = heel_x_m[i] - heel_x_m[i - 1];
    CAPTURE(i);
    CAPTURE(step_m);
    CHECK(step_m < 0.020);
    CHECK(step_m > -0.003);
    CHECK(floor_gap_m[i] <= floor_gap_m[i - 1] + 1e-4);
  }
}

}  // namespace
}  // namespace occsim
