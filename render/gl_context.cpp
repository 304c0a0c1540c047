#include "render/gl_context.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/fxaa.h"
#include "render/gl_api.h"

namespace occsim::render {
namespace {

void sanitize_gallium_driver() {
  const char* driver = std::getenv("GALLIUM_DRIVER");
  if (driver != nullptr && std::strcmp(driver, "llvmpipe") != 0 &&
      std::strcmp(driver, "softpipe") != 0)
    unsetenv("GALLIUM_DRIVER");
}

}  // namespace

struct GlContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> dummy;  // OSMesa's own buffer; drawing goes to the framebuffers
  GLuint fbo = 0, colour = 0, depth = 0;
};

GlContext::GlContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  sanitize_gallium_driver();
  gl::load();
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  impl_->context = gl::OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->context == nullptr)
    throw std::runtime_error("OSMesa could not create an OpenGL 4.5 core context");
  impl_->dummy.resize(4);
  if (!gl::OSMesaMakeCurrent(impl_->context, impl_->dummy.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw std::runtime_error("OSMesa could not make its context current");
  Impl& g = *impl_;
  gl::GenRenderbuffers(1, &g.colour);
  gl::BindRenderbuffer(GL_RENDERBUFFER, g.colour);
  gl::RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl::GenRenderbuffers(1, &g.depth);
  gl::BindRenderbuffer(GL_RENDERBUFFER, g.depth);
  gl::RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  gl::GenFramebuffers(1, &g.fbo);
  gl::BindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.colour);
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.depth);
  if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL framebuffer is incomplete");
}

GlContext::~GlContext() { gl::OSMesaDestroyContext(impl_->context); }

void GlContext::begin_frame(float r, float g, float b) {
  gl::BindFramebuffer(GL_FRAMEBUFFER, impl_->fbo);
  gl::Viewport(0, 0, width_, height_);
  gl::Enable(GL_DEPTH_TEST);
  gl::ClearColor(r, g, b, 1.0f);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::vector<std::uint8_t> GlContext::end_frame() {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width_) * height_ * 4);
  gl::ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // OpenGL's rows run bottom-up; images run top-down.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_ / 2; ++y)
    std::swap_ranges(rgba.begin() + y * row, rgba.begin() + (y + 1) * row,
                     rgba.begin() + (height_ - 1 - y) * row);
  return fxaa(rgba, width_, height_);
}

}  // namespace occsim::render
