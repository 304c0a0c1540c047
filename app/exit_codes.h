// The occsim command's exit codes.
#pragma once

namespace occsim::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;  // bad command line, scene or anthropometry: no output

}  // namespace occsim::app
