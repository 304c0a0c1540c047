// Anthropometry files: Hanavan's 25 dimensions in TOML, with the unit system declared.
//
//   units = "in_lb"     # or "m_kg": lengths in inches and weight in pounds, or metres and kg
//   name = "subject 7"  # optional
//   W = 161.9           # every symbol of Hanavan's Table I, exactly once
//   STAT = 69.1
//   ...
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "body/anthropometry.h"
#include "scenes/input_error.h"

namespace occsim::scenes {

struct AnthropometryFile {
  std::string name;                   // the file's `name`, or its path
  body::Anthropometry anthropometry;  // SI
  body::UnitSystem units{};           // as declared in the file
  std::vector<Diagnostic> warnings;   // e.g. a weight outside Barter's 120-240 lb
};

// Checks file.anthropometry's dimensions (body::find_problems in file.units): adds each warning
// to file.warnings with " (warning)" appended, and throws InputError listing the errors. `where`
// returns each problem's diagnostic (file, line, key and text).
void check_dimensions(AnthropometryFile& file,
                      const std::function<Diagnostic(const body::DimensionProblem&)>& where);

// Returns the parsed anthropometry of TOML text; `source` names it in messages. Throws
// InputError listing every problem: syntax, missing or unknown keys, non-numeric values, missing
// units, implausible values and dimension sets that make a segment impossible.
AnthropometryFile parse_anthropometry(std::string_view toml_text, const std::string& source);

// Returns the parsed anthropometry file at `path`. Throws InputError as parse_anthropometry,
// and if the file cannot be read.
AnthropometryFile read_anthropometry_file(const std::string& path);

}  // namespace occsim::scenes
