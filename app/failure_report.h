// The one place an exception becomes a message and an exit code (app/exit_codes.h): the
// subcommands' errors, and the last-resort handlers in main() (an exception that escaped, one
// thrown on another thread) for everything else.
#pragma once

#include <exception>
#include <ostream>

namespace occsim::app {

// Writes the message for `failure` as one line per problem on `err`; returns its exit code:
// scenes::InputError 2, io::OutputError and std::filesystem::filesystem_error 4, Interrupted
// 128 + signal, anything else (std::bad_alloc, an OpenGL failure, a bug) 5. `unwound`: the
// failure's stack has unwound, so the unfinished outputs are gone (not so in std::terminate).
int report_failure(std::exception_ptr failure, std::ostream& err, bool unwound = true);

// Makes std::terminate (an exception leaving a thread, or thrown while one unwinds) print
// report_failure's message and exit with its code instead of aborting.
void install_last_resort_handler();

}  // namespace occsim::app
