#include "scenes/packed_words.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <new>

#include "scenes/base64.h"

namespace occsim::scenes {

std::string packed_words(const std::vector<double>& words) {
  std::string bytes(words.size() * 8, '\0');
  for (std::size_t i = 0; i < words.size(); ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &words[i], sizeof bits);
    for (std::size_t k = 0; k < 8; ++k)
      bytes[8 * i + k] = static_cast<char>(bits >> (8 * k) & 0xff);
  }
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::string packed(size, '\0');
  // Level 6, zlib's default. compress2 fails only for want of memory or room, and compressBound
  // gives the room.
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size,
                reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uLong>(bytes.size()),
                6) != Z_OK)
    throw std::bad_alloc();
  packed.resize(size);
  return base64_text(packed);
}

std::optional<std::vector<double>> unpacked_words(std::string_view text, std::size_t count) {
  const std::optional<std::string> packed = base64_bytes(text);
  if (!packed || count > (std::size_t{1} << 28)) return std::nullopt;
  std::string bytes(count * 8, '\0');
  uLongf size = static_cast<uLongf>(bytes.size());
  // Z_BUF_ERROR: more bytes than `count` words; a shorter stream leaves size below.
  if (uncompress(reinterpret_cast<Bytef*>(bytes.data()), &size,
                 reinterpret_cast<const Bytef*>(packed->data()),
                 static_cast<uLong>(packed->size())) != Z_OK ||
      size != bytes.size())
    return std::nullopt;
  std::vector<double> words(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < 8; ++k)
      bits |= std::uint64_t{static_cast<unsigned char>(bytes[8 * i + k])} << (8 * k);
    std::memcpy(&words[i], &bits, sizeof bits);
  }
  return words;
}

}  // namespace occsim::scenes
