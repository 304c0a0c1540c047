#include "app/channels_csv.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>

#include "app/float_text.h"
#include "scenes/input_error.h"

namespace occsim::app {
namespace {

constexpr std::size_t kPieceBytes = 256 * 1024;
static_assert(kFloat32TextRoom <= kCsvNumberChars && kFloat64TextRoom <= kCsvNumberChars,
              "a number's room holds its text");

}  // namespace

CsvPrecision csv_precision(const std::string& name) {
  return name == "float64" ? CsvPrecision::float64 : CsvPrecision::float32;
}

ChannelsCsvPieces::ChannelsCsvPieces(const Channels& channels, CsvPrecision precision)
    : channels_(channels),
      precision_(precision),
      rows_per_piece_(std::max<std::size_t>(
          1, kPieceBytes / (kCsvNumberChars * std::max<std::size_t>(1, columns())))) {
  header_ = channels_csv_header(channels);
  buffer_.resize(rows_per_piece_ * columns() * kCsvNumberChars);
}

std::string channels_csv_header(const Channels& channels) {
  std::string header;
  for (std::size_t c = 0; c < channels.names.size(); ++c)
    header += (c ? "," : "") + channels.names[c];
  return header + '\n';
}

char* format_csv_numbers(const double* v, std::size_t n, CsvPrecision precision, char* out) {
  const bool float32 = precision == CsvPrecision::float32;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = v[i];
    // Within a float's normal range (false for 0, NaN and infinities): as a float.
    if (const double m = std::abs(x); float32 && m >= FLT_MIN && m <= FLT_MAX)
      out = write_float32_text(static_cast<float>(x), out);
    else if (x == 0)
      *out++ = '0';
    else if (m <= DBL_MAX)
      out = write_float64_text(x, out);
    else
      out = std::to_chars(out, out + kCsvNumberChars, x).ptr;  // inf, -inf, nan
    if (i + 1 < n) *out++ = ',';
  }
  return out;
}

char* format_csv_row(const double* row, std::size_t n, CsvPrecision precision, char* out) {
  if (n == 0) return out;
  out = format_csv_numbers(row, 1, CsvPrecision::float64, out);
  if (n == 1) return out;
  *out++ = ',';
  return format_csv_numbers(row + 1, n - 1, precision, out);
}

std::string_view ChannelsCsvPieces::next() {
  if (!header_given_) {
    header_given_ = true;
    return header_;
  }
  const std::size_t end_row = std::min(channels_.rows(), next_row_ + rows_per_piece_);
  char* const start = buffer_.data();
  char* p = start;
  for (std::size_t r = next_row_; r < end_row; ++r) {
    p = format_csv_row(&channels_.values[r * columns()], columns(), precision_, p);
    *p++ = '\n';
  }
  next_row_ = end_row;
  return {start, static_cast<std::size_t>(p - start)};
}

std::string channels_csv(const Channels& channels, CsvPrecision precision) {
  std::string text;
  ChannelsCsvPieces pieces(channels, precision);
  for (std::string_view piece = pieces.next(); !piece.empty(); piece = pieces.next()) text += piece;
  return text;
}

Channels read_channels_csv(const std::string& text, const std::string& source) {
  Channels c;
  std::size_t start = 0;
  int line = 0;
  const auto fail = [&](const std::string& key, const std::string& problem) {
    throw scenes::InputError({{source, line, key, problem}});
  };
  bool header = true;
  while (start < text.size()) {
    ++line;
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view row(text.data() + start, end - start);
    start = end + 1;
    // Tolerated in tables from elsewhere: CR LF ends, blank lines and # comment lines. Every
    // trailing CR goes, so that a name never ends in one (written back, it would not read so).
    while (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    if (row.empty() || row.front() == '#') continue;
    std::size_t column = 0, from = 0;
    for (;;) {
      const std::size_t comma = std::min(row.find(',', from), row.size());
      const std::string_view cell = row.substr(from, comma - from);
      if (header) {
        if (cell.empty()) fail("header", "an empty channel name (allowed: name,name,...)");
        c.names.emplace_back(cell);
      } else {
        if (column >= c.names.size())
          fail("row", "more values than the " + std::to_string(c.names.size()) +
                          " channels (allowed: one per channel)");
        double v = 0;
        const auto [ptr, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        if (error != std::errc() || ptr != cell.data() + cell.size() || cell.empty())
          fail(c.names[column], "\"" + std::string(cell.substr(0, 30)) +
                                    "\" is not a number (allowed: numbers as occsim run writes)");
        c.values.push_back(v);
      }
      ++column;
      if (comma >= row.size()) break;
      from = comma + 1;
    }
    if (!header && column != c.names.size())
      fail("row", std::to_string(column) + " values for " + std::to_string(c.names.size()) +
                      " channels (allowed: one per channel)");
    header = false;
  }
  if (c.names.empty()) fail("header", "missing (allowed: a channels.csv of occsim run)");
  return c;
}

}  // namespace occsim::app
