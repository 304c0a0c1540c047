// Formatting of report numbers: fixed-point and significant digits.
#pragma once

#include <string>

namespace occsim::app {

// Returns the value with this many decimals; a value that rounds to zero prints without a
// minus sign ("0.00", not "-0.00").
std::string fixed(double value, int decimals);

// Returns the value with this many significant digits ("%.*g": 7.53, 0.000123, 1.2e+04).
std::string significant(double value, int digits);

}  // namespace occsim::app
