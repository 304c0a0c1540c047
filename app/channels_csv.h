// channels.csv: one row per sample, one column per channel, header of channel names with units;
// numbers in shortest round-trip form as std::to_chars writes them (written by app/float_text.h,
// the same text in two thirds of the time), never "-0": time_s (the first column) as the
// shortest text that reads back as the same double, every other channel as the same 32-bit
// float (float32: 6-9 significant digits, within a part in 8.4e6 of the value; frontal_belted's
// text 11 MB against 20, its run 0.84-0.89 times as long) or the same double (float64: up to 17
// digits, exact). float32 keeps
// every value in a float's normal range (1.2e-38 to 3.4e38 in magnitude); zeros, values outside
// it and non-numbers are written as doubles, so none turns into 0 or infinity.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "channels/channels.h"

namespace occsim::app {

// How channels.csv writes the channels after time_s (output.channels_csv_precision).
enum class CsvPrecision {
  float32,  // the shortest text that reads back as the same 32-bit float
  float64,  // the shortest text that reads back as the same double
};

// Returns the precision output.channels_csv_precision names ("float32" or "float64", as the scene
// file's check allows).
CsvPrecision csv_precision(const std::string& name);

// The text a piece at a time (the header, then about 256 kB of rows each), for writing a run's
// 11 MB (20 MB at float64) without holding them in memory.
class ChannelsCsvPieces {
 public:
  // Keeps a reference to `channels`, which must outlive it.
  ChannelsCsvPieces(const Channels& channels, CsvPrecision precision);
  // Returns the next piece, empty after the last; valid until the next call.
  std::string_view next();

 private:
  std::size_t columns() const { return channels_.names.size(); }

  const Channels& channels_;
  CsvPrecision precision_;
  std::size_t rows_per_piece_;
  std::size_t next_row_ = 0;
  bool header_given_ = false;
  std::string header_;
  std::string buffer_;  // room for rows_per_piece_ rows of the longest numbers
};

// Room one number of channels.csv takes at most, with its separator: sign, 17 digits, point,
// "e-308", and a comma or the row's end.
inline constexpr std::size_t kCsvNumberChars = 25;

// Writes the numbers v[0, n) with `precision`, a comma after each but the last; returns the end
// of what it wrote (room for n * kCsvNumberChars chars must be at `out`).
char* format_csv_numbers(const double* v, std::size_t n, CsvPrecision precision, char* out);

// Writes the first n columns of a row as channels.csv has them (the first, time_s, as float64,
// the others with `precision`), a comma after each but the last; returns the end, as above.
char* format_csv_row(const double* row, std::size_t n, CsvPrecision precision, char* out);

// Returns the header line: the channels' names, comma-separated, and the line's end.
std::string channels_csv_header(const Channels& channels);

// Returns the whole text.
std::string channels_csv(const Channels& channels, CsvPrecision precision);

// Returns the channels of a channels.csv text (as occsim run writes it: a header of names, then
// rows of numbers, all of one width; CR LF ends, blank lines and # comment lines are skipped, as
// tables from elsewhere have them); `source` names it in errors. Throws scenes::InputError
// "SOURCE:LINE: column: problem" for anything else.
Channels read_channels_csv(const std::string& text, const std::string& source);

}  // namespace occsim::app
