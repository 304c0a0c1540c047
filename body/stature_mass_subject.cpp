#include "body/stature_mass_subject.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "body/hanavan_design.h"

namespace occsim::body {
namespace {

// The dimensions that scale with stature; every other length scales with the girth factor.
bool scales_with_stature(std::string_view symbol) {
  for (std::string_view s : {"STAT", "SHLDH", "SUBH", "TROCH", "TIBH", "UPARL", "FOARL", "SPHYH",
                             "FOOTL", "SITH", "HEADC"})
    if (s == symbol) return true;
  return false;
}

std::string shown(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// Returns the composites' dimensions interpolated at `stature_m` (the end composite outside).
Anthropometry proportions_at(double stature_m, const std::vector<Anthropometry>& by_stature) {
  std::size_t i = 0;
  while (i + 2 < by_stature.size() && by_stature[i + 1].stature_m < stature_m) ++i;
  const Anthropometry& a = by_stature[i];
  const Anthropometry& b = by_stature[i + 1];
  const double f = std::clamp((stature_m - a.stature_m) / (b.stature_m - a.stature_m), 0.0, 1.0);
  Anthropometry t;
  for (const DimensionInfo& d : dimensions())
    t.*d.field = a.*d.field + f * (b.*d.field - a.*d.field);
  return t;
}

Anthropometry scaled(const Anthropometry& t, double s, double g) {
  Anthropometry x = t;
  for (const DimensionInfo& d : dimensions())
    if (d.kind == DimensionKind::length)
      x.*d.field = t.*d.field * (scales_with_stature(d.symbol) ? s : g);
  return x;
}

// Returns the mass of the subject's solids at the given segment densities (kg/m^3).
double solids_mass_kg(const Anthropometry& a, const std::vector<double>& density_kg_per_m3) {
  const BodyModel m = design_body(a);
  double mass = 0;
  for (std::size_t i = 0; i < m.segments.size(); ++i)
    mass += density_kg_per_m3[i] * volume_m3(m.segments[i].solid);
  return mass;
}

}  // namespace

std::vector<DimensionProblem> stature_mass_problems(double stature_m, double mass_kg) {
  std::vector<DimensionProblem> problems;
  if (!std::isfinite(stature_m) || stature_m < kMinStature_m || stature_m > kMaxStature_m)
    problems.push_back({"stature_m", shown(stature_m) + " m is no adult's stature (allowed " +
                                         shown(kMinStature_m) + " to " + shown(kMaxStature_m) +
                                         " m)"});
  if (!std::isfinite(mass_kg) || mass_kg <= 0) {
    problems.push_back({"mass_kg", shown(mass_kg) + " is not a body mass (allowed > 0 kg)"});
  } else if (problems.empty()) {
    const double bmi = mass_kg / (stature_m * stature_m);
    if (bmi < kMinBodyMassIndex_kg_per_m2 || bmi > kMaxBodyMassIndex_kg_per_m2) {
      const double lo = kMinBodyMassIndex_kg_per_m2 * stature_m * stature_m;
      const double hi = kMaxBodyMassIndex_kg_per_m2 * stature_m * stature_m;
      std::ostringstream o;
      o.precision(3);
      o << mass_kg << " kg at " << stature_m << " m is a body-mass index of " << bmi
        << " kg/m^2, no living adult's (allowed " << lo << " to " << hi
        << " kg at this stature: " << kMinBodyMassIndex_kg_per_m2 << " to "
        << kMaxBodyMassIndex_kg_per_m2 << " kg/m^2)";
      problems.push_back({"mass_kg", o.str()});
    }
  }
  return problems;
}

Anthropometry subject_from_stature_mass(double stature_m, double mass_kg,
                                        std::vector<Anthropometry> composites) {
  std::sort(
      composites.begin(), composites.end(),
      [](const Anthropometry& a, const Anthropometry& b) { return a.stature_m < b.stature_m; });
  const Anthropometry t = proportions_at(stature_m, composites);
  const BodyModel template_model = design_body(t);
  std::vector<double> density_kg_per_m3;
  for (const SegmentModel& s : template_model.segments)
    density_kg_per_m3.push_back(s.mass_kg / volume_m3(s.solid));
  const double s = stature_m / t.stature_m;
  // The solids' mass grows with g (every cross-section does); g = 1/4 to 4 spans every body-mass
  // index the request may have.
  double lo = 0.25, hi = 4.0;
  for (int i = 0; i < 60; ++i) {
    const double g = 0.5 * (lo + hi);
    (solids_mass_kg(scaled(t, s, g), density_kg_per_m3) < mass_kg ? lo : hi) = g;
  }
  Anthropometry x = scaled(t, s, 0.5 * (lo + hi));
  x.body_mass_kg = mass_kg;
  return x;
}

}  // namespace occsim::body
