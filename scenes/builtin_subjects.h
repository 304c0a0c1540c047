// The built-in composite subjects p5, p25, p50, p75 and p95 of Hanavan's Table IV, compiled in
// from assets/subjects/*.toml so that the occsim binary needs no asset path.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenes/anthropometry_file.h"

namespace occsim::scenes {

// Returns the built-in subject names in percentile order ("p5" ... "p95").
const std::vector<std::string>& builtin_subject_names();

// Returns the built-in subject of this name, parsed, or nothing if there is none.
std::optional<AnthropometryFile> builtin_subject(std::string_view name);

// Returns the built-in composite subjects' dimensions (p5 ... p95), the proportions that
// subjects from stature and mass take.
std::vector<body::Anthropometry> builtin_composites();

// Returns a subject of this stature (m) and mass (kg) built from the built-in composites
// (body/stature_mass_subject.h), named "stature S m, mass M kg". `stature_at` and `mass_at` say
// where each value was given (file, line, key) for messages; sex "male" (Hanavan's composites
// are men). Throws InputError for a request no adult makes or a sex without composites; the
// result's warnings carry the design's (a mass outside Barter's regressions).
AnthropometryFile stature_mass_subject(double stature_m, double mass_kg, const std::string& sex,
                                       const Diagnostic& stature_at, const Diagnostic& mass_at,
                                       const Diagnostic& sex_at);

// Returns the percentile of a built-in subject name ("p50" -> 50).
int percentile_of(std::string_view builtin_name);

}  // namespace occsim::scenes
