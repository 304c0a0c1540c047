// The restraint sections of a scene file: [[belt]] (webbing, route through rings and body points,
// retractor, pretensioner, load limiter) and [chest] (the thorax under the belts).
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "scenes/scene.h"
#include "scenes/toml_reader.h"

namespace occsim::scenes {

// Reads the [[belt]] array of tables (absent: no belts).
void read_belts(TomlReader& in, const toml::node* array, std::vector<BeltFileSpec>& out);

// Reads a soft-tissue table, [chest] or [abdomen] by `key` (absent: the defaults in `out`).
void read_tissue(TomlReader& in, const toml::table& t, const std::string& key,
                 restraints::SoftTissueSpec& out);

// Returns the name a route point gives its channels: the ring's, the landmark's, or
// <segment>_<index> for a point given in a segment's frame.
std::string route_point_name(const BeltRoutePoint& p, std::size_t index);

}  // namespace occsim::scenes
