#include "post/cfc_filter.h"

#include <cmath>
#include <complex>

namespace occsim::post {
namespace {

struct Coefficients {
  double a0, a1, a2, b1, b2;
};

Coefficients coefficients(double T, double cfc) {
  const double wd = 2 * M_PI * cfc * 2.0775;
  const double wa = std::tan(wd * T / 2);
  const double s2 = std::sqrt(2.0);
  const double den = 1 + s2 * wa + wa * wa;
  const double a0 = wa * wa / den;
  return {a0, 2 * a0, a0, -2 * (wa * wa - 1) / den, (-1 + s2 * wa - wa * wa) / den};
}

// One pass over x in place, from rest at x's first value.
template <typename It>
void pass(It begin, It end, const Coefficients& c) {
  if (begin == end) return;
  double x1 = *begin, x2 = *begin, y1 = *begin, y2 = *begin;
  for (It it = begin; it != end; ++it) {
    const double x = *it;
    const double y = c.a0 * x + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = x;
    y2 = y1;
    y1 = y;
    *it = y;
  }
}

}  // namespace

std::vector<double> cfc_filter(const std::vector<double>& x, double sample_period_s, double cfc) {
  const Coefficients c = coefficients(sample_period_s, cfc);
  std::vector<double> y = x;
  pass(y.begin(), y.end(), c);
  pass(y.rbegin(), y.rend(), c);
  return y;
}

double cfc_gain(double frequency_hz, double sample_period_s, double cfc) {
  const Coefficients c = coefficients(sample_period_s, cfc);
  const std::complex<double> z1 = std::polar(1.0, -2 * M_PI * frequency_hz * sample_period_s);
  const std::complex<double> z2 = z1 * z1;
  const std::complex<double> h = (c.a0 + c.a1 * z1 + c.a2 * z2) / (1.0 - c.b1 * z1 - c.b2 * z2);
  return std::norm(h);
}

}  // namespace occsim::post
