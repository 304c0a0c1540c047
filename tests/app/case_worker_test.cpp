// A copy of this process that runs a sweep's cases one after another (app::CaseWorker): each
// case's output goes to its own files and its exit code comes back; the copy keeps its memory
// from case to case; a case that ends the copy reports how, and an output file that cannot be
// opened is this process's error.
#include "app/case_worker.h"

#include <doctest/doctest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>

#include <cerrno>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/exit_codes.h"
#include "tests/app/cli_runner.h"

namespace occsim {
namespace {

// Waits until the case given last has ended; returns its status.
int wait_ended(app::CaseWorker& w) {
  pollfd p{w.ended_fd(), POLLIN, 0};
  REQUIRE(::poll(&p, 1, 10000) == 1);
  return w.ended();
}

// What the copy does with a case: prints its arguments, counts the cases it has run (in its own
// memory, kept between them), and returns the number its first argument names.
int count_and_echo(const std::vector<std::string>& args) {
  static int cases = 0;
  ++cases;
  if (args.at(0) == "throw") throw std::runtime_error("lost");
  if (args.at(0) == "die") ::raise(SIGKILL);
  std::cout << "case " << cases << ":";
  for (const std::string& a : args) std::cout << ' ' << a;
  std::cout << '\n';
  std::cerr << "log of case " << cases << '\n';
  return std::stoi(args.at(0));
}

TEST_CASE("a case worker runs cases one after another, each with its own output and exit code") {
  const std::filesystem::path dir = test::scratch_dir("case_worker");
  app::CaseWorker w(count_and_echo);
  for (int i = 1; i <= 3; ++i) {
    const std::string out = (dir / ("out" + std::to_string(i))).string();
    const std::string err = (dir / ("err" + std::to_string(i))).string();
    REQUIRE(w.give({std::to_string(i + 1), "x y"}, out, err));
    const int status = wait_ended(w);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == i + 1);
    // The count goes on: the same copy, its memory kept.
    CHECK(test::read_text(out) ==
          "case " + std::to_string(i) + ": " + std::to_string(i + 1) + " x y\n");
    CHECK(test::read_text(err) == "log of case " + std::to_string(i) + "\n");
  }
  CHECK(w.alive());
}

TEST_CASE("a case that throws or kills its copy reports how the copy ended") {
  const std::filesystem::path dir = test::scratch_dir("case_worker_end");
  const std::string out = (dir / "out").string(), err = (dir / "err").string();
  {
    app::CaseWorker w(count_and_echo);
    REQUIRE(w.give({"throw"}, out, err));
    const int status = wait_ended(w);
    CHECK((WIFEXITED(status) && WEXITSTATUS(status) == app::kExitFailed));
    CHECK_FALSE(w.alive());
    CHECK_FALSE(w.give({"1"}, out, err));  // gone: it takes no more cases
  }
  app::CaseWorker w(count_and_echo);
  REQUIRE(w.give({"die"}, out, err));
  const int status = wait_ended(w);
  CHECK((WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL));
  CHECK_FALSE(w.alive());
}

TEST_CASE("an output file that cannot be opened gives no case to the worker and says why") {
  const std::filesystem::path dir = test::scratch_dir("case_worker_missing");
  app::CaseWorker w(count_and_echo);
  errno = 0;
  CHECK_FALSE(w.give({"0"}, (dir / "no" / "out").string(), (dir / "err").string()));
  CHECK(errno == ENOENT);
  // The worker still waits for a case.
  REQUIRE(w.give({"7"}, (dir / "out").string(), (dir / "err").string()));
  const int status = wait_ended(w);
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 7));
}

}  // namespace
}  // namespace occsim
