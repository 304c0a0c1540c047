#include "app/case_worker.h"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <system_error>

#include "app/exit_codes.h"
#include "app/interrupt.h"

namespace occsim::app {
namespace {

// This process's ends of the sockets to its copies: a copy closes the others' (it would hold
// them open, and a copy whose input stays open never ends).
std::vector<int>& own_ends() {
  static std::vector<int> ends;
  return ends;
}

// Sends all of `bytes`; returns false with errno set if the other end is gone.
bool send_all(int fd, const void* bytes, std::size_t n) {
  const char* p = static_cast<const char*>(bytes);
  while (n > 0) {
    const ssize_t sent = ::send(fd, p, n, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    p += sent;
    n -= static_cast<std::size_t>(sent);
  }
  return true;
}

// Receives exactly n bytes; returns false at the end of the stream, on an error, or, if
// `until_stop`, in a wait broken by SIGINT or SIGTERM once a stop is requested.
bool receive_all(int fd, void* bytes, std::size_t n, bool until_stop) {
  char* p = static_cast<char*>(bytes);
  while (n > 0) {
    const ssize_t got = ::recv(fd, p, n, 0);
    if (got < 0 && errno == EINTR && !(until_stop && interrupt_requested())) continue;
    if (got <= 0) return false;
    p += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

// A case as sent: stdout path, stderr path, then the arguments, each ending in '\0'.
std::vector<std::string> fields(const std::string& message) {
  std::vector<std::string> out;
  for (std::size_t at = 0; at < message.size();) {
    const std::size_t end = message.find('\0', at);
    out.push_back(message.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

// Runs the cases that arrive on `in` and reports each one's exit code; ends at the end of its
// input, or after the case during which a stop was requested.
[[noreturn]] void serve(int in, const CaseWorker::Run& run) {
  for (;;) {
    std::uint32_t size = 0;
    std::string message;
    if (!receive_all(in, &size, sizeof size, true)) ::_exit(kExitOk);
    message.resize(size);
    if (!receive_all(in, message.data(), size, true)) ::_exit(kExitOk);
    const std::vector<std::string> f = fields(message);
    std::int32_t code = kExitOutputFailed;
    const int out = ::open(f[0].c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    const int err = ::open(f[1].c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (out >= 0 && err >= 0) {
      ::dup2(out, STDOUT_FILENO);
      ::dup2(err, STDERR_FILENO);
      std::cout.clear();  // a case whose output failed leaves nothing to the next
      std::cerr.clear();
      try {
        code = run(std::vector<std::string>(f.begin() + 2, f.end()));
      } catch (...) {
        ::_exit(kExitFailed);  // run reports its own failures; nothing may unwind into the caller
      }
      std::cout.flush();
      std::cerr.flush();
      std::fflush(nullptr);
    }
    for (const int fd : {out, err})
      if (fd >= 0) ::close(fd);
    if (!send_all(in, &code, sizeof code) || interrupt_requested()) ::_exit(code);
  }
}

}  // namespace

CaseWorker::CaseWorker(const Run& run) {
  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    throw std::system_error(errno, std::generic_category(), "socketpair");
  // What this process has buffered is written once, by this process, not by the copy as well.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  pid_ = ::fork();
  if (pid_ == 0) {
    for (const int fd : own_ends()) ::close(fd);
    ::close(ends[0]);
    serve(ends[1], run);
  }
  const int reason = errno;
  ::close(ends[1]);
  if (pid_ < 0) {
    ::close(ends[0]);
    throw std::system_error(reason, std::generic_category(), "fork");
  }
  socket_ = ends[0];
  own_ends().push_back(socket_);
}

CaseWorker::~CaseWorker() {
  if (socket_ >= 0) {
    own_ends().erase(std::find(own_ends().begin(), own_ends().end(), socket_));
    ::close(socket_);
  }
  if (pid_ > 0)
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
}

bool CaseWorker::give(const std::vector<std::string>& args, const std::string& stdout_path,
                      const std::string& stderr_path) {
  for (const std::string* path : {&stdout_path, &stderr_path}) {
    const int fd = ::open(path->c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    ::close(fd);
  }
  std::string message = stdout_path + '\0' + stderr_path + '\0';
  for (const std::string& a : args) message += a + '\0';
  const auto size = static_cast<std::uint32_t>(message.size());
  return pid_ > 0 && send_all(socket_, &size, sizeof size) &&
         send_all(socket_, message.data(), message.size());
}

int CaseWorker::ended() {
  std::int32_t code = 0;
  if (receive_all(socket_, &code, sizeof code, false)) return W_EXITCODE(code, 0);
  // The copy ended during the case: how it ended is the case's.
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return status;
}

}  // namespace occsim::app
