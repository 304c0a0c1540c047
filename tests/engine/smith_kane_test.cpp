// The Smith-Kane motion function (Huston eq. 15.5, 15.8).
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "engine/smith_kane.h"

namespace occsim::engine {
namespace {

TEST_CASE(
    "the Smith-Kane function rises from 0 to 1 with zero rate and acceleration at both ends") {
  CHECK(smith_kane_fraction(0) == 0);
  CHECK(smith_kane_fraction(1) == 1);
  CHECK(smith_kane_fraction(0.5) == doctest::Approx(0.5));
  CHECK(smith_kane_fraction_rate(0) == 0);
  CHECK(smith_kane_fraction_rate(1) == 0);
  // Near the ends the rate grows like tau^2 (Taylor expansion of 1 - cos), so the acceleration,
  // its slope, vanishes too: rate(tau) / tau -> 0.
  for (double tau : {1e-3, 1e-4}) {
    CHECK(smith_kane_fraction_rate(tau) ==
          doctest::Approx(2 * M_PI * M_PI * tau * tau).epsilon(1e-5));
    CHECK(smith_kane_fraction_rate(1 - tau) ==
          doctest::Approx(2 * M_PI * M_PI * tau * tau).epsilon(1e-5));
  }
}

TEST_CASE("the Smith-Kane rate is the derivative of the fraction") {
  const double h = 1e-6;
  for (double tau : {0.1, 0.3, 0.5, 0.77, 0.95}) {
    CAPTURE(tau);
    const double rate = (smith_kane_fraction(tau + h) - smith_kane_fraction(tau - h)) / (2 * h);
    // Central differences: error h^2 f''' ~ 1e-11 plus round-off 1e-16 / h ~ 1e-10.
    CHECK(rate == doctest::Approx(smith_kane_fraction_rate(tau)).epsilon(1e-8));
  }
}

}  // namespace
}  // namespace occsim::engine
