// Root of a scalar function that does not increase on an interval, by the Illinois variant of
// regula falsi (Dowell & Jarratt 1971): superlinear on the smooth pieces of the belt's
// piecewise-linear laws, and always bracketed, so it cannot cycle at their kinks as Newton's
// method can. The solver of the belt's tension, retractor and chest balances (restraints/belt.h).
#pragma once

namespace occsim::restraints {

// Returns x in [lo, hi] where f (non-increasing) changes sign, to within tolerance (in x): lo if
// f(lo) <= 0, hi if f(hi) >= 0.
template <class F>
double decreasing_root(F&& f, double lo, double hi, double tolerance) {
  const double f_lo = f(lo);
  if (f_lo <= 0) return lo;
  return decreasing_root(f, lo, hi, f_lo, f(hi), tolerance);
}

// The same with f's values at the ends already known (f_lo = f(lo), f_hi = f(hi)).
template <class F>
double decreasing_root(F&& f, double lo, double hi, double f_lo, double f_hi, double tolerance) {
  if (f_lo <= 0) return lo;
  if (f_hi >= 0) return hi;
  int side = 0;  // which end moved last (Illinois: halve the other's value when it repeats)
  // 200 iterations: far beyond what the bracket needs (Illinois converges superlinearly).
  for (int i = 0; i < 200 && hi - lo > tolerance; ++i) {
    double x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (fx == 0) return x;
    if (fx > 0) {
      lo = x;
      f_lo = fx;
      if (side == 1) f_hi *= 0.5;
      side = 1;
    } else {
      hi = x;
      f_hi = fx;
      if (side == -1) f_lo *= 0.5;
      side = -1;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace occsim::restraints
