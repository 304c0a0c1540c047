// The body the fuzz targets read files for: the p50 subject's articulation, built once.
#pragma once

#include "body/hanavan_design.h"
#include "engine/articulation.h"
#include "scenes/builtin_subjects.h"

namespace occsim::fuzz {

// Returns the articulation of the p50 subject's body.
inline const engine::Articulation& p50_articulation() {
  static const engine::Articulation a = engine::full_body_articulation(
      body::design_body(scenes::builtin_subject("p50")->anthropometry));
  return a;
}

}  // namespace occsim::fuzz
