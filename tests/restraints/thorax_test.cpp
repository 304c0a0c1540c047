// The chest under the belt against its law: hysteresis, rate dependence, the PMHS calibration,
// and the sternum point's balance of belt push and thorax resistance.
#include <doctest/doctest.h>

#include <cmath>

#include "restraints/belt.h"
#include "restraints/thorax.h"

namespace occsim::restraints {
namespace {

TEST_CASE("unloading along the steeper line dissipates 1 - 1/r of a linear loading's work") {
  ThoraxSpec spec;
  spec.deflection_m = {0.05};
  spec.force_N = {2000};
  spec.unloading_ratio = 3;
  spec.damping_Ns_per_m = 0;
  Thorax chest(spec);
  double loading_J = 0, unloading_J = 0;
  const int n = 5000;
  for (int i = 1; i <= n; ++i) {  // to 50 mm and back, by the trapezoid rule
    const double d0 = 0.05 * (i - 1) / n, d1 = 0.05 * i / n;
    loading_J += 0.5 * (chest.force_N(d0, 0) + chest.force_N(d1, 0)) * (d1 - d0);
    chest.accept(d1);
  }
  for (int i = n - 1; i >= 0; --i) {
    const double d0 = 0.05 * (i + 1) / n, d1 = 0.05 * i / n;
    unloading_J += 0.5 * (chest.force_N(d0, 0) + chest.force_N(d1, 0)) * (d0 - d1);
    chest.accept(d1);
  }
  CHECK(loading_J == doctest::Approx(0.5 * 2000 * 0.05).epsilon(1e-6));
  // The trapezoid rule is exact on the straight pieces: only the kink at the zero crossing
  // costs, less than one 10 um step of 2 kN.
  CHECK(1 - unloading_J / loading_J == doctest::Approx(2.0 / 3).epsilon(1e-3));
}

TEST_CASE("the thorax's resistance grows with the rate of deflection") {
  Thorax chest(ThoraxSpec{});
  chest.accept(0.01);
  const double c = ThoraxSpec{}.damping_Ns_per_m;
  // 1 mm in 0.1 ms is 10 m/s: c times 10 m/s above the quasi-static force.
  CHECK(chest.force_N(0.011, 1e-4) - chest.force_N(0.011, 0) == doctest::Approx(c * 10));
}

TEST_CASE("the default chest meets the PMHS diagonal-belt band of Kent et al. 2004") {
  // 0.7-2.4 kN at 19-58 mm (the note's crash-reference.md): a quasi-static secant between
  // 35 and 43 N/mm across it (0.7 kN / 19 mm = 37 N/mm, 2.4 kN / 58 mm = 41 N/mm, widened by
  // 5 % for the band's spread).
  const Thorax chest(ThoraxSpec{});
  for (double d : {0.019, 0.03, 0.04, 0.05, 0.058}) {
    CAPTURE(d);
    const double secant_N_per_mm = chest.force_N(d, 0) / (1e3 * d);
    CHECK(secant_N_per_mm > 35);
    CHECK(secant_N_per_mm < 43);
  }
}

TEST_CASE("the sternum point sinks until the belt's push balances the thorax") {
  // A belt from an anchor behind and to the left over a chest point at the body's centre to an
  // anchor behind and to the right; the body moves forward (+x) into it.
  BeltSpec b;
  b.name = "chest";
  BeltPoint sternum{0, {0, 0, 0}, "chest_left"};
  sternum.chest = true;
  b.points = {{-1, {-0.3, -0.5, 0}, "anchor"}, sternum, {-1, {-0.3, 0.5, 0}, "anchor"}};
  b.span_names = {"left", "right"};
  b.material = {{1.0}, {1e5}};
  b.damping_Ns_per_m = 0;
  ThoraxSpec spec;
  spec.damping_Ns_per_m = 0;
  spec.depth_m = 0.2;
  Belts belts({b}, nullptr, spec);
  engine::Loads loads = engine::Loads::zero(1);
  auto at = [](double x, double t) {
    engine::BodyState s;
    s.time_s = t;
    s.links.push_back({Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, 0, 0),
                       Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
    s.joints.resize(1);
    return s;
  };
  belts.add_loads(at(0, 0), loads);
  loads.clear();
  belts.add_loads(at(0.05, 1e-4), loads);
  const double d = belts.chest_deflection_m();
  CHECK(d > 0.001);
  CHECK(d < 0.05);  // the belt stretches too
  // The body feels the belt's push, which the thorax holds: F = K(d).
  const Thorax law(spec);
  CHECK(-loads.force_W_N[0].x() == doctest::Approx(law.force_N(d, 0)).epsilon(1e-5));
  // And the spans' tension is the webbing's at the sunk point's geometry.
  const double l = std::hypot(0.3 + 0.05 - d, 0.5);
  const double l0 = std::hypot(0.3, 0.5);
  CHECK(belts.tension_N(0, 0) == doctest::Approx(1e5 * (l / l0 - 1)).epsilon(1e-5));
}

}  // namespace
}  // namespace occsim::restraints
