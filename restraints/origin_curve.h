// A curve through the origin and a table of points: y(x) linear between (0, 0) and the points
// (x increasing from > 0), continued past the last point with the last slope. The webbing's
// force-strain law and its inverse, and the thorax's loading curve, are such curves.
#pragma once

#include <cstddef>
#include <vector>

namespace occsim::restraints {

// A point of the curve and the curve's slope there (on the piece that holds x: at a table point,
// the piece that ends there).
struct OriginCurvePoint {
  double y = 0;
  double slope = 0;  // dy/dx
};

// Returns y and dy/dx at x (x >= 0) of the curve through (0, 0) and the points (xs[i], ys[i]).
inline OriginCurvePoint origin_curve_point(const std::vector<double>& xs,
                                           const std::vector<double>& ys, double x) {
  double x0 = 0, y0 = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (x <= xs[i] || i + 1 == xs.size())
      return {y0 + (ys[i] - y0) * (x - x0) / (xs[i] - x0), (ys[i] - y0) / (xs[i] - x0)};
    x0 = xs[i];
    y0 = ys[i];
  }
  return {};  // no points
}

// Returns y at x (x >= 0) of the curve through (0, 0) and the points (xs[i], ys[i]).
inline double origin_curve(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  return origin_curve_point(xs, ys, x).y;
}

}  // namespace occsim::restraints
