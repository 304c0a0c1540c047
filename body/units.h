// The one place where Hanavan's report units (inches, pounds, slugs) and Huston's appendix units
// (inches, feet, pounds) meet SI.
//
// Everything inside occsim is SI. Hanavan (1964) works in inches and pounds, turns weight into
// mass with g = 32.2 ft/s^2 (so his "slug" is lb/32.2) and prints inertia in slug*ft^2. To
// reproduce his Table IV, reports convert SI results with his arithmetic, in this file only.
#pragma once

namespace occsim::body::units {

inline constexpr double kMetresPerInch = 0.0254;          // exact (1959 international inch)
inline constexpr double kKilogramsPerPound = 0.45359237;  // exact (avoirdupois pound)
inline constexpr double kMetresPerFoot = 12.0 * kMetresPerInch;
inline constexpr double kHanavanGravity_ft_per_s2 = 32.2;  // Hanavan's SM = SW / 32.2
// Kilograms in one of Hanavan's slugs: a segment weighing 32.2 lb has a mass of one such slug.
inline constexpr double kKilogramsPerHanavanSlug = kHanavanGravity_ft_per_s2 * kKilogramsPerPound;
// Hanavan's water density C2 = 62.427 lb/ft^3 (program MODEL), for specific gravities.
inline constexpr double kWaterDensity_kg_per_m3 =
    62.427 * kKilogramsPerPound / (kMetresPerFoot * kMetresPerFoot * kMetresPerFoot);

// Returns a length in metres given inches.
constexpr double metres_from_inches(double length_in) { return length_in * kMetresPerInch; }
// Returns a length in metres given feet.
constexpr double metres_from_feet(double length_ft) { return length_ft * kMetresPerFoot; }
// Returns a length in inches given metres.
constexpr double inches_from_metres(double length_m) { return length_m / kMetresPerInch; }
// Returns a mass in kilograms given a weight in pounds (standard gravity).
constexpr double kilograms_from_pounds(double weight_lb) { return weight_lb * kKilogramsPerPound; }
// Returns a weight in pounds given a mass in kilograms.
constexpr double pounds_from_kilograms(double mass_kg) { return mass_kg / kKilogramsPerPound; }
// Returns a moment of inertia in Hanavan's slug*ft^2 (Table IV) given kg*m^2.
constexpr double slug_ft2_from_kg_m2(double inertia_kg_m2) {
  return inertia_kg_m2 / (kKilogramsPerHanavanSlug * kMetresPerFoot * kMetresPerFoot);
}
// Returns a moment of inertia in Hanavan's slug*in^2 (his segment tables) given kg*m^2.
constexpr double slug_in2_from_kg_m2(double inertia_kg_m2) {
  return inertia_kg_m2 / (kKilogramsPerHanavanSlug * kMetresPerInch * kMetresPerInch);
}
// Returns a mass in Hanavan's slugs (lb / 32.2) given kilograms.
constexpr double hanavan_slugs_from_kg(double mass_kg) {
  return mass_kg / kKilogramsPerHanavanSlug;
}

inline constexpr double kPi = 3.14159265358979323846;
// Returns radians given degrees.
constexpr double radians_from_degrees(double angle_deg) { return angle_deg * kPi / 180.0; }
// Returns degrees given radians.
constexpr double degrees_from_radians(double angle_rad) { return angle_rad * 180.0 / kPi; }

}  // namespace occsim::body::units
