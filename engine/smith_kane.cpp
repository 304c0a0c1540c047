#include "engine/smith_kane.h"

#include <cmath>

namespace occsim::engine {

double smith_kane_fraction(double tau) {
  if (tau <= 0) return 0;
  if (tau >= 1) return 1;
  return tau - std::sin(2 * M_PI * tau) / (2 * M_PI);
}

double smith_kane_fraction_rate(double tau) {
  if (tau <= 0 || tau >= 1) return 0;
  return 1 - std::cos(2 * M_PI * tau);
}

}  // namespace occsim::engine
