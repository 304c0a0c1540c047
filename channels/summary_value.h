// One scalar result of a run, as summary.json and sweep.csv report it.
#pragma once

#include <optional>
#include <string>

namespace occsim {

struct SummaryValue {
  std::string name;             // with its unit, e.g. "yaw_deg"
  std::optional<double> value;  // none when the run does not define it
};

}  // namespace occsim
