#include "app/run_channels.h"

#include <filesystem>

#include "app/channels_csv.h"
#include "app/channels_npz.h"
#include "scenes/text_file.h"

namespace occsim::app {

Channels read_run_channels(const std::string& run_dir) {
  const std::filesystem::path dir(run_dir);
  const std::string npz = (dir / "channels.npz").string();
  if (std::filesystem::exists(npz))
    return read_channels_npz(scenes::read_input_file(npz, "a channels.npz written by occsim run"),
                             npz);
  const std::string csv = (dir / "channels.csv").string();
  return read_channels_csv(
      scenes::read_input_file(csv, "a channels.csv or channels.npz written by occsim run"), csv);
}

}  // namespace occsim::app
