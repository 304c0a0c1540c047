// Piecewise-linear tables y(x) through points (xs[i], ys[i]), xs increasing: the pulse's and the
// airbag inflator's time tables (nothing outside them) and the load limiter's force-payout table
// (held at its end values).
#pragma once

#include <cstddef>
#include <vector>

namespace occsim::engine {

// Returns y at x interpolated linearly between the points, or 0 outside [xs.front(), xs.back()].
inline double linear_table_or_zero(const std::vector<double>& xs, const std::vector<double>& ys,
                                   double x) {
  if (xs.empty() || x < xs.front() || x > xs.back()) return 0;
  std::size_t i = 1;
  while (i < xs.size() && xs[i] < x) ++i;
  if (i == xs.size()) return ys.back();
  const double f = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return (1 - f) * ys[i - 1] + f * ys[i];
}

// Returns y at x interpolated linearly between the points, held at ys.front() before the first
// and at ys.back() after the last.
inline double linear_table_clamped(const std::vector<double>& xs, const std::vector<double>& ys,
                                   double x) {
  if (xs.empty()) return 0;
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  return linear_table_or_zero(xs, ys, x);
}

}  // namespace occsim::engine
