// A finished run's channels, from whichever file occsim run wrote (output.channels_format):
// RUN_DIR/channels.npz if it is there, else RUN_DIR/channels.csv.
#pragma once

#include <string>

#include "channels/channels.h"

namespace occsim::app {

// Returns the channels of the run in `run_dir`; throws scenes::InputError when it has neither
// file or the file is not occsim's.
Channels read_run_channels(const std::string& run_dir);

}  // namespace occsim::app
