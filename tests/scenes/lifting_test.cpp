// Huston's weight lift (section 15.3) on the Earth and the Moon: what the seed says must show,
// and the closed forms behind it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "tests/scene_runner.h"

namespace occsim {
namespace {

constexpr double kBodyAndLoad_kg = 79.8323 + 2.26796;  // the scene's 176 lb man and 5 lb weight
constexpr double kEarth_mps2 = 9.80665, kMoon_mps2 = 1.62;

const test::SceneRun& earth() {
  static const test::SceneRun run = test::run_scene_file("scenes/lifting_earth.toml");
  return run;
}
const test::SceneRun& moon() {
  static const test::SceneRun run = test::run_scene_file("scenes/lifting_moon.toml");
  return run;
}

TEST_CASE("lift: H is the same on the Earth and the Moon, V differs by the weight change") {
  REQUIRE(earth().result.complete);
  REQUIRE(moon().result.complete);
  const auto column = [](const test::SceneRun& r, const char* name) {
    return r.result.channels.column_values(name);
  };
  const std::vector<double> he = column(earth(), "reaction_horizontal_N");
  const std::vector<double> hm = column(moon(), "reaction_horizontal_N");
  const std::vector<double> ve = column(earth(), "reaction_vertical_N");
  const std::vector<double> vm = column(moon(), "reaction_vertical_N");
  REQUIRE(he.size() == hm.size());
  const double h_peak = earth().summary.at("reaction_horizontal_peak_N");
  // The arms' swing is prescribed, so its inertia forces do not depend on gravity: H alike
  // within the 2 % of its peak (measured: 0.06 %, the servos' tracking under the two
  // loads). V = m (g + a_z): the same motion, less weight by m (g_E - g_M), within 0.5 %
  // (measured: 0.02 %). From 50 ms on: settling ends on the kinetic energy, which the stiff holds
  // keep tiny while they still take up the weight (V(0) is 1.7 % high on the Earth).
  const double weight_change_N = kBodyAndLoad_kg * (kEarth_mps2 - kMoon_mps2);
  double h_worst = 0, v_worst = 0;
  for (std::size_t i = 50; i < he.size(); ++i) {
    h_worst = std::max(h_worst, std::abs(he[i] - hm[i]));
    v_worst = std::max(v_worst, std::abs((ve[i] - vm[i]) - weight_change_N));
  }
  CHECK(h_worst <= 0.02 * h_peak);
  CHECK(v_worst <= 0.005 * weight_change_N);
  CHECK(moon().summary.at("reaction_horizontal_peak_N") == doctest::Approx(h_peak).epsilon(0.02));
}

TEST_CASE("lift: standing still, the feet carry the weight right below the centre of mass") {
  const Channels& c = earth().result.channels;
  // At 90 ms, standing still before the lift (the scene's first 0.1 s; samples every 1 ms).
  const std::size_t i = 90;
  const double v0 = c.column_values("reaction_vertical_N")[i];
  const double h0 = c.column_values("reaction_horizontal_N")[i];
  const double d0 = c.column_values("reaction_line_m")[i];
  // At rest the reaction is the weight (the servos hold the pose to 1e-4 of it) and passes
  // through the centre of mass, which lies below the shoulders: every one of Huston's segment
  // origins is on the body's frontal plane (x = 0), and so every centre of mass standing.
  CHECK(v0 == doctest::Approx(kBodyAndLoad_kg * kEarth_mps2).epsilon(1e-3));
  CHECK(std::abs(h0) < 1e-3 * v0);
  CHECK(std::abs(d0) < 1e-3);  // 1 mm
}

TEST_CASE("lift: on the Moon he would lift himself off; on both, d passes the foot length") {
  // Huston: the inertia forces of the weight and the arms lift the man off the Moon's surface,
  // and d exceeds the foot length, so he would lose his balance without leaning back.
  CHECK(moon().summary.at("reaction_vertical_min_N") < 0);
  CHECK(earth().summary.at("reaction_vertical_min_N") > 0);
  for (const test::SceneRun* r : {&earth(), &moon()})
    CHECK(r->summary.at("reaction_line_max_m") > r->summary.at("foot_length_m"));
  CHECK(earth().summary.at("reaction_vertical_max_N") > kBodyAndLoad_kg * kEarth_mps2);
}

}  // namespace
}  // namespace occsim
