// Other programs occsim starts (its own `occsim run` for an MPI sweep's cases, Python for plots,
// ffmpeg for videos), with their output sent to files.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace occsim::app {

// Starts args[0] (a path, or a name looked up on PATH) with the arguments, its stdout written to
// stdout_path and its stderr to stderr_path (empty: inherited); returns its process id, or -1
// with errno set to the reason if it cannot be started (or an output file cannot be opened).
pid_t start_program(std::vector<std::string> args, const std::string& stdout_path = "",
                    const std::string& stderr_path = "");

// Returns the exit code of a program run to completion as start_program starts it, or -1 if it
// could not start or did not exit normally.
int run_program(std::vector<std::string> args, const std::string& stdout_path = "",
                const std::string& stderr_path = "");

// Returns the exit code of a program start_program started, once it has exited (waiting for it),
// or -1 for no program (pid < 0) or one that did not exit normally.
int wait_program(pid_t pid);

// Returns true if `program` is an executable on PATH.
bool on_path(const std::string& program);

}  // namespace occsim::app
