// The float32 text of channels.csv (app/float_text.h): std::to_chars's text, byte for byte, and
// the shortest text that reads back as the same float, in every layout std::to_chars chooses.
// The whole range of floats is checked by benchmarks/float_text_check.cpp (minutes); these
// checks take a spread sample of it and every boundary between layouts.
#include <doctest/doctest.h>

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "app/float_text.h"

namespace occsim {
namespace {

std::string ours(float x) {
  char text[app::kFloat32TextRoom];
  return std::string(text, app::write_float32_text(x, text));
}

std::string standard(float x) {
  char text[64];
  return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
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
  std::size_t checked = 0, differing = 0, not_read_back = 0;
  for (std::uint64_t bits = 0; bits <= 0xffffffffu; bits += 4099) {
    const float x = from_bits(static_cast<std::uint32_t>(bits));
    if (!(std::abs(x) >= FLT_MIN && std::abs(x) <= FLT_MAX)) continue;
    ++checked;
    const std::string text = ours(x);
    if (text != standard(x)) ++differing;
    float back = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), back);
    if (error != std::errc() || end != text.data() + text.size() || back != x) ++not_read_back;
  }
  CHECK(checked > 1000000);
  CHECK(differing == 0);
  CHECK(not_read_back == 0);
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
