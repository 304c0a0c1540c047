// SIGINT and SIGTERM as requests to stop: the long loops (simulation, frames, sweep cases) poll
// for them and unwind, so that temporary folders are removed and no output is left half written.
// A second signal of the same kind ends the process at once.
#pragma once

#include <stdexcept>

namespace occsim::app {

// Thrown where a loop notices a stop request; the command exits with 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  // Returns the signal that asked to stop (SIGINT or SIGTERM).
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Makes SIGINT and SIGTERM set the stop request instead of ending the process.
void install_interrupt_handlers();

// Returns true once SIGINT or SIGTERM has arrived.
bool interrupt_requested();

// Returns the signal that arrived (SIGINT or SIGTERM), 0 if none.
int interrupt_signal();

// Throws Interrupted if SIGINT or SIGTERM has arrived.
void throw_if_interrupted();

}  // namespace occsim::app
