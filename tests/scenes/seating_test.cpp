// Where the seating search puts the feet (scenes/seating.h), as a seating engineer checks it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/contact.h"
#include "engine/seated_pose.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"
#include "tests/scene_runner.h"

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

TEST_CASE("a tall occupant's feet come to rest on the toe pan instead of rocking on it") {
  // frontal_belted's p95, let go in his seated pose without settling or a pulse: his heels clear
  // the floor, and his toes rest on the 45-degree toe pan (about 90 N), held there by friction
  // near its limit. At rest a contact's force changes only as the body creeps: over the last
  // 0.3 s of 1 s, by under 1 N in any 1 ms (it drifts by under 0.1 N). With the damping ramped in
  // only by the elastic force the feet had 1-5 % of the toe pan's damping and rocked and slipped
  // at 90 Hz, the toe pan's force swinging between 0 and 360 N, 212 N in 1 ms. With the contact's
  // elastic force the deepest probe's, not the probes' weighted mean (engine/contact.h), the foot
  // rocked in a limit cycle with his joints scaled to his mass (the default), or with the p50's
  // joints seated 10 or 20 mm further forward: the toe pan 35-183 N at 50-65 Hz, up to 52 N in
  // 1 ms.
  const std::vector<std::vector<std::string>> variants = {
      {},
      {"occupant.seat_track_m=0.01"},
      {"occupant.joint_scaling=none"},
      {"occupant.joint_scaling=none", "occupant.seat_track_m=0.01"},
      {"occupant.joint_scaling=none", "occupant.seat_track_m=0.02"}};
  for (const std::vector<std::string>& variant : variants) {
    std::vector<std::string> sets = {"occupant.subject=p95", "settle.max_s=0",
                                     "pulse.shape=none",     "pulse.speed_kmh=0",
                                     "pulse.crush_m=0",      "sim.duration_s=1.0"};
    sets.insert(sets.end(), variant.begin(), variant.end());
    std::string name;
    for (const std::string& v : variant) name += v + " ";
    CAPTURE(name);
    const test::SceneRun run = test::run_scene_file("scenes/frontal_belted.toml", sets);
    REQUIRE(run.result.complete);
    const std::vector<double> t = run.result.channels.column_values("time_s");
    for (const std::string surface : {"toe_pan", "seat_cushion"}) {
      CAPTURE(surface);
      const std::vector<double> f = run.result.channels.column_values("contact_" + surface + "_N");
      double most_N = 0, least_N = INFINITY;
      for (std::size_t i = 0; i + 10 < f.size(); ++i) {
        if (t[i] < 0.7) continue;
        most_N = std::max(most_N, std::abs(f[i + 10] - f[i]));
        least_N = std::min(least_N, f[i]);
      }
      CHECK(least_N > 50);  // resting on it
      CHECK(most_N < 1);
    }
  }
}

}  // namespace
}  // namespace occsim
