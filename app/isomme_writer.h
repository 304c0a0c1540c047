// Writes an ISO-MME data set (scenes/isomme_data_set.h) as its files: "name :value" lines with
// the name padded to 28 characters (the colon in column 29), CR LF ends, at most 80 characters
// (longer values are cut), plain ASCII (any other byte, a tab or a control character becomes
// '?'); samples one per line as %.6E (seven significant digits, as customary; zero without a
// sign) or NOVALUE for NaN. The .chn's Number of channels and Name of channel NNN (code / name
// of the channel) are made from the channels, so they always agree.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "scenes/isomme_data_set.h"

namespace occsim::app {

// Returns the files of the data set, paths relative to its folder: TEST.mme,
// Channel/TEST.chn, Channel/TEST.001, ...
std::vector<std::pair<std::string, std::string>> isomme_files(
    const scenes::isomme::DataSet& set);

// Writes the data set into `folder` (created if needed), each file atomically; throws
// io::OutputError.
void write_isomme(const scenes::isomme::DataSet& set, const std::filesystem::path& folder);

// Returns a sample or header number as the writer prints it (%.6E, NOVALUE for NaN).
std::string isomme_number(double value);

}  // namespace occsim::app
