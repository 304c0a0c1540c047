// One simulated curve rated against one recorded curve (ISO/TS 18571, post/objective_rating.h):
// on the simulation's instants within the span both cover (and not past until_s), the record
// interpolated linearly onto them. occsim compare and occsim validate rate their pairs so.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "post/objective_rating.h"

namespace occsim::app {

struct Curve {
  std::vector<double> t_s;
  std::vector<double> y;
};

struct RatedCurve {
  post::Rating rating;
  std::vector<double> t_s, simulation, reference;  // the rated samples
  double reference_peak = 0;                       // max |reference| over them
};

// Returns the run's channel `run_name` rated against the record `reference_name` of `source`;
// throws scenes::InputError at `source`, key `reference_name`, when they share fewer than 3
// samples or the record has NOVALUE (NaN) samples there.
RatedCurve rate_curve(const Curve& simulation, const Curve& reference, const std::string& source,
                      const std::string& reference_name, const std::string& run_name,
                      double until_s = std::numeric_limits<double>::infinity());

}  // namespace occsim::app
