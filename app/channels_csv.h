// channels.csv: one row per sample, one column per channel, header of channel names with units;
// numbers in shortest round-trip form (std::to_chars), never "-0".
#pragma once

#include <string>
#include <string_view>

#include "channels/channels.h"

namespace occsim::app {

// The text a piece at a time (the header, then about 256 kB of rows each), for writing a run's
// 15 MB without holding them in memory.
class ChannelsCsvPieces {
 public:
  // Keeps a reference to `channels`, which must outlive it.
  explicit ChannelsCsvPieces(const Channels& channels);
  // Returns the next piece, empty after the last; valid until the next call.
  std::string_view next();

 private:
  std::size_t columns() const { return channels_.names.size(); }

  const Channels& channels_;
  std::size_t rows_per_piece_;
  std::size_t next_row_ = 0;
  bool header_given_ = false;
  std::string header_;
  std::string buffer_;  // room for rows_per_piece_ rows of the longest numbers
};

// Room one number of channels.csv takes at most, with its separator: sign, 17 digits, point,
// "e-308", and a comma or the row's end.
inline constexpr std::size_t kCsvNumberChars = 25;

// Writes the numbers v[0, n) as channels.csv has them, a comma after each but the last; returns
// the end of what it wrote (room for n * kCsvNumberChars chars must be at `out`).
char* format_csv_numbers(const double* v, std::size_t n, char* out);

// Returns the header line: the channels' names, comma-separated, and the line's end.
std::string channels_csv_header(const Channels& channels);

// Returns the whole text.
std::string channels_csv(const Channels& channels);

// Returns the channels of a channels.csv text (as occsim run writes it: a header of names, then
// rows of numbers, all of one width; CR LF ends, blank lines and # comment lines are skipped, as
// tables from elsewhere have them); `source` names it in errors. Throws scenes::InputError
// "SOURCE:LINE: column: problem" for anything else.
Channels read_channels_csv(const std::string& text, const std::string& source);

}  // namespace occsim::app
