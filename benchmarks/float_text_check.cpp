// app/float_text.h against std::to_chars: (1) the text of every float of a normal magnitude
// (FLT_MIN to FLT_MAX, both signs: 4.26e9), compared byte for byte on every core (a few minutes
// on 2 cores); (2) the time a number takes each way, over the numbers of a channels.csv if one
// is given (the mix of magnitudes and digits a run has), else over a spread of all floats.
// Prints the figures; exits 1 if any text differs.
//   build/benchmarks/float_text_check [CHANNELS_CSV] [--no-exhaustive]
#include <atomic>
#include <cfloat>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/float_text.h"

namespace {

bool normal(float x) { return std::abs(x) >= FLT_MIN && std::abs(x) <= FLT_MAX; }

// Returns the number of floats with bit patterns in [first, last) whose texts differ, printing
// the first few.
std::uint64_t differing(std::uint64_t first, std::uint64_t last) {
  std::uint64_t count = 0;
  char a[64], b[occsim::app::kFloat32TextRoom];
  for (std::uint64_t bits = first; bits < last; ++bits) {
    const std::uint32_t u = static_cast<std::uint32_t>(bits);
    float x;
    std::memcpy(&x, &u, sizeof x);
    if (!normal(x)) continue;
    const char* end_a = std::to_chars(a, a + sizeof a, x).ptr;
    const char* end_b = occsim::app::write_float32_text(x, b);
    if (end_a - a != end_b - b || std::memcmp(a, b, static_cast<std::size_t>(end_a - a)) != 0) {
      if (count++ < 5)
        std::printf("differs at bits %08x: to_chars %.*s, float_text %.*s\n", u,
                    static_cast<int>(end_a - a), a, static_cast<int>(end_b - b), b);
    }
  }
  return count;
}

// Returns the channels of a channels.csv after time_s, each as channels.csv's float32 writes
// it (normal magnitudes only: the others are written as doubles).
std::vector<float> channel_numbers(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<float> numbers;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (bool first = true; std::getline(row, cell, ','); first = false) {
      const float x = static_cast<float>(std::stod(cell));
      if (!first && normal(x)) numbers.push_back(x);
    }
  }
  return numbers;
}

template <class Write>
double ns_per_number(const std::vector<float>& numbers, std::vector<char>& text, Write write) {
  double best = 1e30;
  for (int round = 0; round < 5; ++round) {
    const auto start = std::chrono::steady_clock::now();
    char* p = text.data();
    for (const float x : numbers) {
      p = write(x, p);
      *p++ = ',';
    }
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, s);
  }
  return 1e9 * best / static_cast<double>(numbers.size());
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
  std::vector<float> numbers;
  if (csv) {
    numbers = channel_numbers(csv);
  } else {
    for (std::uint64_t bits = 0; bits <= 0xffffffffu; bits += 4099) {
      const std::uint32_t u = static_cast<std::uint32_t>(bits);
      float x;
      std::memcpy(&x, &u, sizeof x);
      if (normal(x)) numbers.push_back(x);
    }
  }
  std::vector<char> text(numbers.size() * occsim::app::kFloat32TextRoom + 64);
  const double ours = ns_per_number(
      numbers, text, [](float x, char* p) { return occsim::app::write_float32_text(x, p); });
  const double standard = ns_per_number(
      numbers, text, [](float x, char* p) { return std::to_chars(p, p + 64, x).ptr; });
  std::printf(
      "%zu numbers (%s), best of 5 rounds: float_text %.1f ns, std::to_chars %.1f ns a "
      "number: %.2f\n",
      numbers.size(), csv ? csv : "every 4099th float", ours, standard, ours / standard);
  if (!exhaustive) return 0;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> threads;
  std::atomic<std::uint64_t> total{0};
  const std::uint64_t patterns = std::uint64_t{1} << 32;
  const auto start = std::chrono::steady_clock::now();
  for (unsigned k = 0; k < cores; ++k)
    threads.emplace_back(
        [&, k] { total += differing(patterns * k / cores, patterns * (k + 1) / cores); });
  for (std::thread& t : threads) t.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "every float of a normal magnitude, both signs (%.0f s on %u cores): %llu texts "
      "differ from std::to_chars's\n",
      s, cores, static_cast<unsigned long long>(total.load()));
  return total == 0 ? 0 : 1;
}
