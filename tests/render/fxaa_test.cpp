// FXAA against the exact anti-aliased image of a half-plane: each pixel's covered fraction.
#include "render/fxaa.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

namespace occsim {
namespace {

constexpr int kSize = 64;

// A white half-plane y < slope * (x - 32) + 32 on black, sampled at pixel centres (aliased), or
// as each pixel's exact covered fraction (the ideal anti-aliased image), 32 x 32 subsamples.
std::vector<std::uint8_t> half_plane(double slope, bool exact) {
  std::vector<std::uint8_t> rgba(kSize * kSize * 4, 255);
  const int n = exact ? 32 : 1;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      int inside = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double px = x + (i + 0.5) / n, py = y + (j + 0.5) / n;
          inside += py < slope * (px - 32) + 32;
        }
      const auto v = static_cast<std::uint8_t>(std::lround(255.0 * inside / (n * n)));
      for (int c = 0; c < 3; ++c) rgba[(y * kSize + x) * 4 + c] = v;
    }
  return rgba;
}

// Returns the root-mean-square difference of the red channels over pixels away from the frame
// border (where the half-plane's edge is cut off), in levels of 255.
double rms(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double sum = 0;
  int count = 0;
  for (int y = 8; y < kSize - 8; ++y)
    for (int x = 8; x < kSize - 8; ++x, ++count) {
      const double d = a[(y * kSize + x) * 4] - b[(y * kSize + x) * 4];
      sum += d * d;
    }
  return std::sqrt(sum / count);
}

TEST_CASE("FXAA leaves a flat frame untouched, pixel for pixel") {
  std::vector<std::uint8_t> rgba(kSize * kSize * 4);
  for (std::size_t i = 0; i < rgba.size(); ++i)
    rgba[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 255 : 90);
  CHECK(render::fxaa(rgba, kSize, kSize) == rgba);
}

TEST_CASE("FXAA brings a stair-stepped edge closer to its exact pixel coverage") {
  // Shallow and steep edges, whose long stair steps alias worst, and a 45 degree one.
  for (double slope : {0.2, 0.45, 1.0, 2.5, -0.3}) {
    CAPTURE(slope);
    const std::vector<std::uint8_t> aliased = half_plane(slope, false);
    const std::vector<std::uint8_t> exact = half_plane(slope, true);
    const std::vector<std::uint8_t> smoothed = render::fxaa(aliased, kSize, kSize);
    const double before = rms(aliased, exact), after = rms(smoothed, exact);
    CAPTURE(before);
    CAPTURE(after);
    // Edges with stair steps of 2 pixels or more become ramps: measured a 57-69 % reduction
    // of the error; a 45 degree edge has 1-pixel steps, nothing to follow, and only the
    // sub-pixel term acts on it: measured 19 %, as FXAA's published behaviour leads to expect.
    const bool diagonal = std::abs(std::abs(slope) - 1) < 0.2;
    CHECK(after < (diagonal ? 0.9 : 0.5) * before);
    // It acts on edges only: a pixel more than two pixels from the edge has diagonal
    // neighbours (at most sqrt 2 pixels nearer) all of its own colour and stays unchanged.
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const double distance = std::abs(y + 0.5 - slope * (x + 0.5 - 32) - 32) /
                                std::sqrt(1 + slope * slope);
        if (distance > 2) CHECK(smoothed[(y * kSize + x) * 4] == aliased[(y * kSize + x) * 4]);
      }
  }
}

TEST_CASE("FXAA of a frame stored bottom-up is FXAA of the frame turned top-down") {
  // An edge that is neither vertical nor symmetric under a flip, so that the rows' order matters.
  const std::vector<std::uint8_t> top_down = half_plane(0.45, false);
  std::vector<std::uint8_t> bottom_up(top_down.size());
  const std::size_t row = kSize * 4;
  for (int y = 0; y < kSize; ++y)
    std::copy_n(&top_down[y * row], row, &bottom_up[(kSize - 1 - y) * row]);
  const std::vector<std::uint8_t> expected = render::fxaa(top_down, kSize, kSize);
  CHECK(expected != top_down);
  CHECK(render::fxaa(bottom_up, kSize, kSize, true) == expected);
}

}  // namespace
}  // namespace occsim
