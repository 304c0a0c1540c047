// The occsim command line: subcommands, their options and exit codes.
#pragma once

#include <ostream>

namespace occsim::app {

// Runs the occsim command with these arguments and returns its exit code (see exit_codes.h).
// Results go to `out` only once complete; diagnostics and warnings go to `err`.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace occsim::app
