// app/float_text.h against std::to_chars: (1) the time a number takes each way, as a float and
// as a double, over the numbers of a channels.csv if one is given (the mix of magnitudes and
// digits a run has: a float64 one for the doubles' figure), else over a spread of all floats;
// (2) the text of every float of a normal magnitude (FLT_MIN to FLT_MAX, both signs: 4.26e9)
// and of a billion doubles at random (half of them any finite nonzero bit pattern, half with a
// magnitude where fixed notation is written; both signs), compared byte for byte on every core
// (two to three minutes on 2 cores).
// Prints the figures; exits 1 if any text differs.
//   build/benchmarks/float_text_check [CHANNELS_CSV] [--no-exhaustive]
#include <algorithm>
#include <atomic>
#include <cfloat>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/float_text.h"

namespace {

bool normal(float x) { return std::abs(x) >= FLT_MIN && std::abs(x) <= FLT_MAX; }

char* ours(float x, char* p) { return occsim::app::write_float32_text(x, p); }
char* ours(double x, char* p) { return occsim::app::write_float64_text(x, p); }

// Returns true if x's text (its bit pattern `bits`) differs from std::to_chars's, printing it
// if it is among the first few of `count_so_far`.
template <class Float>
bool differs(Float x, std::uint64_t bits, std::uint64_t count_so_far) {
  char a[64], b[std::max(occsim::app::kFloat32TextRoom, occsim::app::kFloat64TextRoom)];
  const char* end_a = std::to_chars(a, a + sizeof a, x).ptr;
  const char* end_b = ours(x, b);
  if (end_a - a == end_b - b && std::memcmp(a, b, static_cast<std::size_t>(end_a - a)) == 0)
    return false;
  if (count_so_far < 5)
    std::printf("differs at bits %0*llx: to_chars %.*s, float_text %.*s\n",
                static_cast<int>(2 * sizeof(Float)), static_cast<unsigned long long>(bits),
                static_cast<int>(end_a - a), a, static_cast<int>(end_b - b), b);
  return true;
}

// Returns the number of floats with bit patterns in [first, last) whose texts differ.
std::uint64_t differing(std::uint64_t first, std::uint64_t last) {
  std::uint64_t count = 0;
  for (std::uint64_t bits = first; bits < last; ++bits) {
    const std::uint32_t u = static_cast<std::uint32_t>(bits);
    float x;
    std::memcpy(&x, &u, sizeof x);
    if (normal(x) && differs(x, bits, count)) ++count;
  }
  return count;
}

// Returns the number of `count` random doubles (finite, not zero) from `seed` whose texts
// differ.
std::uint64_t differing_doubles(std::uint64_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uint64_t differ = 0;
  for (std::uint64_t i = 0; i < count;) {
    // Every other one with a magnitude from 2^-17 to 2^75 (about 1e-5 to 4e22): where
    // std::to_chars writes fixed notation, and whole numbers beyond 2^53 with their own digits.
    std::uint64_t bits = random();
    if (i % 2)
      bits = (bits & 0x800fffffffffffffull) | (std::uint64_t{1006 + (bits >> 52) % 92} << 52);
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x) || x == 0) continue;
    ++i;
    if (differs(x, bits, differ)) ++differ;
  }
  return differ;
}

// Returns the channels of a channels.csv after time_s (finite, not zero).
std::vector<double> channel_numbers(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<double> numbers;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (bool first = true; std::getline(row, cell, ','); first = false) {
      const double x = std::stod(cell);
      if (!first && x != 0 && std::isfinite(x)) numbers.push_back(x);
    }
  }
  return numbers;
}

// Returns the best time (ns a number) of writing `numbers` with each of two writers, over 7
// rounds that alternate them (so that a drift of the machine's speed falls on both).
template <class Float, class A, class B>
std::pair<double, double> ns_per_number(const std::vector<Float>& numbers, std::vector<char>& text,
                                        A a, B b) {
  const auto seconds = [&](auto write) {
    const auto start = std::chrono::steady_clock::now();
    char* p = text.data();
    for (const Float x : numbers) {
      p = write(x, p);
      *p++ = ',';
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double best_a = 1e30, best_b = 1e30;
  for (int round = 0; round < 7; ++round) {
    best_a = std::min(best_a, seconds(a));
    best_b = std::min(best_b, seconds(b));
  }
  const double n = static_cast<double>(numbers.size());
  return {1e9 * best_a / n, 1e9 * best_b / n};
}

// Prints the times (ns a number) of writing `numbers` (`kind`, from `source`) both ways.
template <class Float>
void print_times(const std::vector<Float>& numbers, std::vector<char>& text, const char* kind,
                 const char* source) {
  const auto [mine, standard] = ns_per_number(
      numbers, text, [](Float x, char* p) { return ours(x, p); },
      [](Float x, char* p) { return std::to_chars(p, p + 64, x).ptr; });
  std::printf(
      "%zu %s (%s), best of 7 alternating rounds: float_text %.1f ns, std::to_chars %.1f "
      "ns a number: %.2f\n",
      numbers.size(), kind, source, mine, standard, mine / standard);
}

}  // namespace

int main(int argc, char** argv) {
  const char* csv = nullptr;
  bool exhaustive = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-exhaustive") == 0)
      exhaustive = false;
    else
      csv = argv[i];
  }
  std::vector<double> doubles;
  if (csv) {
    doubles = channel_numbers(csv);
  } else {
    for (std::uint64_t bits = 0; bits <= 0xffffffffu; bits += 4099) {
      const std::uint32_t u = static_cast<std::uint32_t>(bits);
      float x;
      std::memcpy(&x, &u, sizeof x);
      if (normal(x)) doubles.push_back(x);
    }
  }
  std::vector<float> floats;
  for (const double x : doubles)
    if (normal(static_cast<float>(x))) floats.push_back(static_cast<float>(x));
  std::vector<char> text(doubles.size() * occsim::app::kFloat64TextRoom + 64);
  const char* source = csv ? csv : "every 4099th float";
  print_times(floats, text, "floats", source);
  print_times(doubles, text, "doubles", source);
  if (!exhaustive) return 0;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> threads;
  std::atomic<std::uint64_t> floats_differing{0}, doubles_differing{0};
  const std::uint64_t patterns = std::uint64_t{1} << 32, random_doubles = 1000000000;
  auto start = std::chrono::steady_clock::now();
  for (unsigned k = 0; k < cores; ++k)
    threads.emplace_back([&, k] {
      floats_differing += differing(patterns * k / cores, patterns * (k + 1) / cores);
    });
  for (std::thread& t : threads) t.join();
  threads.clear();
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  std::printf(
      "every float of a normal magnitude, both signs (%.0f s on %u cores): %llu texts "
      "differ from std::to_chars's\n",
      seconds_since(start), cores, static_cast<unsigned long long>(floats_differing.load()));
  start = std::chrono::steady_clock::now();
  for (unsigned k = 0; k < cores; ++k)
    threads.emplace_back(
        [&, k] { doubles_differing += differing_doubles(random_doubles / cores, 1000 + k); });
  for (std::thread& t : threads) t.join();
  std::printf(
      "%llu doubles at random, both signs (%.0f s on %u cores): %llu texts differ from "
      "std::to_chars's\n",
      static_cast<unsigned long long>(random_doubles / cores * cores), seconds_since(start), cores,
      static_cast<unsigned long long>(doubles_differing.load()));
  return floats_differing == 0 && doubles_differing == 0 ? 0 : 1;
}
