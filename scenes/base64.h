// Base64 (RFC 4648, section 4: the standard alphabet, '=' padding, no line breaks): bytes as
// text that a TOML string carries unchanged (scenes/packed_words.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace occsim::scenes {

// Returns the bytes as base64 text (4 characters for every 3 bytes begun).
std::string base64_text(std::string_view bytes);

// Returns the bytes the base64 text stands for, or nothing if it is not base64: a length that is
// not a multiple of 4, a character outside the alphabet, or padding anywhere but at the end.
std::optional<std::string> base64_bytes(std::string_view text);

}  // namespace occsim::scenes
