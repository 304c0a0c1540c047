// The periodic cubic spline (engine/periodic_spline.h) against its definition and a closed form:
// through its knots, C1 across the period's wrap, and within the cubic spline's error bound of
// a sine.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/periodic_spline.h"

namespace occsim::engine {
namespace {

TEST_CASE("periodic spline: passes through its knots and repeats with its period") {
  const std::vector<double> x = {0, 0.07, 0.15, 0.25, 0.4, 0.62, 0.8};
  const std::vector<double> y = {20, 19, 14, 5, -10, -10, 18};
  const PeriodicSpline s(x, y, 1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    CHECK(s.value(x[i]) == doctest::Approx(y[i]).epsilon(1e-12));
    CHECK(s.value(x[i] + 3) == doctest::Approx(y[i]).epsilon(1e-12));
  }
  // Value and slope continuous across the wrap: the curve's one-sided values at x = 1 and 0
  // agree to the differences' rounding.
  const double h = 1e-7;
  CHECK(s.value(1 - h) == doctest::Approx(s.value(h)).epsilon(1e-5));
  CHECK(s.slope(1 - h) == doctest::Approx(s.slope(h)).epsilon(1e-5));
}

TEST_CASE("periodic spline: a sine through 16 knots, within the cubic spline's error bound") {
  const int n = 16;
  std::vector<double> x, y;
  for (int i = 0; i < n; ++i) {
    x.push_back(static_cast<double>(i) / n);
    y.push_back(std::sin(2 * M_PI * x.back()));
  }
  const PeriodicSpline s(x, y, 1);
  // |f - s| <= 5/384 h^4 max|f''''| (Hall 1968) = 5/384 (1/16)^4 (2 pi)^4 = 3.1e-4; the slope
  // within h^3 max|f''''| / 24 = 0.016.
  double worst = 0, worst_slope = 0;
  for (double t = 0; t < 1; t += 1e-3) {
    worst = std::max(worst, std::abs(s.value(t) - std::sin(2 * M_PI * t)));
    worst_slope = std::max(worst_slope, std::abs(s.slope(t) - 2 * M_PI * std::cos(2 * M_PI * t)));
  }
  CHECK(worst < 3.1e-4);
  CHECK(worst_slope < 0.016);
}

}  // namespace
}  // namespace occsim::engine
