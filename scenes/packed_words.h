// A force element's state words (engine::ElementState) as text, exactly and in little room: their
// IEEE-754 binary64 bits, little-endian whatever the machine's order, compressed by zlib (RFC
// 1950) and written in base64 (RFC 4648). frontal_belted's 6,400 contact words, half of them
// zero, take 1.2 kB so, against 51 kB as a TOML array of shortest round-trip numbers, which
// toml++ took 5 ms to parse (most of a run's time before its first step from the settle cache).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace occsim::scenes {

// Returns the words as packed text.
std::string packed_words(const std::vector<double>& words);

// Returns the `count` words of packed_words' text, bit for bit, or nothing if the text is not
// base64 of a zlib stream of exactly `count` words.
std::optional<std::vector<double>> unpacked_words(std::string_view text, std::size_t count);

}  // namespace occsim::scenes
