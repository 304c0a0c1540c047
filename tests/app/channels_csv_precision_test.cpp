// channels.csv's precisions (app/channels_csv.h, output.channels_csv_precision): float32 writes
// each channel after time_s as the shortest text that reads back as the same 32-bit float, float64
// as the same double, and neither turns a value into 0 or infinity.
#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "app/channels_csv.h"

namespace occsim {
namespace {

// Returns a table of time and one channel of `values`, at 0.1 ms steps from `t0_s`.
Channels table(double t0_s, const std::vector<double>& values) {
  Channels c;
  c.names = {"time_s", "x_m"};
  for (std::size_t r = 0; r < values.size(); ++r)
    c.values.insert(c.values.end(), {t0_s + 1e-4 * static_cast<double>(r), values[r]});
  return c;
}

TEST_CASE("float32 channels read back as the same 32-bit floats, float64 as the same doubles") {
  std::vector<double> v;
  for (int i = 0; i < 2000; ++i) v.push_back(std::sin(0.37 * i) * std::pow(10.0, i % 13 - 6));
  const Channels c = table(0, v);
  const Channels f32 =
      app::read_channels_csv(app::channels_csv(c, app::CsvPrecision::float32), "f32.csv");
  const Channels f64 =
      app::read_channels_csv(app::channels_csv(c, app::CsvPrecision::float64), "f64.csv");
  CHECK(f64.values == c.values);
  for (std::size_t r = 0; r < c.rows(); ++r) {
    CHECK(static_cast<float>(f32.at(r, 1)) == static_cast<float>(c.at(r, 1)));
    // Within one float spacing, 2^-23 of the value: the float is within half a spacing of it
    // (24-bit significand), and the shortest digits that read back as that float within half a
    // spacing of the float.
    CHECK(std::abs(f32.at(r, 1) - c.at(r, 1)) <= std::ldexp(std::abs(c.at(r, 1)), -23));
  }
  // Shorter: at most 9 significant digits against up to 17 (with sign, point and exponent, about
  // 14 characters against 22; the time column, the same in both, is short).
  Channels wide = c;
  for (int k = 0; k < 7; ++k) wide.add_columns({{"x" + std::to_string(k) + "_m", v}});
  CHECK(app::channels_csv(wide, app::CsvPrecision::float32).size() <
        0.7 * static_cast<double>(app::channels_csv(wide, app::CsvPrecision::float64).size()));
}

TEST_CASE("time stays exact in float32 channels, past where a float's steps outgrow the samples") {
  // At 3000 s a float's spacing is 2.4e-4 s, more than the 0.1 ms between samples: time_s is
  // written as a double whatever the precision, so consecutive samples stay distinct and exact.
  const Channels c = table(3000, {1, 2, 3, 4});
  const Channels back =
      app::read_channels_csv(app::channels_csv(c, app::CsvPrecision::float32), "t.csv");
  for (std::size_t r = 0; r < c.rows(); ++r) CHECK(back.at(r, 0) == c.at(r, 0));
  CHECK(back.at(1, 0) > back.at(0, 0));
}

TEST_CASE("float32 channels turn no value into zero or infinity") {
  const double tiny = 1e-300, huge = 1e300, denormal = std::numeric_limits<double>::denorm_min();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> v = {0.0,      -0.0,    tiny,    -tiny,         huge,          -huge,
                                 denormal, FLT_MIN, FLT_MAX, 0.5 * FLT_MIN, 2.0 * FLT_MAX, nan};
  const std::string text = app::channels_csv(table(0, v), app::CsvPrecision::float32);
  const Channels back = app::read_channels_csv(text, "edges.csv");
  // Outside a float's normal range the value is written as a double: read back exactly.
  CHECK(back.at(2, 1) == tiny);
  CHECK(back.at(3, 1) == -tiny);
  CHECK(back.at(4, 1) == huge);
  CHECK(back.at(5, 1) == -huge);
  CHECK(back.at(6, 1) == denormal);
  CHECK(back.at(9, 1) == 0.5 * FLT_MIN);
  CHECK(back.at(10, 1) == 2.0 * FLT_MAX);
  // The range's ends are floats themselves: written and read back as those floats.
  CHECK(static_cast<float>(back.at(7, 1)) == FLT_MIN);
  CHECK(static_cast<float>(back.at(8, 1)) == FLT_MAX);
  CHECK(std::isnan(back.at(11, 1)));
  // Zero of either sign is "0", never "-0".
  CHECK(text.find("\n0,0\n") != std::string::npos);
  CHECK(text.find("-0\n") == std::string::npos);
}

}  // namespace
}  // namespace occsim
