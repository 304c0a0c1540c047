// The Smith-Kane motion function (Huston, Principles of Biomechanics, eq. 15.5 and 15.8):
//   theta(t) = theta1 + (theta2 - theta1) * (tau - sin(2 pi tau) / (2 pi)),
//   tau = (t - t1) / (t2 - t1),
// which has zero first and second derivatives at both ends.
#pragma once

namespace occsim::engine {

// Returns the fraction of the move completed at normalized time tau (clamped to [0, 1]).
double smith_kane_fraction(double tau);

// Returns d(fraction)/d(tau) at normalized time tau (zero outside [0, 1]).
double smith_kane_fraction_rate(double tau);

}  // namespace occsim::engine
