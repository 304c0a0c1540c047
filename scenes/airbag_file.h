// The [[airbag]] blocks of a scene file: a passenger, driver or knee bag's module, deployment,
// size, firing and inflator, vents and leakage (restraints/airbag.h), with defaults per kind
// (docs/airbags.md gives each default's source).
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "restraints/airbag.h"
#include "scenes/toml_reader.h"

namespace occsim::scenes {

// Returns the defaults of a bag of this kind ("passenger", "driver" or "knee").
restraints::AirbagSpec default_airbag(const std::string& kind);

// Reads the [[airbag]] array of tables (absent: no airbags).
void read_airbags(TomlReader& in, const toml::node* array,
                  std::vector<restraints::AirbagSpec>& out);

}  // namespace occsim::scenes
