// The number text of channels.csv and states.csv (app/float_text.h): std::to_chars's text, byte
// for byte, and the shortest text that reads back as the same float or double, in every layout
// std::to_chars chooses. The whole range of floats, and a billion doubles, are checked by
// benchmarks/float_text_check.cpp (minutes); these checks take a spread sample and every
// boundary between layouts.
#include <doctest/doctest.h>

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "app/float_text.h"

namespace occsim {
namespace {

std::string ours(float x) {
  char text[app::kFloat32TextRoom];
  return std::string(text, app::write_float32_text(x, text));
}

std::string ours(double x) {
  char text[app::kFloat64TextRoom];
  return std::string(text, app::write_float64_text(x, text));
}

template <class Float>
std::string standard(Float x) {
  char text[64];
  return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

// Returns the number of numbers among `xs` (and their negatives) whose text is not
// std::to_chars's or does not read back as the same number, reporting the first few.
template <class Float>
std::size_t astray(const std::vector<Float>& xs) {
  std::size_t count = 0;
  for (const Float magnitude : xs)
    for (const Float x : {magnitude, -magnitude}) {
      const std::string text = ours(x);
      Float back = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), back);
      if (text != standard(x) || error != std::errc() || end != text.data() + text.size() ||
          back != x) {
        if (count++ < 5) CHECK_MESSAGE(false, x << ": " << text << " against " << standard(x));
      }
    }
  return count;
}

float from_bits(std::uint32_t bits) {
  float x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

// Floats where std::to_chars's layout changes: powers of ten and their neighbours (fixed with
// trailing zeros against scientific at large magnitudes, 0.000ddd against d.ddde-XX at small
// ones), integers up to 2^24 and past it (where floats stop being consecutive integers), the
// range's ends, and one to nine significant digits.
std::vector<float> boundaries() {
  std::vector<float> x = {FLT_MIN,     FLT_MAX,     1.0f,         0.1f,        0.5f,
                          16777216.0f, 16777217.0f, 123456789.0f, 1.23456789f, 3.14159274f,
                          1e-5f,       1e-4f,       1.5e-4f,      1e-3f,       1.2345e-4f,
                          100000.0f,   1000000.0f,  1e7f,         1.5e7f,      12345678.0f};
  for (int p = -38; p <= 38; ++p) {
    const float ten = std::pow(10.0f, static_cast<float>(p));
    for (float v : {ten, 2.5f * ten, 9.99999f * ten})
      if (std::isfinite(v) && v >= FLT_MIN)
        x.insert(x.end(), {v, std::nextafter(v, 0.0f), std::nextafter(v, FLT_MAX)});
  }
  double digits = 1;
  for (int n = 1; n <= 9; ++n, digits = 10 * digits + (n % 10))
    for (int p = -12; p <= 12; ++p) x.push_back(static_cast<float>(digits * std::pow(10.0, p)));
  return x;
}

TEST_CASE("float32 text is std::to_chars's text at every layout boundary, with either sign") {
  for (const float x : boundaries()) {
    CAPTURE(x);
    CHECK(ours(x) == standard(x));
    CHECK(ours(-x) == standard(-x));
  }
}

TEST_CASE(
    "float32 text is std::to_chars's text and reads back as the same float, across the range") {
  // Every 4099th bit pattern (a prime stride: every exponent, both signs, significands spread
  // over their range; 1.05 million floats), normal magnitudes only, as channels.csv uses it.
  std::vector<float> x;
  for (std::uint64_t bits = 0; bits <= 0xffffffffu; bits += 4099) {
    const float v = from_bits(static_cast<std::uint32_t>(bits));
    if (std::abs(v) >= FLT_MIN && std::abs(v) <= FLT_MAX) x.push_back(v);
  }
  CHECK(x.size() > 1000000);
  CHECK(astray(x) == 0);
}

TEST_CASE("float64 text is std::to_chars's text at every layout boundary and across the range") {
  std::vector<double> x = {std::numeric_limits<double>::denorm_min(),
                           DBL_MIN,
                           DBL_MAX,
                           1.0,
                           0.1,
                           9007199254740992.0,
                           9007199254740993.0,
                           18446744073709551616.0,
                           1e21,
                           1e22,
                           9.999999999999999e21,
                           123456789012345678.0,
                           0.30000000000000004,
                           1e-5,
                           1e-4,
                           1.5e-4,
                           2.2250738585072009e-308};
  // Powers of ten and their neighbours, 1e-323 to 1e308.
  for (int p = -323; p <= 308; ++p) {
    const double ten = std::pow(10.0, p);
    for (const double v : {ten, 2.5 * ten, 9.99999 * ten})
      if (std::isfinite(v) && v > 0)
        x.insert(x.end(), {v, std::nextafter(v, 0.0), std::nextafter(v, DBL_MAX)});
  }
  // Whole numbers: below 2^53 every one is a double; above it, to 10^22 (written whole in fixed
  // notation), they are spaced apart, and the shortest digits are not the value's own.
  std::mt19937_64 random(20261225);
  for (int i = 0; i < 200000; ++i) {
    x.push_back(static_cast<double>(random() >> (11 + i % 40)));
    x.push_back(std::ldexp(static_cast<double>(random() >> 11), i % 22));
  }
  // Every bit pattern at a stride that visits every exponent (313,000 of them), and a million
  // at random: subnormals and every digit count.
  for (std::uint64_t bits = 1; bits < 0x7ff0000000000000ull; bits += 0x00001abcdef12345ull) {
    double v;
    std::memcpy(&v, &bits, sizeof v);
    x.push_back(v);
  }
  for (int i = 0; i < 1000000; ++i) {
    const std::uint64_t bits = random() & 0x7fffffffffffffffull;
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v) && v != 0) x.push_back(v);
  }
  CHECK(x.size() > 1700000);
  CHECK(astray(x) == 0);
}

TEST_CASE("float32 text writes within its room") {
  // The longest texts ("-1.23456789e-38") and the widest block copies (0.00ddd with nine
  // digits) stay within kFloat32TextRoom; the bytes after it are left as they were.
  for (const float x : {-1.23456789e-38f, -0.00123456789f, -123456.789f, -1.23456789e+38f}) {
    char text[app::kFloat32TextRoom + 8];
    std::memset(text, '#', sizeof text);
    const char* end = app::write_float32_text(x, text);
    CHECK(static_cast<std::size_t>(end - text) <= 15);
    for (std::size_t i = app::kFloat32TextRoom; i < sizeof text; ++i) CHECK(text[i] == '#');
  }
}

}  // namespace
}  // namespace occsim
