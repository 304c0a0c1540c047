// Errors in user input, reported as "FILE:LINE: key: problem (allowed range, unit)".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace occsim::scenes {

// One problem in an input: where it is and what is wrong.
struct Diagnostic {
  std::string file;     // path as the user gave it, or a built-in asset's name
  int line = 0;         // 1-based; 0 when the problem concerns no line (a missing file, a flag)
  std::string key;      // the offending key, dotted for nested tables
  std::string problem;  // the value, what is wrong and the allowed range with its unit

  // Returns the diagnostic as one line: "FILE:LINE: key: problem" ("FILE: key: problem" when
  // there is no line).
  std::string to_string() const;
};

// Thrown for any bad input; what() lists every diagnostic, one per line, in file order.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  // Returns the diagnostics, sorted by line.
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace occsim::scenes
