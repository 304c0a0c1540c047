#include "body/anthropometry.h"

#include <cmath>
#include <sstream>

#include "body/barter.h"

namespace occsim::body {
namespace {

using A = Anthropometry;
constexpr auto L = DimensionKind::length;

const std::array<DimensionInfo, kDimensionCount> kDimensions = {{
    {"W", "Weight", DimensionKind::weight, &A::body_mass_kg},
    {"STAT", "Stature", L, &A::stature_m},
    {"SHLDH", "Shoulder Height (Acromial Height)", L, &A::shoulder_height_m},
    {"SUBH", "Substernale Height", L, &A::substernale_height_m},
    {"TROCH", "Trochanteric Height", L, &A::trochanteric_height_m},
    {"TIBH", "Tibiale Height", L, &A::tibiale_height_m},
    {"UPARL", "Upper Arm Length", L, &A::upper_arm_length_m},
    {"FOARL", "Forearm Length (Lower Arm Length)", L, &A::forearm_length_m},
    {"CHESD", "Chest Depth", L, &A::chest_depth_m},
    {"WAISD", "Waist Depth", L, &A::waist_depth_m},
    {"BUTTD", "Buttock Depth", L, &A::buttock_depth_m},
    {"CHESB", "Chest Breadth", L, &A::chest_breadth_m},
    {"WAISB", "Waist Breadth", L, &A::waist_breadth_m},
    {"HIPB", "Hip Breadth", L, &A::hip_breadth_m},
    {"AXILC", "Axillary Arm Circumference", L, &A::axillary_arm_circumference_m},
    {"ELBC", "Elbow Circumference", L, &A::elbow_circumference_m},
    {"WRISC", "Wrist Circumference", L, &A::wrist_circumference_m},
    {"FISTC", "Fist Circumference", L, &A::fist_circumference_m},
    {"THIHC", "Thigh Circumference", L, &A::thigh_circumference_m},
    {"GKNEC", "Knee Circumference", L, &A::knee_circumference_m},
    {"ANKC", "Ankle Circumference", L, &A::ankle_circumference_m},
    {"SPHYH", "Sphyrion Height", L, &A::sphyrion_height_m},
    {"FOOTL", "Foot Length", L, &A::foot_length_m},
    {"SITH", "Sitting Height", L, &A::sitting_height_m},
    {"HEADC", "Head Circumference", L, &A::head_circumference_m},
}};

// Plausibility bounds for any human subject: they catch typing and unit slips, not anatomy.
constexpr double kMaxLength_m = 3.0;
constexpr double kMaxMass_kg = 500.0;

// Formats an SI value in the report's unit system, e.g. "69.1 in".
std::string quantity(double value_si, DimensionKind kind, UnitSystem units) {
  std::ostringstream out;
  out.precision(6);
  out << to_units(value_si, kind, units) << ' ' << unit_symbol(kind, units);
  return out.str();
}

// Formats a value given in the report's units (no conversion).
std::string number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

class ProblemList {
 public:
  explicit ProblemList(UnitSystem units) : units_(units) {}

  // Records an error unless `ok`: "<value> <problem> (allowed <range>)".
  void require(bool ok, std::string_view symbol, double value_si, std::string_view problem,
               const std::string& allowed) {
    if (ok) return;
    const DimensionInfo* d = dimension_with_symbol(symbol);
    problems_.push_back({std::string(symbol),
                         quantity(value_si, d->kind, units_) + " " + std::string(problem) +
                             " (allowed " + allowed + ")",
                         false});
  }
  void warn(std::string_view symbol, std::string message) {
    problems_.push_back({std::string(symbol), std::move(message), true});
  }
  // Returns true while nothing has been recorded.
  bool empty() const { return problems_.empty(); }
  // Returns a length or weight formatted in the report's units, for range texts.
  std::string length(double value_si) const { return quantity(value_si, L, units_); }
  std::string weight(double value_si) const {
    return quantity(value_si, DimensionKind::weight, units_);
  }
  UnitSystem units() const { return units_; }
  std::vector<DimensionProblem> take() { return std::move(problems_); }

 private:
  UnitSystem units_;
  std::vector<DimensionProblem> problems_;
};

void check_ranges(const A& a, ProblemList& p) {
  for (const DimensionInfo& d : kDimensions) {
    const double v = a.*d.field;
    const double max = d.kind == L ? kMaxLength_m : kMaxMass_kg;
    const std::string allowed = "(0, " + number(to_units(max, d.kind, p.units())) + "] " +
                                std::string(unit_symbol(d.kind, p.units()));
    p.require(std::isfinite(v) && v > 0 && v <= max, d.symbol, v,
              d.kind == L ? "is not a plausible length" : "is not a plausible weight", allowed);
  }
}

// Checks the combinations that the segment design divides by or takes lengths from.
void check_segment_geometry(const A& a, ProblemList& p) {
  const double two_pi = 2.0 * units::kPi;
  p.require(a.shoulder_height_m < a.stature_m, "SHLDH", a.shoulder_height_m,
            "leaves no head: the head length is STAT - SHLDH",
            "(0, " + p.length(a.stature_m) + ") below STAT");
  p.require(a.substernale_height_m < a.shoulder_height_m, "SUBH", a.substernale_height_m,
            "leaves no upper torso: its length is SHLDH - SUBH",
            "(0, " + p.length(a.shoulder_height_m) + ") below SHLDH");
  const double lower_torso_m = a.sitting_height_m - (a.stature_m - a.substernale_height_m);
  p.require(lower_torso_m > 0, "SITH", a.sitting_height_m,
            "leaves no lower torso: its length is SITH - (STAT - SUBH)",
            "(" + p.length(a.stature_m - a.substernale_height_m) + ", " + p.length(a.stature_m) +
                ") above STAT - SUBH");
  const double thigh_m = a.stature_m - a.sitting_height_m - a.tibiale_height_m;
  p.require(thigh_m > 0, "TIBH", a.tibiale_height_m,
            "leaves no upper leg: its length is STAT - SITH - TIBH",
            "(0, " + p.length(a.stature_m - a.sitting_height_m) + ") below STAT - SITH");
  p.require(a.sphyrion_height_m < a.tibiale_height_m, "SPHYH", a.sphyrion_height_m,
            "leaves no lower leg: its length is TIBH - SPHYH",
            "(0, " + p.length(a.tibiale_height_m) + ") below TIBH");
  if (lower_torso_m > 0) {
    const double lo = a.stature_m - a.sitting_height_m;
    p.require(a.trochanteric_height_m >= lo && a.trochanteric_height_m < a.substernale_height_m,
              "TROCH", a.trochanteric_height_m,
              "puts the hip hinge outside the lower torso: its height above the torso's lower "
              "end is SITH - (STAT - TROCH)",
              "[" + p.length(lo) + ", " + p.length(a.substernale_height_m) +
                  ") from STAT - SITH up to SUBH");
  }
  p.require(a.thigh_circumference_m / two_pi < 0.5 * a.hip_breadth_m, "THIHC",
            a.thigh_circumference_m,
            "makes the thigh radius THIHC/2pi reach past the hip's half-breadth HIPB/2",
            "(0, " + p.length(units::kPi * a.hip_breadth_m) + ") below pi*HIPB");
  p.require(a.upper_arm_length_m > a.axillary_arm_circumference_m / two_pi, "UPARL",
            a.upper_arm_length_m,
            "puts the elbow above the shoulder hinge, which lies AXILC/2pi below the acromion",
            "(" + p.length(a.axillary_arm_circumference_m / two_pi) + ", " +
                p.length(kMaxLength_m) + "] above AXILC/2pi");
}

void check_barter_weight(const A& a, ProblemList& p) {
  const double min_mass_kg = barter_minimum_body_mass_kg();
  p.require(a.body_mass_kg > min_mass_kg, "W", a.body_mass_kg,
            "gives a segment a non-positive weight in Barter's regressions",
            "(" + p.weight(min_mass_kg) + ", " + p.weight(kMaxMass_kg) + "]");
  if (a.body_mass_kg > min_mass_kg &&
      (a.body_mass_kg < kBarterMinMass_kg || a.body_mass_kg > kBarterMaxMass_kg)) {
    p.warn("W", quantity(a.body_mass_kg, DimensionKind::weight, p.units()) +
                    " is outside the range of Barter's regressions (" +
                    p.weight(kBarterMinMass_kg) + " to " + p.weight(kBarterMaxMass_kg) +
                    "): segment masses are extrapolated");
  }
}

}  // namespace

const std::array<DimensionInfo, kDimensionCount>& dimensions() { return kDimensions; }

const DimensionInfo* dimension_with_symbol(std::string_view symbol) {
  for (const DimensionInfo& d : kDimensions)
    if (d.symbol == symbol) return &d;
  return nullptr;
}

double to_units(double value_si, DimensionKind kind, UnitSystem units) {
  if (units == UnitSystem::metre_kilogram) return value_si;
  return kind == L ? units::inches_from_metres(value_si) : units::pounds_from_kilograms(value_si);
}

double from_units(double value, DimensionKind kind, UnitSystem units) {
  if (units == UnitSystem::metre_kilogram) return value;
  return kind == L ? units::metres_from_inches(value) : units::kilograms_from_pounds(value);
}

std::string_view unit_symbol(DimensionKind kind, UnitSystem units) {
  if (units == UnitSystem::metre_kilogram) return kind == L ? "m" : "kg";
  return kind == L ? "in" : "lb";
}

std::string_view unit_name(DimensionKind kind, UnitSystem units) {
  if (units == UnitSystem::metre_kilogram) return kind == L ? "metres" : "kilograms";
  return kind == L ? "inches" : "pounds";
}

std::vector<DimensionProblem> find_problems(const Anthropometry& a, UnitSystem units) {
  ProblemList p(units);
  check_ranges(a, p);
  // Combinations are meaningful only once each value is itself plausible.
  if (p.empty()) {
    check_segment_geometry(a, p);
    check_barter_weight(a, p);
  }
  return p.take();
}

}  // namespace occsim::body
