// The 25 anthropometric dimensions of Hanavan's Table I, in SI, and their validation.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "body/units.h"

namespace occsim::body {

// One subject's measurements (Hanavan 1964, Table I and Appendix A). Heights are from the floor,
// standing; circumferences are girths. All lengths in metres, the body mass in kilograms.
struct Anthropometry {
  double body_mass_kg = 0;                  // W: nude weight, as a mass
  double stature_m = 0;                     // STAT
  double shoulder_height_m = 0;             // SHLDH: acromial height
  double substernale_height_m = 0;          // SUBH
  double trochanteric_height_m = 0;         // TROCH
  double tibiale_height_m = 0;              // TIBH
  double upper_arm_length_m = 0;            // UPARL: acromion to radiale
  double forearm_length_m = 0;              // FOARL: radiale to stylion
  double chest_depth_m = 0;                 // CHESD
  double waist_depth_m = 0;                 // WAISD
  double buttock_depth_m = 0;               // BUTTD
  double chest_breadth_m = 0;               // CHESB
  double waist_breadth_m = 0;               // WAISB (measured, not used by the model)
  double hip_breadth_m = 0;                 // HIPB
  double axillary_arm_circumference_m = 0;  // AXILC
  double elbow_circumference_m = 0;         // ELBC
  double wrist_circumference_m = 0;         // WRISC
  double fist_circumference_m = 0;          // FISTC
  double thigh_circumference_m = 0;         // THIHC
  double knee_circumference_m = 0;          // GKNEC
  double ankle_circumference_m = 0;         // ANKC
  double sphyrion_height_m = 0;             // SPHYH
  double foot_length_m = 0;                 // FOOTL
  double sitting_height_m = 0;              // SITH
  double head_circumference_m = 0;          // HEADC
};

enum class DimensionKind { length, weight };

// A dimension's symbol in Hanavan's report, its meaning and where it is stored.
struct DimensionInfo {
  std::string_view symbol;       // Hanavan's symbol, the key in anthropometry files ("STAT")
  std::string_view description;  // Table I's name ("Stature")
  DimensionKind kind;
  double Anthropometry::*field;
};
inline constexpr int kDimensionCount = 25;

// Returns the 25 dimensions in the order of Hanavan's Table IV (W first, HEADC last).
const std::array<DimensionInfo, kDimensionCount>& dimensions();
// Returns the dimension with this symbol, or nullptr.
const DimensionInfo* dimension_with_symbol(std::string_view symbol);

// The unit system values are read and reported in: Hanavan's inches and pounds, or SI.
enum class UnitSystem { inch_pound, metre_kilogram };
// Returns the value of an SI quantity of this kind in the unit system.
double to_units(double value_si, DimensionKind kind, UnitSystem units);
// Returns the SI value of a quantity of this kind given in the unit system.
double from_units(double value, DimensionKind kind, UnitSystem units);
// Returns the unit's symbol for this kind ("in", "lb", "m", "kg").
std::string_view unit_symbol(DimensionKind kind, UnitSystem units);
// Returns the unit's name for this kind ("inches", "pounds", "metres", "kilograms").
std::string_view unit_name(DimensionKind kind, UnitSystem units);

// A problem found in a set of dimensions: which key it concerns and what is wrong, with the
// allowed range in the given unit system. Warnings do not stop the model from being built.
struct DimensionProblem {
  std::string symbol;
  std::string message;
  bool is_warning = false;
};

// Lowest and highest weights of the cadavers behind Barter's regressions (Hanavan Fig. 2), kg.
inline constexpr double kBarterMinMass_kg = units::kilograms_from_pounds(120.0);
inline constexpr double kBarterMaxMass_kg = units::kilograms_from_pounds(240.0);

// Returns every problem of the dimension set: values outside their plausible range, and sets that
// would make a segment impossible (e.g. SHLDH >= STAT). Messages quote values in `units`.
std::vector<DimensionProblem> find_problems(const Anthropometry& a, UnitSystem units);

}  // namespace occsim::body
