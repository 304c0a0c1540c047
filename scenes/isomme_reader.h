// Reads ISO-MME data sets written by others (scenes/isomme_data_set.h), tolerating what is met
// in the wild: a UTF-8 byte-order mark, CR LF or LF, tabs and spaces around names and values,
// blank lines, cp1252 or Latin-1 bytes (kept as they are), a lower-case channel/ folder and
// .chn, a missing Reference channel (implicit times) and an explicit time channel. A line is
// split at its first colon only. Anything else wrong is an InputError "FILE:LINE: key: problem".
#pragma once

#include <string>
#include <vector>

#include "scenes/isomme_data_set.h"

namespace occsim::scenes::isomme {

// Returns the "name :value" fields of a .mme or .chn text; `file` names it in errors.
std::vector<Field> parse_fields(const std::string& text, const std::string& file);

// Returns a channel file's header (up to the first line without a colon) and samples.
Channel parse_channel(const std::string& text, const std::string& file);

// Returns the data set at `path`: its folder or its .mme file.
DataSet read_data_set(const std::string& path);

// Returns channel `index`'s sample times in seconds: t0 + i dt (Reference channel implicit or
// missing), or the samples of the channel the explicit reference names.
std::vector<double> channel_times_s(const DataSet& set, std::size_t index);
// Returns a channel's sample times in seconds as above, the explicit reference looked up among
// `time_channels`; `file` names the channel in errors.
std::vector<double> channel_times_s(const Channel& c, const std::string& file,
                                    const std::vector<Channel>& time_channels);

}  // namespace occsim::scenes::isomme
