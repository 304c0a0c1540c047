// A curve through the origin and a table of points: y(x) linear between (0, 0) and the points
// (x increasing from > 0), continued past the last point with the last slope. The webbing's
// force-strain law and its inverse, and the thorax's loading curve, are such curves.
#pragma once

#include <cstddef>
#include <vector>

namespace occsim::restraints {

// Returns y at x (x >= 0) of the curve through (0, 0) and the points (xs[i], ys[i]).
inline double origin_curve(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  double x0 = 0, y0 = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (x <= xs[i] || i + 1 == xs.size()) return y0 + (ys[i] - y0) * (x - x0) / (xs[i] - x0);
    x0 = xs[i];
    y0 = ys[i];
  }
  return 0;  // no points
}

}  // namespace occsim::restraints
