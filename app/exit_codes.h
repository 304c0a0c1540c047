// The occsim command's exit codes.
#pragma once

namespace occsim::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;  // bad command line, scene or anthropometry: no output
// The simulation became unstable (a NaN or a runaway speed): the outputs up to that instant are
// written and summary.json says "complete": false.
inline constexpr int kExitUnstable = 3;

}  // namespace occsim::app
