#include "body/barter.h"

#include <algorithm>
#include <array>

#include "body/units.h"

namespace occsim::body {
namespace {

// One regression W_segment_lb = slope * W_lb + intercept_lb. Slopes are dimensionless, so in SI
// only the intercept is converted.
struct Regression {
  double slope;
  double intercept_lb;
  double mass_kg(double body_mass_kg) const {
    return slope * body_mass_kg + units::kilograms_from_pounds(intercept_lb);
  }
};

// Hanavan (1964) Eq. 1a-1g, from Barter (1957).
constexpr Regression kHeadNeckTrunk{.47, 12.0};  // (1a) HNT
constexpr Regression kUpperArms{.08, -2.9};      // (1b) BUA
constexpr Regression kForearms{.04, -0.5};       // (1c) BFO
constexpr Regression kHands{.01, 0.7};           // (1d) BH
constexpr Regression kUpperLegs{.18, 3.2};       // (1e) BUL
constexpr Regression kLowerLegs{.11, -1.9};      // (1f) BLL
constexpr Regression kFeet{.02, 1.5};            // (1g) BF
constexpr std::array<Regression, 7> kAll = {kHeadNeckTrunk, kUpperArms, kForearms, kHands,
                                            kUpperLegs,     kLowerLegs, kFeet};

}  // namespace

BarterMasses barter_masses(double body_mass_kg) {
  double sum_kg = 0;
  for (const Regression& r : kAll) sum_kg += r.mass_kg(body_mass_kg);
  // Hanavan distributes W - sum proportionally: every group is scaled by WR1 = W / sum.
  const double scale = body_mass_kg / sum_kg;
  return {kHeadNeckTrunk.mass_kg(body_mass_kg) * scale, kUpperArms.mass_kg(body_mass_kg) * scale,
          kForearms.mass_kg(body_mass_kg) * scale,      kHands.mass_kg(body_mass_kg) * scale,
          kUpperLegs.mass_kg(body_mass_kg) * scale,     kLowerLegs.mass_kg(body_mass_kg) * scale,
          kFeet.mass_kg(body_mass_kg) * scale};
}

double barter_minimum_body_mass_kg() {
  double min_kg = 0;
  for (const Regression& r : kAll)
    if (r.intercept_lb < 0)
      min_kg = std::max(min_kg, -units::kilograms_from_pounds(r.intercept_lb) / r.slope);
  return min_kg;
}

}  // namespace occsim::body
