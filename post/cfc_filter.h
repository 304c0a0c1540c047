// SAE J211-1 channel frequency class (CFC) filters: a 2-pole Butterworth low-pass run forward
// and then backward (4 poles, zero phase), with the coefficients of J211 Appendix C:
//   wd = 2 pi CFC 2.0775, wa = tan(wd T / 2),
//   a0 = wa^2 / (1 + sqrt2 wa + wa^2), a1 = 2 a0, a2 = a0,
//   b1 = -2 (wa^2 - 1) / (1 + sqrt2 wa + wa^2), b2 = (-1 + sqrt2 wa - wa^2) / (1 + sqrt2 wa +
//   wa^2), y[n] = a0 x[n] + a1 x[n-1] + a2 x[n-2] + b1 y[n-1] + b2 y[n-2].
// Each pass starts from rest at the end value it begins with (the signal is taken as constant
// before its first and after its last sample).
#pragma once

#include <vector>

namespace occsim::post {

// Returns x filtered with class `cfc` (60, 180, 600, 1000) at sample period T (s).
std::vector<double> cfc_filter(const std::vector<double>& x, double sample_period_s, double cfc);

// Returns the steady-state amplitude gain of the forward-backward filter at frequency f (Hz):
// the square of the one-pass gain |H(e^{i 2 pi f T})|.
double cfc_gain(double frequency_hz, double sample_period_s, double cfc);

}  // namespace occsim::post
