// Packed words: every bit of every double back, and text made elsewhere (Python's zlib and
// base64) read as the same words.
#include "scenes/packed_words.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <limits>

using namespace occsim::scenes;

namespace {

std::uint64_t bits_of(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

TEST_CASE("packed words come back bit for bit") {
  std::vector<double> words = {-0.0,
                               std::numeric_limits<double>::denorm_min(),
                               std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::quiet_NaN(),
                               0.1,
                               -1.8586962388544848e-05};
  words.resize(5000, 0.0);  // a contact table: mostly zeros, which zlib packs to almost nothing
  words.push_back(1.0 / 3);
  const std::string text = packed_words(words);
  CHECK(text.size() < 200);
  const std::optional<std::vector<double>> back = unpacked_words(text, words.size());
  REQUIRE(back.has_value());
  REQUIRE(back->size() == words.size());
  for (std::size_t i = 0; i < words.size(); ++i) CHECK(bits_of((*back)[i]) == bits_of(words[i]));
  CHECK(unpacked_words(packed_words({}), 0).value().empty());
}

TEST_CASE("packed words are little-endian IEEE-754 bits, zlib-compressed, in base64") {
  // base64.b64encode(zlib.compress(struct.pack('<3d', 1.0, -2.5, 0.0), 6)) in Python.
  const std::optional<std::vector<double>> words =
      unpacked_words("eJxjYACBD/ZgioHlAAMUAAAcDwH0", 3);
  REQUIRE(words.has_value());
  CHECK(bits_of((*words)[0]) == 0x3ff0000000000000ull);
  CHECK(bits_of((*words)[1]) == 0xc004000000000000ull);
  CHECK(bits_of((*words)[2]) == 0);
}

TEST_CASE("text that is not the packed words asked for is refused") {
  const std::string three = packed_words({1.0, 2.0, 3.0});
  CHECK_FALSE(unpacked_words(three, 2).has_value());  // more bytes than asked for
  CHECK_FALSE(unpacked_words(three, 4).has_value());  // fewer
  CHECK_FALSE(unpacked_words("not base64!", 3).has_value());
  CHECK_FALSE(unpacked_words("AAAAAAAA8D8=", 1).has_value());  // base64, but not a zlib stream
  std::string damaged = three;
  damaged[damaged.size() / 2] = damaged[damaged.size() / 2] == 'A' ? 'B' : 'A';
  CHECK_FALSE(unpacked_words(damaged, 3).has_value());  // zlib's check sum
}
