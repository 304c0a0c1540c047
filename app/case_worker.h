// A copy of this process (fork) that runs a sweep's cases one after another, each with its output
// in its own files, and stays between them. A copy per case paid at every case for what a copy
// that stays pays once: the fork, the copy's first writes to the memory it shares with the sweep
// and its fresh memory faulted in page by page (about 5 us a page on this project's virtual
// machines), and the process's end. frontal_belted's cases, 20 on one core: 1.53 s as a copy
// each, 1.18 s run one after another in one process (channels.npz byte-identical).
// Messages on a socket pair: to the copy, a case's output files and arguments; back, its exit code.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace occsim::app {

class CaseWorker {
 public:
  // What the copy does with a case's arguments: returns the case's exit code (exceptions are
  // the function's to report; one that escapes ends the copy with kExitFailed).
  using Run = std::function<int(const std::vector<std::string>& args)>;

  // Starts the copy, waiting for cases. Only for a process running one thread: the copy has the
  // calling thread alone. Throws std::system_error if the sockets or the copy cannot be made.
  explicit CaseWorker(const Run& run);
  // Closes the copy's input, so that it ends once idle, and waits for it.
  ~CaseWorker();
  CaseWorker(const CaseWorker&) = delete;
  CaseWorker& operator=(const CaseWorker&) = delete;

  // Returns the copy's process id.
  pid_t pid() const { return pid_; }
  // Returns a descriptor that is readable once the case given last has ended (or the copy has).
  int ended_fd() const { return socket_; }
  // Gives the copy a case: `args` run with stdout written to stdout_path and stderr to
  // stderr_path (both opened here first, so that one that cannot be opened is this process's
  // error); returns false with errno set if a file cannot be opened or the copy is gone.
  bool give(const std::vector<std::string>& args, const std::string& stdout_path,
            const std::string& stderr_path);
  // Once ended_fd() is readable: returns the case's status as waitpid gives it (the exit code
  // its run returned; or, if the copy ended with it, how the copy ended, and the copy is gone).
  int ended();
  // Returns false once the copy is gone.
  bool alive() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
  int socket_ = -1;  // this process's end: cases go out, exit codes come back
};

}  // namespace occsim::app
