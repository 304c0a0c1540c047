// A belt retractor: the spool at the first end of a webbing (restraints/belt.h). It changes the
// free (unstretched) length U of the webbing it feeds, the spans that tension through sliding
// rings with its first span, by the webbing it reels, pulls in or yields; M(T) is the free
// length those spans have when the first carries tension T (M falls as T rises):
//   - unlocked, the spool reels webbing in and out freely: U = M(0), no tension (its rewind
//     spring's few newtons are neglected);
//   - locking by a time (lock_s) or, as an emergency-locking retractor does, by vehicle
//     deceleration: from the instant the vehicle decelerates at lock_decel_g (FMVSS 209: 0.7 g)
//     the spool locks once lock_travel_m more webbing has come off it (FMVSS 209: at most 25 mm);
//     a firing pretensioner locks it too;
//   - a retractor pretensioner: from fire_s it pulls in up to pull_in_m, linearly over duration_s,
//     never past the first span's tension force_cap_N (U >= M(cap));
//   - once locked, the spool yields y metres of webbing while the first span's tension T exceeds
//     the spool's resistance R(y) = min(film spool, load limiter), i.e. while U < M(R(y)):
//       film spool (webbing wound on the spool tightens): R = film_spool_force_N y / film_spool_m
//         for y < film_spool_m, rigid beyond;
//       load limiter: its force-payout table L(y) (constant, progressive), switching to
//         switched_force_N at switch_s (two-stage);
//     yielding ratchets: webbing once paid out stays out. So T <= R(y): the limiter bounds the
//     tension at the spool, and through the D-ring's friction that of the whole belt.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "restraints/scalar_root.h"

namespace occsim::restraints {

enum class LockSensor { time, vehicle };

struct RetractorSpec {
  bool enabled = false;  // false: the first end is a fixed anchor
  LockSensor lock = LockSensor::time;
  double lock_s = 0;                 // time sensor: locks at this time (s)
  double lock_decel_g = 0.7;         // vehicle sensor: the deceleration it senses (g)
  double lock_travel_m = 0.025;      // vehicle sensor: webbing off the spool from sensing to lock
  double film_spool_m = 0;           // webbing the wound spool yields once locked
  double film_spool_force_N = 2000;  // span tension at which it has yielded all of it
};

struct Pretensioner {
  bool enabled = false;
  double fire_s = 0.01;
  double pull_in_m = 0.08;
  double duration_s = 0.008;
  double force_cap_N = 2500;
};

struct LoadLimiter {
  bool enabled = false;
  // Force-payout table: limiting force (N) against webbing yielded since the lock (m),
  // linear between points and constant past the ends; one point is a constant limiter.
  std::vector<double> payout_m{0};
  std::vector<double> force_N{4500};
  double switch_s = std::numeric_limits<double>::infinity();  // two-stage: switches here ...
  double switched_force_N = 0;                                // ... to this constant force

  // Returns the limiting force (N) after yielding y metres, at time t (s).
  double force_at(double yielded_m, double t_s) const;
};

// The retractor's law (fixed for a run); its state is Retractor::State (like mjModel / mjData).
class Retractor {
 public:
  // What the spool has done so far.
  struct State {
    double reeled_m = 0;       // reeled out (in, < 0) freely before the lock
    double sensed_reel_m = 0;  // reeled_m when the vehicle sensor tripped
    double pulled_in_m = 0;    // by the pretensioner
    double yielded_m = 0;      // by the film spool and the load limiter since the lock
    bool sensed = false;
    bool locked = false;
    bool limiting = false;  // the load limiter yielded in the last take_up (span at its force)
    // Returns the webbing paid out since t = 0 (m; negative: pulled in).
    double payout_m() const { return reeled_m + yielded_m - pulled_in_m; }
  };

  Retractor(RetractorSpec spec, Pretensioner pretensioner, LoadLimiter limiter);
  // Senses the vehicle's deceleration (g, positive decelerating) at t (s) and locks when due;
  // call once a step, before take_up.
  void sense(State& state, double t_s, double vehicle_decel_g) const;
  // Returns the free length U (m) of the spans the spool feeds, given as free_m, after the spool
  // has reeled, pulled in or yielded webbing at t (s) under the law above; material_at_tension_m
  // is M (N -> m, non-increasing, M(infinity) = 0).
  template <class Material>
  double take_up(State& state, const Material& material_at_tension_m, double free_m,
                 double t_s) const;
  // Returns the spool's resistance (N) after yielding y at t: min(film spool, load limiter).
  double resistance_N(double yielded_m, double t_s) const;

 private:
  RetractorSpec spec_;
  Pretensioner pretensioner_;
  LoadLimiter limiter_;
};

template <class Material>
double Retractor::take_up(State& s, const Material& M, double U, double t_s) const {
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
