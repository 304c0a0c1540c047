// The shipped airbag scenes against the belted and unbelted passenger without a bag: what a
// passenger airbag is for (less head travel and neck tension belted, the head held off the
// interior unbelted), FMVSS 208's HIC limit, and the bag's own gas and contact channels.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "tests/scene_runner.h"

namespace occsim {
namespace {

std::map<std::string, double> summary(const std::string& scene,
                                      const std::vector<std::string>& sets = {}) {
  std::map<std::string, double> s = test::crash_summary(scene, sets);
  REQUIRE(!s.empty());  // complete
  return s;
}

double peak(const Channels& c, const std::string& name) {
  const std::vector<double> v = c.column_values(name);
  return *std::max_element(v.begin(), v.end());
}

TEST_CASE("belted at 56 km/h, the passenger airbag shortens the head's travel and eases the neck") {
  const std::map<std::string, double> belt = summary("scenes/frontal_belted.toml");
  const std::map<std::string, double> bag = summary("scenes/frontal_belted_airbag.toml");
  for (const char* k : {"hic15", "head_peak_g", "head_excursion_x_mm", "neck_tension_peak_N", "nij",
                        "chest_3ms_g", "chest_deflection_max_mm", "shoulder_belt_upper_peak_kN"})
    MESSAGE(std::string(k) << ": belt " << belt.at(k) << ", belt and airbag " << bag.at(k));
  // The bag catches head and chest before the belt has stopped them: the head travels 20 % less
  // (MADYMO and sled studies of belted occupants report 50-100 mm less) and the neck pulls less.
  CHECK(bag.at("head_excursion_x_mm") < 0.9 * belt.at("head_excursion_x_mm"));
  CHECK(bag.at("neck_tension_peak_N") < belt.at("neck_tension_peak_N"));
  // FMVSS 208's limit; the bag need not lower HIC against a belted head that strikes nothing.
  CHECK(bag.at("hic15") < 700);
}

TEST_CASE("unbelted at 40 km/h, the passenger airbag holds the head off the interior") {
  test::SceneRun bag = test::run_scene_file("scenes/frontal_unbelted_airbag.toml");
  REQUIRE(bag.result.complete);
  test::SceneRun none = test::run_scene_file("scenes/frontal_unbelted_airbag.toml", {"airbag=[]"});
  REQUIRE(none.result.complete);
  const Channels& with = bag.result.channels;
  // Without the bag the head and chest strike the dashboard; with it nothing but the bag meets
  // the upper body (the windshield and the dashboard carry no load) and the knees still reach
  // the bolster.
  CHECK(peak(none.result.channels, "contact_dashboard_N") > 2000);
  CHECK(peak(with, "contact_windshield_N") == 0);
  CHECK(peak(with, "contact_dashboard_N") == 0);
  CHECK(peak(with, "contact_knee_bolster_N") > 1000);
  CHECK(peak(with, "airbag_passenger_head_N") > 500);
  CHECK(peak(with, "airbag_passenger_upper_torso_N") > 1000);
  const std::map<std::string, double> s =
      test::crash_summary("scenes/frontal_unbelted_airbag.toml");
  const std::map<std::string, double> n =
      test::crash_summary("scenes/frontal_unbelted_airbag.toml", {"airbag=[]"});
  MESSAGE("HIC15 with the bag " << s.at("hic15") << ", without " << n.at("hic15"));
  CHECK(s.at("hic15") < 700);
  CHECK(n.at("hic15") > 700);
}

TEST_CASE("belted with the airbag from 20 to 64 km/h: the chest deflects more with speed") {
  std::vector<std::map<std::string, double>> bag, belt;
  for (const char* speed : {"20", "40", "64"}) {
    const std::string set = std::string("pulse.speed_kmh=") + speed;
    bag.push_back(summary("scenes/frontal_belted_airbag.toml", {set}));
    belt.push_back(summary("scenes/frontal_belted.toml", {set}));
  }
  for (std::size_t i = 0; i < bag.size(); ++i)
    MESSAGE("speed " << i << ": chest deflection " << bag[i].at("chest_deflection_max_mm")
                     << " mm, head excursion " << bag[i].at("head_excursion_x_mm") << " mm (belt "
                     << belt[i].at("head_excursion_x_mm") << "), HIC15 " << bag[i].at("hic15")
                     << " (belt " << belt[i].at("hic15") << ")");
  CHECK(bag[1].at("chest_deflection_max_mm") > bag[0].at("chest_deflection_max_mm"));
  CHECK(bag[2].at("chest_deflection_max_mm") > bag[1].at("chest_deflection_max_mm"));
  // Where the head reaches the bag (40 km/h and up) it travels less than with the belt alone.
  CHECK(bag[1].at("head_excursion_x_mm") < belt[1].at("head_excursion_x_mm"));
  CHECK(bag[2].at("head_excursion_x_mm") < belt[2].at("head_excursion_x_mm"));
}

TEST_CASE("the driver at 56 km/h: the hub's bag takes the head and chest before the wheel does") {
  test::SceneRun run = test::run_scene_file("scenes/driver_belted_airbag.toml");
  REQUIRE(run.result.complete);
  const Channels& c = run.result.channels;
  const std::map<std::string, double> s = test::crash_summary("scenes/driver_belted_airbag.toml");
  for (const char* k : {"hic15", "head_excursion_x_mm", "neck_tension_peak_N", "nij", "chest_3ms_g",
                        "chest_deflection_max_mm"})
    MESSAGE(std::string(k) << " = " << s.at(k));
  CHECK(peak(c, "airbag_driver_head_N") > 500);
  CHECK(peak(c, "airbag_driver_upper_torso_N") > 1000);
  // The hands hold the rim through settling and into the crash, then let go at 400 N.
  for (const char* hand : {"grip_r_hand_N", "grip_l_hand_N"}) {
    const std::vector<double> g = c.column_values(hand);
    CHECK(g.front() > 0);
    CHECK(g.back() == 0);
    CHECK(*std::max_element(g.begin(), g.end()) <= 400);
  }
  // Belted and cushioned, the chest stays off the rim and hub: the column never strokes.
  double wheel = 0;
  for (const char* part : {"rim_upper", "rim_lower", "rim_left", "rim_right", "hub"})
    wheel = std::max(wheel, peak(c, std::string("contact_") + part + "_N"));
  CHECK(wheel < 1000);
  CHECK(peak(c, "column_steering_stroke_mm") == 0);
  CHECK(s.at("hic15") < 700);
}

TEST_CASE("the bag unfolds, fills, takes the occupant's load and vents it") {
  test::SceneRun run = test::run_scene_file("scenes/frontal_belted_airbag.toml");
  REQUIRE(run.result.complete);
  const Channels& c = run.result.channels;
  const std::vector<double> t = c.column_values("time_s");
  const std::vector<double> unfolded = c.column_values("airbag_passenger_unfolded");
  const std::vector<double> volume = c.column_values("airbag_passenger_volume_L");
  const std::vector<double> pressure = c.column_values("airbag_passenger_pressure_kPa");
  const std::vector<double> mass = c.column_values("airbag_passenger_gas_mass_g");
  const std::vector<double> vent = c.column_values("airbag_passenger_vent_flow_g_per_s");
  for (std::size_t i = 0; i < t.size(); ++i) {
    CAPTURE(t[i]);
    if (t[i] < 0.015) {  // folded until it fires
      CHECK(unfolded[i] == 0);
      CHECK(pressure[i] == doctest::Approx(0).epsilon(1e-9));
    }
    if (t[i] >= 0.0501) CHECK(unfolded[i] == 1);  // full 35 ms after firing
    CHECK(volume[i] <= 121);                      // its full 120.3 L, less what the body takes
    // Fabric holds no suction: the slack volume follows the last step's gas, and the vents'
    // flow within a step may leave it a few pascals below ambient, no more.
    CHECK(pressure[i] >= -0.01);
  }
  // The occupant presses into the full bag (the volume falls below full while it loads) and the
  // vents let the gas out: the bag holds less gas at the end than at its fullest.
  const std::size_t at_60ms = 600;
  CHECK(volume[at_60ms] < 119);
  CHECK(mass.back() < 0.9 * *std::max_element(mass.begin(), mass.end()));
  CHECK(*std::max_element(vent.begin(), vent.end()) > 100);
}

}  // namespace
}  // namespace occsim
