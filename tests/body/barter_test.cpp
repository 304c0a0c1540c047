// Barter's regressions with Hanavan's proportional correction.
#include "body/barter.h"

#include <doctest/doctest.h>

#include <initializer_list>

#include "body/units.h"

using namespace occsim::body;

TEST_CASE("Barter groups sum to the body mass after the proportional correction") {
  for (double weight_lb : {120.0, 161.9, 200.8, 240.0}) {
    const double mass_kg = units::kilograms_from_pounds(weight_lb);
    const BarterMasses b = barter_masses(mass_kg);
    const double sum = b.head_neck_trunk_kg + b.upper_arms_kg + b.forearms_kg + b.hands_kg +
                       b.upper_legs_kg + b.lower_legs_kg + b.feet_kg;
    CAPTURE(weight_lb);
    CHECK(sum == doctest::Approx(mass_kg).epsilon(1e-14));  // exact to rounding
  }
}

TEST_CASE("Barter groups keep the ratios of the uncorrected regressions") {
  // At W = 161.9 lb: HNT = .47 W + 12 = 88.093 lb and BF = .02 W + 1.5 = 4.738 lb, both scaled by
  // the same factor W / sum(regressions).
  const double w = 161.9;
  const BarterMasses b = barter_masses(units::kilograms_from_pounds(w));
  CHECK(b.head_neck_trunk_kg / b.feet_kg ==
        doctest::Approx((0.47 * w + 12.0) / (0.02 * w + 1.5)).epsilon(1e-13));
  const double raw_sum_lb = 0.47 * w + 12.0 + 0.08 * w - 2.9 + 0.04 * w - 0.5 + 0.01 * w + 0.7 +
                            0.18 * w + 3.2 + 0.11 * w - 1.9 + 0.02 * w + 1.5;
  CHECK(units::pounds_from_kilograms(b.upper_arms_kg) ==
        doctest::Approx((0.08 * w - 2.9) * w / raw_sum_lb).epsilon(1e-13));
}

TEST_CASE("Barter minimum body mass is where the upper-arm regression vanishes") {
  CHECK(units::pounds_from_kilograms(barter_minimum_body_mass_kg()) ==
        doctest::Approx(2.9 / 0.08).epsilon(1e-13));
}
