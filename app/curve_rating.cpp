#include "app/curve_rating.h"

#include <algorithm>
#include <cmath>

#include "scenes/input_error.h"

namespace occsim::app {

RatedCurve rate_curve(const Curve& simulation, const Curve& reference, const std::string& source,
                      const std::string& reference_name, const std::string& run_name,
                      double until_s) {
  const double start = std::max(simulation.t_s.front(), reference.t_s.front());
  const double end = std::min({simulation.t_s.back(), reference.t_s.back(), until_s});
  RatedCurve r;
  for (std::size_t i = 0; i < simulation.t_s.size(); ++i)
    if (simulation.t_s[i] >= start && simulation.t_s[i] <= end) {
      r.t_s.push_back(simulation.t_s[i]);
      r.simulation.push_back(simulation.y[i]);
    }
  if (r.t_s.size() < 3)
    throw scenes::InputError(
        {{source, 0, reference_name,
          "overlaps the run's " + run_name + " in " + std::to_string(r.t_s.size()) +
              " samples (allowed: 3 or more, the same time axis)"}});
  r.reference = post::resampled(reference.t_s, reference.y, r.t_s);
  if (std::any_of(r.reference.begin(), r.reference.end(), [](double v) { return std::isnan(v); }))
    throw scenes::InputError({{source, 0, reference_name,
                               "has NOVALUE samples in the interval (allowed: a channel "
                               "without dropouts)"}});
  for (double v : r.reference) r.reference_peak = std::max(r.reference_peak, std::abs(v));
  r.rating = post::objective_rating(r.simulation, r.reference);
  return r;
}

}  // namespace occsim::app
