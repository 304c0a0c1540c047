// A subject from stature and mass alone, for users without Hanavan's 25 measurements:
//   1. Proportions: the composite subjects' 25 dimensions (Hanavan Table IV, p5..p95)
//      interpolated linearly in stature between the two composites that bracket the requested
//      stature; outside p5..p95, the nearest end composite.
//   2. Lengths and heights (STAT, SHLDH, SUBH, TROCH, TIBH, UPARL, FOARL, SPHYH, FOOTL, SITH)
//      and the head circumference (the skull does not grow with body mass) scale by
//      s = stature / the proportions' stature (1 inside p5..p95).
//   3. Breadths, depths and the other girths scale by one factor g, chosen so that the segment
//      solids at the proportions' segment densities (their Barter mass over their solid's
//      volume) weigh the requested mass: sum_i rho_i V_i(s, g) = mass, solved by bisection (each
//      V_i grows with g; nearly V_i ~ s g^2). W is the requested mass.
// Recovering an inner composite from the others (leave one out) is within 1.5 % on every
// segment mass and 9 mm on every joint centre (tests/body/stature_mass_subject_test.cpp).
#pragma once

#include <vector>

#include "body/anthropometry.h"

namespace occsim::body {

// Requests outside these bounds are no living adult: statures of adults (the shortest and
// tallest 0.01 % lie near 1.35 m and 2.10 m) and body-mass indices from severe starvation
// (below 13 kg/m^2 is not survived for long) to class III obesity at its extreme.
inline constexpr double kMinStature_m = 1.30;
inline constexpr double kMaxStature_m = 2.20;
inline constexpr double kMinBodyMassIndex_kg_per_m2 = 13.0;
inline constexpr double kMaxBodyMassIndex_kg_per_m2 = 60.0;

// Returns what is wrong with a stature and mass request, empty if nothing: symbols "stature_m"
// and "mass_kg", messages with the allowed range in SI.
std::vector<DimensionProblem> stature_mass_problems(double stature_m, double mass_kg);

// Returns the subject of this stature (m) and mass (kg) built from `composites` (at least two,
// any order) by the rule above. The request must have no stature_mass_problems.
Anthropometry subject_from_stature_mass(double stature_m, double mass_kg,
                                        std::vector<Anthropometry> composites);

}  // namespace occsim::body
