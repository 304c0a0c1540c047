// Runs the occsim program itself (build/occsim) as a separate process, for tests that signal or
// kill it as a user or a batch system would.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

extern char** environ;

namespace occsim::test {

// Starts `occsim ARGS...` in a process group of its own (so that a signal to -pid reaches it and
// its children), stderr to `stderr_path`; returns its process id (-1 if it could not start).
inline pid_t start_occsim(std::vector<std::string> args,
                          const std::string& stderr_path = "/dev/null") {
  args.insert(args.begin(), OCCSIM_BINARY);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &files, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  return spawned == 0 ? pid : -1;
}

// Waits for a started process to end; returns its wait status.
inline int wait_for_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// Polls `condition` every 10 ms for up to `timeout_s`; returns whether it became true.
inline bool wait_until(const std::function<bool()>& condition, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// How a program run by run_occsim is started.
struct ProgramSetup {
  std::optional<rlim_t> file_size_limit_bytes;  // RLIMIT_FSIZE (ulimit -f): a full disk
  std::vector<std::string> environment;         // NAME=VALUE added to the test's environment
  std::string stdout_path = "/dev/null";
};

// What a program run by run_occsim did.
struct ProgramResult {
  int exit_code = -1;  // -1 if a signal ended it
  int signal = 0;      // the signal that ended it, if one did
  std::string err;     // its standard error
};

// Runs `occsim ARGS...` to its end with `setup`; returns its exit code and standard error.
inline ProgramResult run_occsim(std::vector<std::string> args, const ProgramSetup& setup,
                                const std::string& stderr_path) {
  args.insert(args.begin(), OCCSIM_BINARY);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Everything the child needs is built before fork(): after it only async-signal-safe calls.
  std::vector<std::string> env_text(setup.environment);
  for (char** e = environ; *e != nullptr; ++e) env_text.emplace_back(*e);
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open(setup.stdout_path.c_str(), O_WRONLY);
    const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || ::dup2(out, STDOUT_FILENO) < 0 || ::dup2(err, STDERR_FILENO) < 0)
      ::_exit(126);
    if (setup.file_size_limit_bytes) {
      const struct rlimit limit = {*setup.file_size_limit_bytes, *setup.file_size_limit_bytes};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(126);
    }
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  ProgramResult r;
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  std::ifstream in(stderr_path);
  std::ostringstream text;
  text << in.rdbuf();
  r.err = text.str();
  return r;
}

}  // namespace occsim::test
