// The occsim command line: subcommands, their options and exit codes.
#pragma once

#include <ostream>

namespace occsim::app {

// Runs the occsim command with these arguments and returns its exit code (see exit_codes.h).
// Results go to `out` only once complete; diagnostics and warnings go to `err`.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

// Runs the occsim command as the program does, on std::cout and std::cerr: returns its exit code,
// or kExitOutputFailed if standard output cannot be written, or report_failure's code for an
// exception; none escapes (main, and sweep cases run in a fork of the sweep).
int run_program_main(int argc, const char* const* argv);

}  // namespace occsim::app
