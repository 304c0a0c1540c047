#include "restraints/retractor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "engine/linear_table.h"

namespace occsim::restraints {

double LoadLimiter::force_at(double y, double t_s) const {
  if (t_s >= switch_s) return switched_force_N;
  return engine::linear_table_clamped(payout_m, force_N, y);
}

Retractor::Retractor(RetractorSpec spec, Pretensioner pretensioner, LoadLimiter limiter)
    : spec_(spec), pretensioner_(pretensioner), limiter_(std::move(limiter)) {}

void Retractor::sense(State& s, double t_s, double vehicle_decel_g) const {
  if (s.locked) return;
  if (spec_.lock == LockSensor::time && t_s >= spec_.lock_s) s.locked = true;
  if (spec_.lock == LockSensor::vehicle) {
    if (!s.sensed && vehicle_decel_g >= spec_.lock_decel_g) {
      s.sensed = true;
      s.sensed_reel_m = s.reeled_m;
    }
    if (s.sensed && s.reeled_m - s.sensed_reel_m >= spec_.lock_travel_m) s.locked = true;
  }
  if (pretensioner_.enabled && t_s >= pretensioner_.fire_s) s.locked = true;
}

double Retractor::resistance_N(double y, double t_s) const {
  double r = std::numeric_limits<double>::infinity();
  if (y < spec_.film_spool_m) r = spec_.film_spool_force_N * y / spec_.film_spool_m;
  if (limiter_.enabled) r = std::min(r, limiter_.force_at(y, t_s));
  return r;
}

}  // namespace occsim::restraints
