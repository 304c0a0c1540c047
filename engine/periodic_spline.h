// A periodic cubic spline: the C2 curve through knots (x_i, y_i), 0 <= x_0 < ... < x_{n-1} < P,
// that repeats with period P (y(x + P) = y(x)). On [x_i, x_{i+1}] (x_n = x_0 + P), h = x_{i+1} -
// x_i,
//   y(x) = M_i (x_{i+1} - x)^3 / 6h + M_{i+1} (x - x_i)^3 / 6h
//        + (y_i - M_i h^2 / 6) (x_{i+1} - x) / h + (y_{i+1} - M_{i+1} h^2 / 6) (x - x_i) / h,
// with the second derivatives M_i from the cyclic tridiagonal system (indices mod n)
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
//     = 6 ((y_{i+1} - y_i) / h_i - (y_i - y_{i-1}) / h_{i-1})
// (de Boor, A Practical Guide to Splines, ch. IV): value, slope and curvature are continuous
// everywhere, across the period's wrap included.
#pragma once

#include <vector>

namespace occsim::engine {

class PeriodicSpline {
 public:
  PeriodicSpline() = default;
  // Fits the spline through at least three knots x (increasing, within [x_0, x_0 + period)).
  PeriodicSpline(std::vector<double> x, std::vector<double> y, double period);
  // Returns y at x (any x: the curve repeats).
  double value(double x) const;
  // Returns dy/dx at x.
  double slope(double x) const;

 private:
  // The knot interval holding x (reduced into [x_0, x_0 + period)): its knots i and j = i + 1
  // (mod n), its length h and x's distances a = x_j - x and b = x - x_i.
  struct Piece {
    int i, j;
    double h, a, b;
  };
  Piece piece(double x) const;
  std::vector<double> x_, y_, m_;  // knots, values, second derivatives
  double period_ = 1;
};

}  // namespace occsim::engine
