// Runs the occsim command in-process for tests.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli.h"
#include "io/input_file.h"

namespace occsim::test {

struct Result {
  int code;
  std::string out;
  std::string err;
};

// Returns the exit code and output of `occsim ARGS...`.
inline Result occsim_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "occsim");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = app::run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

// Returns the contents of a file (empty if it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
  return io::read_own_file(p.string()).value_or("");
}

// Writes a file (for test inputs).
inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// Returns an empty folder for one test's outputs, below the temporary folder.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("occsim_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Returns an empty folder for outputs that the test cases of one process share: ctest runs each
// case in a process of its own, several at once, so the folder's name carries the process id;
// it is removed when the process ends.
inline std::filesystem::path process_scratch_dir(const std::string& name) {
  struct Removed {
    std::vector<std::filesystem::path> dirs;
    ~Removed() {
      std::error_code ignored;
      for (const std::filesystem::path& d : dirs) std::filesystem::remove_all(d, ignored);
    }
  };
  static Removed made;
  made.dirs.push_back(scratch_dir(name + "_" + std::to_string(::getpid())));
  return made.dirs.back();
}

// Returns the folder of a frontal_belted run without frames or plots, made into the process
// scratch folder `name` with `sets` (KEY=VALUE each); the run must succeed.
inline std::filesystem::path frontal_belted_run(const std::string& name,
                                                const std::vector<std::string>& sets) {
  const std::filesystem::path dir = process_scratch_dir(name) / "run";
  std::vector<std::string> args = {
      "run", std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml", "--out", dir.string(),
      "--no-render", "--no-plot"};
  for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
  if (occsim_cli(args).code != 0) throw std::runtime_error("the test's run of frontal_belted failed");
  return dir;
}

// Returns true if a file or folder is named as unfinished (NAME.partial-PID).
inline bool is_partial(const std::filesystem::path& p) {
  return p.filename().string().find(".partial-") != std::string::npos;
}

// Returns the unfinished folders (NAME.partial-PID) directly in `dir`.
inline std::vector<std::filesystem::path> partial_folders(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> found;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (is_partial(e.path())) found.push_back(e.path());
  return found;
}

// Returns the lines of a text.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

}  // namespace occsim::test
