#include "app/plot.h"

#include "app/child_process.h"
#include "app/exit_codes.h"
#include "app/plot_script.h"
#include "io/content_hash.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "scenes/input_error.h"

#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

namespace occsim::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPython = "/usr/bin/python3";
// occsim_plot.py's exit status when matplotlib cannot be imported (NO_MATPLOTLIB_EXIT there).
constexpr int kScriptNoMatplotlib = 3;
constexpr const char* kStampName = ".made_from";

// Returns the stamp's first line: a hash of the script, the kind and the source files' bytes.
std::string source_hash(const std::string& kind, const fs::path& dir) {
  io::ContentHash h;
  h.add_field(kPlotScript).add_field(kind);
  const std::vector<const char*> sources =
      kind == "run"       ? std::vector<const char*>{"channels.csv", "channels.npz", "summary.json"}
      : kind == "compare" ? std::vector<const char*>{"compare.csv", "compare_curves.csv"}
      : kind == "joint_moments"
          ? std::vector<const char*>{"joint_moments.csv", "joint_moment_onsets.csv"}
      : kind == "regions" ? std::vector<const char*>{"regions.csv", "region_curves.csv"}
      : kind == "bands"   ? std::vector<const char*>{"bands.csv"}
                          : std::vector<const char*>{"sweep.csv"};
  for (const char* name : sources)
    h.add_field(io::read_own_file((dir / name).string()).value_or(""));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.value()));
  return hex;
}

// Returns true if DIR/plots/.made_from names `hash` and every plot it lists still exists.
bool up_to_date(const fs::path& plots, const std::string& hash) {
  std::istringstream in(io::read_own_file((plots / kStampName).string()).value_or(""));
  std::string line;
  if (!std::getline(in, line) || line != hash) return false;
  while (std::getline(in, line))
    if (!fs::exists(plots / line)) return false;
  return true;
}

// Writes DIR/plots/.made_from: the hash, then the PNG files in plots/, one per line.
void write_stamp(const fs::path& plots, const std::string& hash) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(plots))
    if (e.path().extension() == ".png") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string text = hash + "\n";
  for (const std::string& n : names) text += n + "\n";
  io::write_file(plots / kStampName, text);
}

// The script and its log, beside the files it plots.
fs::path script_path(const std::string& dir) { return fs::path(dir) / ".occsim_plot.py"; }
fs::path log_path(const std::string& dir) { return fs::path(dir) / ".occsim_plot.log"; }

// Removes the script and its log, if they are there.
void remove_script_and_log(const std::string& dir) {
  std::error_code ignored;
  fs::remove(script_path(dir), ignored);
  fs::remove(log_path(dir), ignored);
}

}  // namespace

PlotsInProgress::PlotsInProgress(std::string kind, std::string dir)
    : dir_(std::move(dir)), hash_(source_hash(kind, dir_)) {
  up_to_date_ = up_to_date(fs::path(dir_) / "plots", hash_);
  if (up_to_date_) return;
  io::write_file(script_path(dir_), kPlotScript);
  pid_ = start_program({kPython, script_path(dir_).string(), kind, dir_}, "/dev/null",
                       log_path(dir_).string());
}

PlotsInProgress::~PlotsInProgress() {
  if (finished_ || up_to_date_) return;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    wait_program(pid_);
  }
  remove_script_and_log(dir_);
}

PlotOutcome PlotsInProgress::finish(std::ostream& err) {
  if (up_to_date_) return PlotOutcome::up_to_date;
  finished_ = true;
  const int code = wait_program(pid_);
  const fs::path plots = fs::path(dir_) / "plots";
  PlotOutcome outcome = PlotOutcome::made;
  if (code == kScriptNoMatplotlib || code == -1) {  // -1: no /usr/bin/python3 to start
    outcome = PlotOutcome::no_matplotlib;
  } else if (code != 0) {
    outcome = PlotOutcome::failed;
    std::istringstream in(io::read_own_file(log_path(dir_).string()).value_or(""));
    std::string last, line;
    while (std::getline(in, line)) last = line;
    err << "occsim: plots failed: " << last << '\n';
  } else {
    write_stamp(plots, hash_);
  }
  remove_script_and_log(dir_);
  return outcome;
}

PlotOutcome make_plots(const std::string& kind, const std::string& dir, std::ostream& err) {
  return PlotsInProgress(kind, dir).finish(err);
}

int plot_directory(const std::string& dir, std::ostream& out, std::ostream& err) {
  const fs::path d(dir);
  const char* kind = fs::exists(d / "sweep.csv")                                        ? "sweep"
                     : fs::exists(d / "channels.csv") || fs::exists(d / "channels.npz") ? "run"
                     : fs::exists(d / "compare.csv")                                    ? "compare"
                                                                                        : nullptr;
  if (kind == nullptr)
    throw scenes::InputError(
        {{dir, 0, "dir",
          "holds neither channels.csv (or .npz), sweep.csv nor compare.csv (allowed: "
          "a run, sweep or compare directory)"}});
  switch (make_plots(kind, dir, err)) {
    case PlotOutcome::no_matplotlib:
      err << "occsim: no plots: " << kPython
          << " cannot import matplotlib (apt-get install python3-matplotlib)\n";
      return kExitNoPlots;
    case PlotOutcome::failed:
      return kExitNoPlots;
    case PlotOutcome::up_to_date:
      out << (d / "plots").string() << ": " << kind << " plots, up to date\n";
      return kExitOk;
    case PlotOutcome::made:
      break;
  }
  out << (d / "plots").string() << ": " << kind << " plots\n";
  return kExitOk;
}

}  // namespace occsim::app
