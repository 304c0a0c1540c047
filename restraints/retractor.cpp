#include "restraints/retractor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "engine/linear_table.h"
#include "restraints/scalar_root.h"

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

double Retractor::take_up(State& s, const std::function<double(double)>& M, double U,
                          double t_s) const {
  s.limiting = false;
  if (!s.locked) {
    s.reeled_m += M(0) - U;
    return M(0);
  }
  const Pretensioner& pt = pretensioner_;
  if (pt.enabled && t_s >= pt.fire_s) {
    const double due =
        pt.pull_in_m * std::min(1.0, (t_s - pt.fire_s) / pt.duration_s) - s.pulled_in_m;
    const double pull = std::min(due, U - M(pt.force_cap_N));  // not past the cap
    if (pull > 0) {
      s.pulled_in_m += pull;
      U -= pull;
    }
  }
  const auto held = [&](double y) {  // free length at which the tension is R(y)
    const double r = resistance_N(y, t_s);
    return std::isinf(r) ? 0.0 : M(r);
  };
  if (U < held(s.yielded_m)) {
    // Yield d so that U + d = M(R(y + d)), d in [0, M(0) - U]: the left side rises with d, the
    // right does not (R does not fall).
    const double y = s.yielded_m;
    const double d =
        decreasing_root([&](double x) { return held(y + x) - U - x; }, 0, M(0) - U, 1e-12);
    s.yielded_m += d;
    U += d;
    s.limiting = limiter_.enabled;
  }
  return U;
}

}  // namespace occsim::restraints
