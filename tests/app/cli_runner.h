// Runs the occsim command in-process for tests.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"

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

// Returns the lines of a text.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

}  // namespace occsim::test
