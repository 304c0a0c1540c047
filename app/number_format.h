// Fixed-point formatting of report numbers.
#pragma once

#include <string>

namespace occsim::app {

// Returns the value with this many decimals; a value that rounds to zero prints without a
// minus sign ("0.00", not "-0.00").
std::string fixed(double value, int decimals);

}  // namespace occsim::app
