// channels.csv: one row per sample, one column per channel, header of channel names with units.
#pragma once

#include <string>

#include "engine/channels.h"

namespace occsim::app {

// Returns the channels as CSV text, numbers in shortest round-trip form.
std::string channels_csv(const engine::Channels& channels);

}  // namespace occsim::app
