// A 64-bit FNV-1a hash (Fowler, Noll, Vo) of texts: the fingerprint that tells whether inputs
// changed (the settle cache's keys, the plots' source). Not for security.
#pragma once

#include <cstdint>
#include <string_view>
#include <type_traits>

namespace occsim::io {

class ContentHash {
 public:
  // Feeds the bytes of `text`.
  ContentHash& add(std::string_view text) {
    for (unsigned char c : text) h_ = (h_ ^ c) * kPrime;
    return *this;
  }
  // Feeds `text` then a zero byte, so that ("ab", "c") and ("a", "bc") differ.
  ContentHash& add_field(std::string_view text) {
    add(text);
    h_ *= kPrime;
    return *this;
  }
  // Feeds a value's bit pattern as a field (a number's exact bits, not its text).
  template <class T>
  ContentHash& add_bits(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "a value whose bytes are all of it");
    return add_field(std::string_view(reinterpret_cast<const char*>(&value), sizeof value));
  }
  // Returns the hash of everything fed so far.
  std::uint64_t value() const { return h_; }

 private:
  static constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace occsim::io
