// The shortest decimal text that reads back as the same 32-bit float or double, laid out as
// std::to_chars (the C++17 overload without a format) lays it out: the shorter of fixed
// ("12.5", "0.0012", "300") and scientific ("1.2e-05", "3e+20", "1e-300"; a sign and at least
// two exponent digits) notation, fixed where both are as long; a minus sign for negatives; an
// integer in fixed notation with its own digits (33554448, not the shortest digits' 33554450: as
// long, and nearer).
//
// The digits are Dragonbox's (Jeon 2020, Debian's libdragonbox-dev: the shortest significand
// that rounds back to the number, the nearest to its value, ties to even, as the standard asks
// of std::to_chars); this file only lays them out, with a few branches per number where
// libstdc++'s to_chars takes several per digit. On frontal_belted's channels.csv numbers, one
// core: floats 0.66, doubles 0.70 times std::to_chars's time (29 against 44 ns, 30-39 against
// 43-58; benchmarks/float_text_check.cpp, alternating rounds). The text is byte for byte
// std::to_chars's for every float of a normal magnitude (FLT_MIN to FLT_MAX, either sign: all
// 4.26e9 of them) and for a billion random doubles (benchmarks/float_text_check.cpp, two to
// three minutes on 2 cores), and for a sample of each layout in tests/app/float_text_test.cpp.
// Zeros, infinities and NaNs are not for these functions (nor, for floats, subnormals).
#pragma once

#include <dragonbox/dragonbox.h>
#include <cstdint>
#include <cstring>

namespace occsim::app {

// Room write_float32_text may write into from `out`: its text is at most 15 chars
// ("-1.23456789e-38"), and it copies digits in fixed-width blocks, up to 22 chars from `out`.
inline constexpr std::size_t kFloat32TextRoom = 24;
// The same for a double: at most 24 chars ("-1.2345678901234567e-308"), written as they are.
inline constexpr std::size_t kFloat64TextRoom = 24;

namespace float_text_detail {

// Returns the number of decimal digits of v (1 for 0).
template <class UInt>
int digit_count(UInt v) {
  static constexpr std::uint64_t kPowers[] = {1ull,
                                              10ull,
                                              100ull,
                                              1000ull,
                                              10000ull,
                                              100000ull,
                                              1000000ull,
                                              10000000ull,
                                              100000000ull,
                                              1000000000ull,
                                              10000000000ull,
                                              100000000000ull,
                                              1000000000000ull,
                                              10000000000000ull,
                                              100000000000000ull,
                                              1000000000000000ull,
                                              10000000000000000ull,
                                              100000000000000000ull,
                                              1000000000000000000ull,
                                              10000000000000000000ull};
  const int bits = 64 - __builtin_clzll(static_cast<std::uint64_t>(v) | 1);
  const int below = (bits * 1233) >> 12;  // floor(bits log10 2): v has this or one more digit
  return below + (v >= kPowers[below] ? 1 : 0);
}

// Returns the eight decimal digits of v < 10^8 as ASCII, the first in the lowest byte (written
// to memory on a little-endian machine, they read in order): split into halves, quarters and
// digits by multiplications that divide each lane exactly over its range (SWAR).
inline std::uint64_t eight_digits(std::uint64_t v) {
  const std::uint64_t high = v / 10000, low = v % 10000;
  std::uint64_t x = high | (low << 32);                                        // two 4-digit lanes
  const std::uint64_t hundreds = ((x * 10486) >> 20) & 0x0000007F0000007Full;  // x / 100
  x = hundreds | ((x - 100 * hundreds) << 16);                                 // four 2-digit lanes
  const std::uint64_t tens = ((x * 103) >> 10) & 0x000F000F000F000Full;        // x / 10
  x = tens | ((x - 10 * tens) << 8);                                           // eight digits
  return x | 0x3030303030303030ull;
}

__extension__ typedef unsigned __int128 UInt128;  // a double's whole digits up to 10^22

// Writes the digits of the whole number w (of `count` digits) so that they end at `end`.
template <class UInt>
void write_whole(UInt w, char* end, int count) {
  for (int i = 0; i < count; ++i, w /= 10)
    *--end = static_cast<char>('0' + static_cast<int>(w % 10));
}

// The layout of either width (below). A float's at most 9 digits are copied in fixed blocks of
// 16 and 8 bytes (no call to a copy of variable length); a double's 17 as long as they are.
template <class Float>
char* write_shortest_text(Float x, char* out) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "eight_digits writes little-endian");
  constexpr bool kFloat = sizeof(Float) == 4;
  constexpr int kMostDigits = kFloat ? 9 : 17;
  const auto copy = [](char* to, const char* from, int count, int block) {
    if constexpr (kFloat)
      std::memcpy(to, from, static_cast<std::size_t>(block));
    else
      std::memcpy(to, from, static_cast<std::size_t>(count));
  };
  const auto decimal = jkj::dragonbox::to_decimal(x, jkj::dragonbox::policy::sign::return_sign,
                                                  jkj::dragonbox::policy::trailing_zero::remove);
  *out = '-';
  out += decimal.is_negative ? 1 : 0;
  const auto m = decimal.significand;  // x = m 10^e, m of n digits
  const int n = digit_count(m), e = decimal.exponent;
  // The digits m has at most, right-aligned, with room behind for 16-byte copies.
  char most[kMostDigits + 16] = {};
  if constexpr (kFloat) {
    most[0] = static_cast<char>('0' + m / 100000000);
    const std::uint64_t last = eight_digits(m % 100000000);
    std::memcpy(most + 1, &last, 8);
  } else {
    most[0] = static_cast<char>('0' + m / 10000000000000000ull);
    const std::uint64_t middle = eight_digits(m / 100000000 % 100000000);
    const std::uint64_t last = eight_digits(m % 100000000);
    std::memcpy(most + 1, &middle, 8);
    std::memcpy(most + 9, &last, 8);
  }
  const char* digits = most + kMostDigits - n;
  // The scientific form d[.ddd]e+XX, d.ddd 10^exponent, with three exponent digits from 100.
  const int exponent = e + n - 1;
  const int magnitude = exponent < 0 ? -exponent : exponent;
  const int exponent_digits = magnitude >= 100 ? 3 : 2;
  const int scientific = n + (n > 1 ? 1 : 0) + 2 + exponent_digits;
  if (e < 0 && -e < n) {
    // ddd.ddd, never longer than its scientific form.
    const int before_point = n + e;
    copy(out, digits, before_point, 16);
    out[before_point] = '.';
    copy(out + before_point + 1, digits + before_point, -e, 8);
    return out + n + 1;
  }
  if (e >= 0 && n + e <= scientific) {
    // An integer of n + e digits (e <= 4 + (n > 1) where fixed is no longer: below 10^22). Where
    // the shortest digits end in zeros standing for digits of the value (a float above 2^24, a
    // double above 2^53: 33554448 is shortest as 3355445 10^1), the standard's tie-break (of
    // texts as short, the one nearest the value) asks for the value's own digits: written whole.
    const Float whole = decimal.is_negative ? -x : x;
    if (whole < static_cast<Float>(18446744073709551616.0))  // 2^64
      write_whole(static_cast<std::uint64_t>(whole), out + n + e, n + e);
    else
      write_whole(static_cast<UInt128>(whole), out + n + e, n + e);
    return out + n + e;
  }
  if (e < 0 && 2 - e <= scientific) {
    // 0.00ddd: at most 3 zeros between the point and the digits (-e - n <= 2 + (n > 1)).
    std::memcpy(out, "0.000000", 8);
    copy(out + 2 - e - n, digits, n, 16);
    return out + 2 - e;
  }
  out[0] = digits[0];
  out[1] = '.';
  copy(out + 2, digits + 1, n - 1, 8);
  char* p = out + (n > 1 ? n + 1 : 1);
  *p++ = 'e';
  *p++ = exponent < 0 ? '-' : '+';
  if (exponent_digits == 3) *p++ = static_cast<char>('0' + magnitude / 100);
  p[0] = static_cast<char>('0' + magnitude / 10 % 10);
  p[1] = static_cast<char>('0' + magnitude % 10);
  return p + 2;
}

}  // namespace float_text_detail

// Writes the shortest round-trip text of x (|x| from FLT_MIN to FLT_MAX) at `out` (room for
// kFloat32TextRoom chars); returns the end of the text.
inline char* write_float32_text(float x, char* out) {
  return float_text_detail::write_shortest_text(x, out);
}

// Writes the shortest round-trip text of x (finite, not zero: subnormals included) at `out`
// (room for kFloat64TextRoom chars); returns the end of the text.
inline char* write_float64_text(double x, char* out) {
  return float_text_detail::write_shortest_text(x, out);
}

}  // namespace occsim::app
