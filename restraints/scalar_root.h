// Root of a scalar function that does not increase on an interval, by the Illinois variant of
// regula falsi (Dowell & Jarratt 1971): superlinear on the smooth pieces of the belt's
// piecewise-linear laws, and always bracketed, so it cannot cycle at their kinks as Newton's
// method can; and, where the slope is at hand, by Newton's method kept inside a bracket that
// every evaluation narrows (a step leaving it bisects: Press et al., Numerical Recipes, rtsafe),
// quadratic on the smooth pieces. The solver of the belt's tension, retractor and chest balances
// (restraints/belt.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace occsim::restraints {

// An interval [lo, hi] with f's values at its ends: where a non-increasing f changes sign
// (f_lo > 0 >= f_hi), or one that ends at a limit where it does not.
struct DecreasingBracket {
  double lo, hi, f_lo, f_hi;
};

// Returns the bracket of a non-increasing f's root found from x0 (f0 = f(x0)) outward within
// [lo_limit, hi_limit]: steps of `step`, doubling, toward larger x while f > 0 and toward smaller
// x while f <= 0, f evaluated once at each new end (at a limit too, if reached).
template <class F>
DecreasingBracket bracket_decreasing(F&& f, double x0, double f0, double step, double lo_limit,
                                     double hi_limit) {
  DecreasingBracket b{x0, x0, f0, f0};
  if (f0 > 0) {
    while (b.hi < hi_limit) {
      b.lo = b.hi;
      b.f_lo = b.f_hi;
      b.hi = std::min(hi_limit, b.hi + step);
      step *= 2;
      b.f_hi = f(b.hi);
      if (b.f_hi <= 0) break;
    }
  } else {
    while (b.lo > lo_limit) {
      b.hi = b.lo;
      b.f_hi = b.f_lo;
      b.lo = std::max(lo_limit, b.lo - step);
      step *= 2;
      b.f_lo = f(b.lo);
      if (b.f_lo > 0) break;
    }
  }
  return b;
}

// Returns x in [lo, hi] where f (non-increasing) changes sign, to within tolerance (in x), given
// f's values at the ends (f_lo = f(lo), f_hi = f(hi)): lo if f_lo <= 0, hi if f_hi > 0; or an
// x where |f(x)| < f_tolerance (for an f known to fall at least s per unit of x, an
// f_tolerance of s times the tolerance puts the root within the tolerance of that x). Where f
// falls to 0 and stays there (a webbing gone slack), the root without an f_tolerance is where
// f first reaches 0; f may be -infinity beyond a root (bisection closes on it).
template <class F>
double decreasing_root(F&& f, double lo, double hi, double f_lo, double f_hi, double tolerance,
                       double f_tolerance = 0) {
  if (f_lo <= 0) return lo;
  if (f_hi > 0) return hi;
  int side = 0;  // which end moved last (Illinois: halve the other's value when it repeats)
  // 200 iterations: far beyond what the bracket needs (Illinois converges superlinearly).
  for (int i = 0; i < 200 && hi - lo > tolerance; ++i) {
    double x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (std::abs(fx) < f_tolerance) return x;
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

// Returns x in [lo, hi] where f (non-increasing, f(lo) > 0 >= f(hi)) changes sign, to within
// tolerance (in x), by Newton's method from x0 in [lo, hi]: `f_and_slope(x)` returns the pair
// {f(x), f'(x)}. Each evaluation moves the end on its side of the root to it; a Newton step that
// would not land strictly inside (at a kink, or on a flat) bisects instead. Ends when a step is
// under the tolerance (quadratic convergence: the next would be far below it) or the bracket is.
template <class F>
double decreasing_root_newton(F&& f_and_slope, double x0, double lo, double hi, double tolerance) {
  double x = std::clamp(x0, lo, hi);
  // 200 iterations: far beyond what bisection alone needs from any bracket of doubles.
  for (int i = 0; i < 200; ++i) {
    const std::pair<double, double> f = f_and_slope(x);
    if (f.first == 0) return x;
    (f.first > 0 ? lo : hi) = x;
    double next = 0.5 * (lo + hi);
    if (const double step = f.second < 0 ? x - f.first / f.second : next; step > lo && step < hi)
      next = step;
    if (std::abs(next - x) < tolerance || hi - lo < tolerance) return next;
    x = next;
  }
  return x;
}

// The same with f evaluated at the ends here.
template <class F>
double decreasing_root(F&& f, double lo, double hi, double tolerance) {
  const double f_lo = f(lo);
  if (f_lo <= 0) return lo;
  return decreasing_root(f, lo, hi, f_lo, f(hi), tolerance);
}

}  // namespace occsim::restraints
