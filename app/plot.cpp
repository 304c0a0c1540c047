#include "app/plot.h"

#include "app/plot_script.h"
#include "scenes/input_error.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

extern char** environ;

namespace occsim::app {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

int run_quietly(std::vector<std::string> args, const std::string& log) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  pid_t pid = 0;
  int status = 0;
  const bool started = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ) == 0;
  posix_spawn_file_actions_destroy(&files);
  if (!started || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace

bool plotting_available() {
  return ::access(kPython, X_OK) == 0 &&
         run_quietly({kPython, "-c", "import matplotlib"}, "/dev/null") == 0;
}

bool make_plots(const std::string& kind, const std::string& dir, std::ostream& err) {
  if (!plotting_available()) {
    err << "occsim: no plots: " << kPython
        << " cannot import matplotlib (apt-get install python3-matplotlib)\n";
    return false;
  }
  const std::filesystem::path script = std::filesystem::path(dir) / ".occsim_plot.py";
  const std::filesystem::path log = std::filesystem::path(dir) / ".occsim_plot.log";
  std::ofstream(script) << kPlotScript;
  const int code = run_quietly({kPython, script.string(), kind, dir}, log.string());
  std::filesystem::remove(script);
  if (code != 0) {
    std::ifstream in(log);
    std::string last, line;
    while (std::getline(in, line)) last = line;
    err << "occsim: plots failed: " << last << '\n';
  }
  std::filesystem::remove(log);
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
  if (!make_plots(kind, dir, err)) return 1;
  out << (d / "plots").string() << ": " << kind << " plots\n";
  return 0;
}

}  // namespace occsim::app
