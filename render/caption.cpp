#include "render/caption.h"

#include <stb/stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace occsim::render {
namespace {

constexpr int kFirstChar = 32;
constexpr int kCharCount = 96;
constexpr std::uint8_t kInk[3] = {40, 44, 52};

}  // namespace

Captioner::Captioner(float pixel_height, const std::string& font_path)
    : pixel_height_(pixel_height) {
  std::ifstream in(font_path, std::ios::binary);
  if (!in)
    throw std::runtime_error(font_path +
                             ": cannot be read (the caption font; install fonts-dejavu-core)");
  const std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  atlas_.assign(static_cast<std::size_t>(atlas_size_) * atlas_size_, 0);
  glyphs_.resize(sizeof(stbtt_bakedchar) * kCharCount);
  if (stbtt_BakeFontBitmap(ttf.data(), 0, pixel_height, atlas_.data(), atlas_size_, atlas_size_,
                           kFirstChar, kCharCount,
                           reinterpret_cast<stbtt_bakedchar*>(glyphs_.data())) <= 0)
    throw std::runtime_error(font_path + ": the glyphs do not fit the caption atlas");
}

void Captioner::draw(std::vector<std::uint8_t>& rgba, int width, int height, int x, int y,
                     const std::string& text) const {
  float pen_x = static_cast<float>(x);
  float pen_y = static_cast<float>(y) + pixel_height_ * 0.8f;  // baseline below the top
  const auto* glyphs = reinterpret_cast<const stbtt_bakedchar*>(glyphs_.data());
  for (char ch : text) {
    const int c = static_cast<unsigned char>(ch);
    if (c < kFirstChar || c >= kFirstChar + kCharCount) continue;
    stbtt_aligned_quad q;
    stbtt_GetBakedQuad(glyphs, atlas_size_, atlas_size_, c - kFirstChar, &pen_x, &pen_y, &q, 1);
    const int x0 = static_cast<int>(q.x0), y0 = static_cast<int>(q.y0);
    const int u0 = static_cast<int>(q.s0 * static_cast<float>(atlas_size_));
    const int v0 = static_cast<int>(q.t0 * static_cast<float>(atlas_size_));
    const int w = static_cast<int>(q.x1) - x0, h = static_cast<int>(q.y1) - y0;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const int px = x0 + i, py = y0 + j;
        if (px < 0 || py < 0 || px >= width || py >= height) continue;
        const float a = static_cast<float>(atlas_[(v0 + j) * atlas_size_ + u0 + i]) / 255.0f;
        std::uint8_t* p = &rgba[(static_cast<std::size_t>(py) * width + px) * 4];
        for (int k = 0; k < 3; ++k)
          p[k] = static_cast<std::uint8_t>(std::lround((1 - a) * p[k] + a * kInk[k]));
      }
  }
}

}  // namespace occsim::render
