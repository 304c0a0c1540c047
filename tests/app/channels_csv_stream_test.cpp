// channels.csv formatted while a run goes on (app/channels_csv_stream.h) is the text
// ChannelsCsvPieces makes of the final channels, byte for byte: the rows as they were sampled,
// the columns post-processing added after them, and a table that is not the rows taken.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "app/channels_csv.h"
#include "app/channels_csv_stream.h"

namespace occsim {
namespace {

// Returns a table of `rows` rows: time and numbers of every form to_chars writes (negative
// zero, the smallest and largest doubles, long fractions).
Channels sampled_table(std::size_t rows) {
  Channels c;
  c.names = {"time_s", "a_m", "b_N", "c_deg"};
  for (std::size_t r = 0; r < rows; ++r) {
    const double t = 1e-4 * static_cast<double>(r);
    c.values.insert(c.values.end(), {t, std::sin(1e3 * t) / 3, r % 7 == 0 ? -0.0 : -1e5 * t,
                                     r % 2 ? std::numeric_limits<double>::denorm_min()
                                           : std::numeric_limits<double>::max()});
  }
  return c;
}

// Both precisions of output.channels_csv_precision.
constexpr app::CsvPrecision kPrecisions[] = {app::CsvPrecision::float32,
                                             app::CsvPrecision::float64};

// Returns everything a stream that took `c`'s rows writes for `written` with `precision`.
std::string streamed_text(const Channels& c, const Channels& written, app::CsvPrecision precision) {
  app::ChannelsCsvStream stream(precision);
  for (std::size_t r = 0; r < c.rows(); ++r)
    stream.sampled(&c.values[r * c.names.size()], c.names.size());
  stream.finish();
  std::string text;
  for (std::string_view piece = stream.next(written); !piece.empty(); piece = stream.next(written))
    text += piece;
  return text;
}

TEST_CASE("rows formatted as they are sampled give the channels' text") {
  // 100 rows: three whole batches of 32 and a part one.
  const Channels c = sampled_table(100);
  for (const app::CsvPrecision p : kPrecisions)
    CHECK(streamed_text(c, c, p) == app::channels_csv(c, p));
}

TEST_CASE("rows still unformatted when the run ends are formatted from both ends, in order") {
  // 20000 rows, 625 batches, taken faster than one thread formats them: finish() formats the
  // last batches while the thread goes on with the first; the text is the rows in order. Run
  // ten times, so that the two meet at many places.
  const Channels c = sampled_table(20000);
  for (const app::CsvPrecision p : kPrecisions) {
    const std::string whole = app::channels_csv(c, p);
    for (int run = 0; run < 10; ++run) CHECK(streamed_text(c, c, p) == whole);
  }
}

TEST_CASE("columns added after the run follow the rows formatted during it") {
  const Channels c = sampled_table(70);
  Channels post = c;
  std::vector<double> filtered, criterion;
  for (std::size_t r = 0; r < c.rows(); ++r) {
    filtered.push_back(0.5 * c.at(r, 1));
    criterion.push_back(r == 3 ? -0.0 : 1.0 / static_cast<double>(r + 1));
  }
  post.add_columns({{"a_cfc60_m", filtered}, {"d_g", criterion}});
  for (const app::CsvPrecision p : kPrecisions)
    CHECK(streamed_text(c, post, p) == app::channels_csv(post, p));
}

TEST_CASE("a table that is not the rows taken is written whole, as it is") {
  const Channels c = sampled_table(40);
  Channels other = c;
  other.values[5 * other.names.size() + 2] = 42;  // a value changed since
  const Channels shorter = sampled_table(39);
  for (const app::CsvPrecision p : kPrecisions) {
    CHECK(streamed_text(c, other, p) == app::channels_csv(other, p));
    CHECK(streamed_text(c, shorter, p) == app::channels_csv(shorter, p));
    // Nothing taken at all: a run that ended before its first sample.
    app::ChannelsCsvStream unused(p);
    unused.finish();
    std::string text;
    for (std::string_view piece = unused.next(c); !piece.empty(); piece = unused.next(c))
      text += piece;
    CHECK(text == app::channels_csv(c, p));
  }
}

}  // namespace
}  // namespace occsim
