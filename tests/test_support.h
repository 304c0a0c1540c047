// Helpers shared by the test suites: the composite subjects' models and file access.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "body/hanavan_design.h"
#include "engine/articulation.h"
#include "scenes/builtin_subjects.h"

namespace occsim::test {

// Returns the body model of a built-in composite subject ("p5" ... "p95").
inline body::BodyModel composite_model(const std::string& name) {
  return body::design_body(scenes::builtin_subject(name)->anthropometry);
}

// Returns the articulation of the p50 subject's body (built once).
inline const engine::Articulation& p50_articulation() {
  static const engine::Articulation a = engine::full_body_articulation(composite_model("p50"));
  return a;
}

// Returns the text of a file below the source tree.
inline std::string read_source_file(const std::string& relative_path) {
  std::ifstream in(std::string(OCCSIM_SOURCE_DIR) + "/" + relative_path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace occsim::test
