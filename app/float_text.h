// The shortest decimal text that reads back as the same 32-bit float, laid out as std::to_chars
// (the C++17 overload without a format) lays it out: the shorter of fixed ("12.5", "0.0012",
// "300") and scientific ("1.2e-05", "3e+20"; a sign and at least two exponent digits) notation,
// fixed where both are as long; a minus sign for negatives; an integer in fixed notation with
// its own digits (33554448, not the shortest digits' 33554450: as long, and nearer).
//
// The digits are Dragonbox's (Jeon 2020, Debian's libdragonbox-dev: the shortest significand
// that rounds back to the float, the nearest to its value, ties to even, as the standard asks
// of std::to_chars); this file only lays them out, with a few branches per number where
// libstdc++'s to_chars takes several per digit. On frontal_belted's channels.csv numbers, one
// core: 26-32 against 40-50 ns a number, 0.65 times the time (benchmarks/float_text_check.cpp).
// The text is byte for byte std::to_chars's for every float of a normal magnitude (FLT_MIN to
// FLT_MAX, either sign), checked for all 4.26e9 of them (benchmarks/float_text_check.cpp, two
// minutes on 2 cores) and for a sample of each layout in tests/app/float_text_test.cpp; zeros,
// subnormals, infinities and NaNs are not for this function.
#pragma once

#include <dragonbox/dragonbox.h>
#include <cstdint>
#include <cstring>

namespace occsim::app {

// Room write_float32_text may write into from `out`: its text is at most 15 chars
// ("-1.23456789e-38"), and it copies digits in fixed-width blocks, up to 22 chars from `out`.
inline constexpr std::size_t kFloat32TextRoom = 24;

namespace float_text_detail {

// Returns the number of decimal digits of v (1 for 0).
inline int digit_count(std::uint32_t v) {
  static constexpr std::uint32_t kPowers[] = {1,      10,      100,      1000,      10000,
                                              100000, 1000000, 10000000, 100000000, 1000000000};
  const int bits = 32 - __builtin_clz(v | 1);
  const int below = (bits * 1233) >> 12;  // floor(bits log10 2): v has this or one more digit
  return below + (v >= kPowers[below] ? 1 : 0);
}

// Returns the eight decimal digits of v < 10^8 as ASCII, the first in the lowest byte (written
// to memory on a little-endian machine, they read in order): split into halves, quarters and
// digits by multiplications that divide each lane exactly over its range (SWAR).
inline std::uint64_t eight_digits(std::uint32_t v) {
  const std::uint64_t high = v / 10000, low = v % 10000;
  std::uint64_t x = high | (low << 32);                                        // two 4-digit lanes
  const std::uint64_t hundreds = ((x * 10486) >> 20) & 0x0000007F0000007Full;  // x / 100
  x = hundreds | ((x - 100 * hundreds) << 16);                                 // four 2-digit lanes
  const std::uint64_t tens = ((x * 103) >> 10) & 0x000F000F000F000Full;        // x / 10
  x = tens | ((x - 10 * tens) << 8);                                           // eight digits
  return x | 0x3030303030303030ull;
}

}  // namespace float_text_detail

// Writes the shortest round-trip text of x (|x| from FLT_MIN to FLT_MAX) at `out` (room for
// kFloat32TextRoom chars); returns the end of the text.
inline char* write_float32_text(float x, char* out) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "eight_digits writes little-endian");
  namespace fd = float_text_detail;
  const auto decimal = jkj::dragonbox::to_decimal(x, jkj::dragonbox::policy::sign::return_sign,
                                                  jkj::dragonbox::policy::trailing_zero::remove);
  *out = '-';
  out += decimal.is_negative ? 1 : 0;
  const std::uint32_t m = decimal.significand;  // x = m 10^e, m of n digits (at most 9)
  const int n = fd::digit_count(m), e = decimal.exponent;
  // The nine digits m has at most, right-aligned, with room behind for 16-byte copies.
  char nine[25] = {};
  nine[0] = static_cast<char>('0' + m / 100000000);
  const std::uint64_t last_eight = fd::eight_digits(m % 100000000);
  std::memcpy(nine + 1, &last_eight, 8);
  const char* digits = nine + 9 - n;
  // The scientific form d[.ddd]e+XX, d.ddd 10^exponent: two exponent digits for every float
  // (|exponent| <= 38 at normal magnitudes).
  const int exponent = e + n - 1;
  const int scientific = n + (n > 1 ? 1 : 0) + 4;
  if (e < 0 && -e < n) {
    // ddd.ddd, never longer than its scientific form.
    const int before_point = n + e;
    std::memcpy(out, digits, 16);
    out[before_point] = '.';
    std::memcpy(out + before_point + 1, digits + before_point, 8);
    return out + n + 1;
  }
  if (e >= 0 && n + e <= scientific) {
    // An integer of n + e digits (e <= 4 + (n > 1) where fixed is no longer). Where the shortest
    // digits end in zeros standing for digits of the value (above 2^24, where floats are further
    // apart than 1: 33554448 is shortest as 3355445 10^1), the standard's tie-break (of texts as
    // short, the one nearest the value) asks for the value's own digits, as long: written whole.
    std::uint64_t whole = static_cast<std::uint64_t>(decimal.is_negative ? -x : x);
    char* const end = out + n + e;
    for (char* p = end; p != out; whole /= 10) *--p = static_cast<char>('0' + whole % 10);
    return end;
  }
  if (e < 0 && 2 - e <= scientific) {
    // 0.00ddd: at most 3 zeros between the point and the digits (-e - n <= 2 + (n > 1)).
    std::memcpy(out, "0.000000", 8);
    std::memcpy(out + 2 - e - n, digits, 16);
    return out + 2 - e;
  }
  out[0] = digits[0];
  out[1] = '.';
  std::memcpy(out + 2, digits + 1, 8);
  char* p = out + (n > 1 ? n + 1 : 1);
  *p++ = 'e';
  *p++ = exponent < 0 ? '-' : '+';
  const int magnitude = exponent < 0 ? -exponent : exponent;
  p[0] = static_cast<char>('0' + magnitude / 10);
  p[1] = static_cast<char>('0' + magnitude % 10);
  return p + 2;
}

}  // namespace occsim::app
