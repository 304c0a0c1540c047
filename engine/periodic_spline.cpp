#include "engine/periodic_spline.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace occsim::engine {

PeriodicSpline::PeriodicSpline(std::vector<double> x, std::vector<double> y, double period)
    : x_(std::move(x)), y_(std::move(y)), period_(period) {
  const int n = static_cast<int>(x_.size());
  auto h = [&](int i) {  // the interval after knot i (mod n)
    const int k = (i % n + n) % n;
    return k + 1 < n ? x_[k + 1] - x_[k] : x_[0] + period_ - x_[k];
  };
  auto y_at = [&](int i) { return y_[(i % n + n) % n]; };
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    a(i, (i + n - 1) % n) += h(i - 1);
    a(i, i) += 2 * (h(i - 1) + h(i));
    a(i, (i + 1) % n) += h(i);
    b(i) = 6 * ((y_at(i + 1) - y_at(i)) / h(i) - (y_at(i) - y_at(i - 1)) / h(i - 1));
  }
  const Eigen::VectorXd m = a.partialPivLu().solve(b);  // diagonally dominant: well posed
  m_.assign(m.data(), m.data() + n);
}

PeriodicSpline::Piece PeriodicSpline::piece(double x) const {
  const int n = static_cast<int>(x_.size());
  x = x_[0] + std::fmod(std::fmod(x - x_[0], period_) + period_, period_);
  const int i = static_cast<int>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  const double x1 = i + 1 < n ? x_[i + 1] : x_[0] + period_;
  return {i, (i + 1) % n, x1 - x_[i], x1 - x, x - x_[i]};
}

double PeriodicSpline::value(double x) const {
  const auto [i, j, h, a, b] = piece(x);
  return m_[i] * a * a * a / (6 * h) + m_[j] * b * b * b / (6 * h) +
         (y_[i] - m_[i] * h * h / 6) * a / h + (y_[j] - m_[j] * h * h / 6) * b / h;
}

double PeriodicSpline::slope(double x) const {
  const auto [i, j, h, a, b] = piece(x);
  return -m_[i] * a * a / (2 * h) + m_[j] * b * b / (2 * h) - (y_[i] - m_[i] * h * h / 6) / h +
         (y_[j] - m_[j] * h * h / 6) / h;
}

}  // namespace occsim::engine
