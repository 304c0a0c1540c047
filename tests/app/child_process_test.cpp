// A copy of this process (app::start_copy, how a sweep runs its cases): its output goes to the
// files given, it exits with what its body returns, and a file that cannot be opened is this
// process's error.
#include "app/child_process.h"

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cerrno>
#include <iostream>
#include <stdexcept>

#include "app/exit_codes.h"
#include "tests/app/cli_runner.h"

namespace occsim {
namespace {

// Returns the exit code of the copy `pid` once it ends (-1 if it did not exit).
int exit_code(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

TEST_CASE(
    "a copy of this process runs its body, its output in the files given, its code its exit") {
  const std::filesystem::path dir = test::scratch_dir("start_copy");
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const pid_t pid = app::start_copy(
      [] {
        std::cout << "to stdout\n";
        std::cerr << "to stderr\n";
        return 3;
      },
      out, err);
  REQUIRE(pid > 0);
  CHECK(exit_code(pid) == 3);
  CHECK(test::read_text(out) == "to stdout\n");
  CHECK(test::read_text(err) == "to stderr\n");
}

TEST_CASE("a copy whose body throws exits with kExitFailed and unwinds nothing of its caller") {
  const std::filesystem::path dir = test::scratch_dir("start_copy_throws");
  const pid_t pid = app::start_copy([]() -> int { throw std::runtime_error("lost"); },
                                    (dir / "out.txt").string(), (dir / "err.txt").string());
  REQUIRE(pid > 0);
  CHECK(exit_code(pid) == app::kExitFailed);
}

TEST_CASE("an output file that cannot be opened starts no copy and gives the reason") {
  const std::filesystem::path dir = test::scratch_dir("start_copy_missing");
  errno = 0;
  CHECK(app::start_copy([] { return 0; }, (dir / "no" / "out.txt").string(), "") == -1);
  CHECK(errno == ENOENT);
  errno = 0;
  CHECK(app::start_copy([] { return 0; }, "", (dir / "no" / "err.txt").string()) == -1);
  CHECK(errno == ENOENT);
}

}  // namespace
}  // namespace occsim
