// An off-screen OpenGL 4.5 core context (OSMesa, llvmpipe): no display, no X server. Frames are
// drawn into a framebuffer, read back top row first as RGBA8 and anti-aliased by FXAA
// (render/fxaa.h).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace occsim::render {

class GlContext {
 public:
  // Creates the context and framebuffers for width x height pixels. Throws std::runtime_error
  // if OSMesa cannot create a GL 4.5 core context. A GALLIUM_DRIVER other than llvmpipe or
  // softpipe (which would crash Mesa) is removed from the environment first.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds the framebuffer (colour and depth) and clears it to the colour (RGB 0..1).
  void begin_frame(float r, float g, float b);
  // Keeps a copy of what has been drawn since begin_frame, colour and depth: the backdrop.
  void keep_backdrop();
  // Binds the framebuffer and fills it with the backdrop kept last (colour and depth), instead
  // of clearing it: what is drawn next lies in front of it or behind it as if drawn after it.
  void begin_frame_on_backdrop();
  // Returns the frame drawn since begin_frame, anti-aliased, rows top to bottom, RGBA8.
  std::vector<std::uint8_t> end_frame();
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace occsim::render
