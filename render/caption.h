// Text captions drawn onto frames with stb_truetype and the DejaVu Sans font (Debian's
// fonts-dejavu-core), alpha-blended in dark grey.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace occsim::render {

// The font file captions use.
inline constexpr const char* kCaptionFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class Captioner {
 public:
  // Rasterizes the font's printable ASCII at pixel_height. Throws std::runtime_error naming the
  // font file if it cannot be read.
  explicit Captioner(float pixel_height, const std::string& font_path = kCaptionFont);
  // Draws text with its top-left corner at (x, y) pixels onto an RGBA8 image, top row first.
  void draw(std::vector<std::uint8_t>& rgba, int width, int height, int x, int y,
            const std::string& text) const;

 private:
  std::vector<unsigned char> atlas_;   // 8-bit coverage, atlas_size_ x atlas_size_
  std::vector<unsigned char> glyphs_;  // stbtt_bakedchar[96], kept opaque here
  int atlas_size_ = 512;
  float pixel_height_;
};

}  // namespace occsim::render
