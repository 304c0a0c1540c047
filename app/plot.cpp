#include "app/plot.h"

#include "app/child_process.h"
#include "app/exit_codes.h"
#include "app/plot_script.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "scenes/input_error.h"

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <vector>

namespace occsim::app {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

}  // namespace

bool plotting_available() {
  return ::access(kPython, X_OK) == 0 &&
         run_program({kPython, "-c", "import matplotlib"}, "/dev/null", "/dev/null") == 0;
}

bool make_plots(const std::string& kind, const std::string& dir, std::ostream& err) {
  const std::filesystem::path script = std::filesystem::path(dir) / ".occsim_plot.py";
  const std::filesystem::path log = std::filesystem::path(dir) / ".occsim_plot.log";
  io::write_file(script, kPlotScript);
  const int code = run_program({kPython, script.string(), kind, dir}, "/dev/null", log.string());
  std::error_code ignored;
  std::filesystem::remove(script, ignored);
  if (code != 0) {
    std::istringstream in(io::read_own_file(log.string()).value_or(""));
    std::string last, line;
    while (std::getline(in, line)) last = line;
    err << "occsim: plots failed: " << last << '\n';
  }
  std::filesystem::remove(log, ignored);
  return code == 0;
}

int plot_directory(const std::string& dir, std::ostream& out, std::ostream& err) {
  const std::filesystem::path d(dir);
  const char* kind = std::filesystem::exists(d / "sweep.csv")      ? "sweep"
                     : std::filesystem::exists(d / "channels.csv") ? "run"
                                                                   : nullptr;
  if (kind == nullptr)
    throw scenes::InputError({{dir, 0, "dir",
                               "holds neither channels.csv nor sweep.csv (allowed: "
                               "a run or sweep directory)"}});
  if (!plotting_available()) {
    err << "occsim: no plots: " << kPython
        << " cannot import matplotlib (apt-get install python3-matplotlib)\n";
    return kExitNoPlots;
  }
  if (!make_plots(kind, dir, err)) return kExitNoPlots;
  out << (d / "plots").string() << ": " << kind << " plots\n";
  return kExitOk;
}

}  // namespace occsim::app
