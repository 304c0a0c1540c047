#include "app/failure_report.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>

#include "app/exit_codes.h"
#include "app/interrupt.h"
#include "io/output_error.h"
#include "scenes/input_error.h"

namespace occsim::app {
namespace {

constexpr const char* kRemoved = "; unfinished outputs removed, earlier results untouched";
constexpr const char* kLeft =
    "; earlier results untouched (a FOLDER.partial-PID left is removed by the next run to "
    "FOLDER)";

}  // namespace

int report_failure(std::exception_ptr failure, std::ostream& err, bool unwound) {
  const char* const kCleanedUp = unwound ? kRemoved : kLeft;
  try {
    std::rethrow_exception(failure);
  } catch (const scenes::InputError& e) {
    err << e.what() << '\n';
    return kExitBadInput;
  } catch (const Interrupted& e) {
    err << "occsim: " << e.what() << kCleanedUp << '\n';
    return kExitSignalBase + e.signal();
  } catch (const io::OutputError& e) {
    err << "occsim: " << e.what() << kCleanedUp << '\n';
    return kExitOutputFailed;
  } catch (const std::filesystem::filesystem_error& e) {
    err << "occsim: " << e.path1().string() << ": " << e.code().message() << kCleanedUp << '\n';
    return kExitOutputFailed;
  } catch (const std::bad_alloc&) {
    err << "occsim: out of memory" << kCleanedUp
        << " (a shorter sim.duration_s or a lower sim.sample_rate_hz needs less)\n";
    return kExitFailed;
  } catch (const std::exception& e) {
    err << "occsim: cannot go on: " << e.what() << kCleanedUp << '\n';
    return kExitFailed;
  } catch (...) {
    err << "occsim: cannot go on: an unknown exception (a bug)" << kCleanedUp << '\n';
    return kExitFailed;
  }
}

void install_last_resort_handler() {
  std::set_terminate([] {
    const std::exception_ptr failure = std::current_exception();
    const int code = failure ? report_failure(failure, std::cerr, false) : kExitFailed;
    if (!failure) std::cerr << "occsim: cannot go on: std::terminate without an exception (a bug)\n";
    std::cerr.flush();
    // No unwinding is possible from here: _Exit skips destructors and atexit handlers, which
    // might throw again.
    std::_Exit(code);
  });
}

}  // namespace occsim::app
