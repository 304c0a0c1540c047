#include "render/fxaa.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iterator>
#include <memory>

namespace occsim::render {
namespace {

constexpr float kEdgeThreshold = 1.0f / 8.0f;      // range relative to the local maximum
constexpr float kEdgeThresholdMin = 1.0f / 32.0f;  // and absolute, so dark noise is left alone
constexpr float kSubpixelQuality = 0.75f;
constexpr float kSearchSteps[] = {1, 1, 1, 1, 1, 1.5f, 2, 2, 2, 2, 4, 8};

// A frame's rows in top-down order whichever way they are stored.
class RowsTopDown {
 public:
  RowsTopDown(const std::vector<std::uint8_t>& rgba, int width, int height, bool bottom_up)
      : rgba_(rgba), width_(width), height_(height), bottom_up_(bottom_up) {}
  // Returns the first byte of row y (0: the top).
  const std::uint8_t* operator()(int y) const {
    const int stored = bottom_up_ ? height_ - 1 - y : y;
    return &rgba_[static_cast<std::size_t>(stored) * width_ * 4];
  }

 private:
  const std::vector<std::uint8_t>& rgba_;
  int width_, height_;
  bool bottom_up_;
};

// Luma of every pixel, 0..1, with a one-pixel border repeating the edge pixels, so that
// neighbours need no bounds checks.
class LumaGrid {
 public:
  // `image` is the frame in top-down order: its row y.
  LumaGrid(const RowsTopDown& image, int width, int height)
      : stride_(static_cast<std::size_t>(width) + 2),
        // Every entry is written below: no zeroing first (a 3.7 MB clear at 1280x720).
        l_(new float[stride_ * (static_cast<std::size_t>(height) + 2)]) {
    for (int y = 0; y < height; ++y) {
      const std::uint8_t* p = image(y);
      float* row = &l_[(static_cast<std::size_t>(y) + 1) * stride_];
      for (int x = 0; x < width; ++x)
        row[x + 1] = (0.299f / 255) * p[4 * x] + (0.587f / 255) * p[4 * x + 1] +
                     (0.114f / 255) * p[4 * x + 2];
      row[0] = row[1];
      row[width + 1] = row[width];
    }
    std::copy_n(&l_[stride_], stride_, l_.get());
    std::copy_n(&l_[static_cast<std::size_t>(height) * stride_], stride_,
                &l_[(static_cast<std::size_t>(height) + 1) * stride_]);
  }
  // Returns the luma of pixel (x, y), x in -1..width, y in -1..height.
  float at(int x, int y) const {
    return l_[static_cast<std::size_t>(y + 1) * stride_ + static_cast<std::size_t>(x + 1)];
  }
  // Returns a pointer to pixel (0, y)'s luma; indices -1..width are valid.
  const float* row(int y) const { return &l_[static_cast<std::size_t>(y + 1) * stride_ + 1]; }

 private:
  std::size_t stride_;
  std::unique_ptr<float[]> l_;
};

// A place on the edge's line, `along` pixels from the pixel: the whole pixel at or before it,
// k = floor(along), and the fraction t = along - k beyond it.
struct Along {
  int k;
  float t;
};

// Returns the place `along` pixels away (computed once per search step, not per pixel).
Along along_at(float along) {
  const float a = std::floor(along);
  return {static_cast<int>(a), along - a};
}

// The search's places both ways: the running sums of kSearchSteps (1, 2, 3, 4, 5, 6.5, 8.5, ...),
// toward positive and negative x or y.
struct SearchPlaces {
  std::array<float, std::size(kSearchSteps)> distance{};
  std::array<Along, std::size(kSearchSteps)> positive{}, negative{};
};

const SearchPlaces& search_places() {
  static const SearchPlaces places = [] {
    SearchPlaces p;
    float d = 0;
    for (std::size_t i = 0; i < std::size(kSearchSteps); ++i) {
      d += kSearchSteps[i];
      p.distance[i] = d;
      p.positive[i] = along_at(d);
      p.negative[i] = along_at(-d);
    }
    return p;
  }();
  return places;
}

// Returns the luma at the place `p` from (x, y) along the edge, on the line midway between
// the pixel's row (or column) and the other side's, clamped to the frame.
float mid_luma(const LumaGrid& l, int x, int y, int width, int height, bool horizontal, int side,
               Along p) {
  // The search steps are whole pixels but 1.5: half-pixel positions interpolate linearly.
  auto at = [&](int k) {
    if (horizontal) {
      const int xx = std::clamp(x + k, 0, width - 1);
      return 0.5f * (l.at(xx, y) + l.at(xx, std::clamp(y + side, 0, height - 1)));
    }
    const int yy = std::clamp(y + k, 0, height - 1);
    return 0.5f * (l.at(x, yy) + l.at(std::clamp(x + side, 0, width - 1), yy));
  };
  return p.t == 0 ? at(p.k) : (1 - p.t) * at(p.k) + p.t * at(p.k + 1);
}

// Returns the fraction (0..1) by which pixel (x, y) blends toward its neighbour across the
// edge, and that neighbour's side (-1 or +1 in y for a horizontal edge, in x for a vertical
// one) and orientation.
struct Blend {
  float amount = 0;
  bool horizontal = true;
  int side = 1;
};

Blend edge_blend(const LumaGrid& l, int x, int y, int width, int height) {
  const float m = l.at(x, y), n = l.at(x, y - 1), s = l.at(x, y + 1), w = l.at(x - 1, y),
              e = l.at(x + 1, y);
  const float nw = l.at(x - 1, y - 1), ne = l.at(x + 1, y - 1), sw = l.at(x - 1, y + 1),
              se = l.at(x + 1, y + 1);
  const float lo = std::min({m, n, s, w, e}), hi = std::max({m, n, s, w, e});
  const float range = hi - lo;
  // A horizontal edge varies most across rows: compare the second differences.
  const float across_rows = std::abs(nw - 2 * w + sw) + 2 * std::abs(n - 2 * m + s) +
                            std::abs(ne - 2 * e + se);
  const float across_columns = std::abs(nw - 2 * n + ne) + 2 * std::abs(w - 2 * m + e) +
                               std::abs(sw - 2 * s + se);
  Blend b;
  b.horizontal = across_rows >= across_columns;
  const float before = b.horizontal ? n : w, after = b.horizontal ? s : e;
  const bool before_steeper = std::abs(before - m) >= std::abs(after - m);
  b.side = before_steeper ? -1 : 1;
  const float gradient_quarter = 0.25f * std::max(std::abs(before - m), std::abs(after - m));
  const float local_average = 0.5f * (m + (before_steeper ? before : after));
  // Follow the edge both ways to where the mid-line luma leaves the local average.
  const SearchPlaces& places = search_places();
  float end_neg = 0, end_pos = 0, d_neg = 0, d_pos = 0;
  bool done_neg = false, done_pos = false;
  for (std::size_t i = 0; i < places.distance.size(); ++i) {
    if (!done_neg) {
      d_neg = places.distance[i];
      end_neg = mid_luma(l, x, y, width, height, b.horizontal, b.side, places.negative[i]) -
                local_average;
      done_neg = std::abs(end_neg) >= gradient_quarter;
    }
    if (!done_pos) {
      d_pos = places.distance[i];
      end_pos = mid_luma(l, x, y, width, height, b.horizontal, b.side, places.positive[i]) -
                local_average;
      done_pos = std::abs(end_pos) >= gradient_quarter;
    }
    if (done_neg && done_pos) break;
  }
  const bool nearer_neg = d_neg < d_pos;
  const float span_offset = 0.5f - std::min(d_neg, d_pos) / (d_neg + d_pos);
  // Blend only toward the end where the luma varies as it does from the centre to the
  // average: that end is the step the pixel belongs to.
  const bool centre_below = m < local_average;
  const bool varies_alike = ((nearer_neg ? end_neg : end_pos) < 0) != centre_below;
  const float edge_amount = varies_alike ? span_offset : 0;
  const float mean = (2 * (n + s + w + e) + nw + ne + sw + se) / 12;
  const float sub = std::clamp(std::abs(mean - m) / range, 0.0f, 1.0f);
  const float smooth = (3 - 2 * sub) * sub * sub;
  b.amount = std::max(edge_amount, smooth * smooth * kSubpixelQuality);
  return b;
}

}  // namespace

std::vector<std::uint8_t> fxaa(const std::vector<std::uint8_t>& rgba, int width, int height,
                               bool bottom_up) {
  const RowsTopDown image(rgba, width, height, bottom_up);
  const LumaGrid l(image, width, height);
  // The frame, top row first, to blend in place.
  std::vector<std::uint8_t> out(rgba.size());
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(&out[static_cast<std::size_t>(y) * row_bytes], image(y), row_bytes);
  std::vector<std::uint8_t> edge(static_cast<std::size_t>(width));
  for (int y = 0; y < height; ++y) {
    const float* up = l.row(y - 1);
    const float* row = l.row(y);
    const float* down = l.row(y + 1);
    // The contrast test first, over the whole row without branches (vectorised).
    for (int x = 0; x < width; ++x) {
      const float lo = std::min(std::min(std::min(row[x], up[x]), std::min(down[x], row[x - 1])),
                                row[x + 1]);
      const float hi = std::max(std::max(std::max(row[x], up[x]), std::max(down[x], row[x - 1])),
                                row[x + 1]);
      edge[x] = hi - lo >= std::max(kEdgeThresholdMin, hi * kEdgeThreshold);
    }
    // Few pixels are on an edge: find each with memchr rather than testing every byte.
    const std::uint8_t* const first = edge.data();
    for (const void* at = std::memchr(first, 1, edge.size()); at != nullptr;
         at = std::memchr(static_cast<const std::uint8_t*>(at) + 1, 1,
                          edge.size() - (static_cast<const std::uint8_t*>(at) + 1 - first))) {
      const int x = static_cast<int>(static_cast<const std::uint8_t*>(at) - first);
      const Blend b = edge_blend(l, x, y, width, height);
      const int ox = b.horizontal ? x : std::clamp(x + b.side, 0, width - 1);
      const int oy = b.horizontal ? std::clamp(y + b.side, 0, height - 1) : y;
      const std::uint8_t* p = image(y) + static_cast<std::size_t>(x) * 4;
      const std::uint8_t* q = image(oy) + static_cast<std::size_t>(ox) * 4;
      std::uint8_t* o = &out[(static_cast<std::size_t>(y) * width + x) * 4];
      for (int c = 0; c < 3; ++c)
        o[c] = static_cast<std::uint8_t>((1 - b.amount) * p[c] + b.amount * q[c] + 0.5f);
    }
  }
  return out;
}

}  // namespace occsim::render
