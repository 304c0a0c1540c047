// A sweep's plan: the scene, the swept keys with their values, and the cases (their cartesian
// product, the first --param varying slowest), each with a readable id.
#pragma once

#include <string>
#include <vector>

namespace occsim::app {

struct SweepParam {
  std::string key;                  // dotted scene key
  std::vector<std::string> values;  // as --set values, in order
};

struct SweepCase {
  std::string id;                   // "pulse.speed_kmh=40__occupant.subject=p50"
  std::vector<std::string> values;  // one per parameter
  std::vector<std::string> sets;    // "key=value" for occsim run --set
};

// The most cases a sweep may have (the product of its parameters' value counts): more would not
// run in any sensible time, and their list alone would exhaust memory.
inline constexpr double kMaxSweepCases = 100000;
// The most values one range parameter may make.
inline constexpr long kMaxRangeValues = 100000;

struct SweepPlan {
  std::string scene_path;  // absolute
  std::vector<SweepParam> params;
  // Returns every case, in a fixed order.
  std::vector<SweepCase> cases() const;
  // Returns the number of cases (as a double: the product may overflow an integer).
  double case_count() const;
};

// Returns a parameter from "key=start:stop:step" (inclusive stop) or "key=a,b,c"; throws
// scenes::InputError naming --param and the allowed forms.
SweepParam parse_param(const std::string& text);

// Returns the plan file text (sweep.plan: the scene and one "key=value,value" line per param).
std::string plan_text(const SweepPlan& plan);

// Throws scenes::InputError naming --param if the plan has more than kMaxSweepCases cases.
void check_case_count(const SweepPlan& plan);

// Returns the plan in a sweep.plan file's text; throws scenes::InputError naming `source`.
SweepPlan parse_plan(const std::string& text, const std::string& source);

}  // namespace occsim::app
