#include "render/gl_context.h"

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
  GLuint backdrop_fbo = 0, backdrop_colour = 0, backdrop_depth = 0;
};

namespace {

// Returns a complete framebuffer of an RGBA8 colour and a 24-bit depth renderbuffer of
// width x height, which it creates; throws std::runtime_error if OpenGL finds it incomplete.
GLuint make_framebuffer(int width, int height, GLuint& colour, GLuint& depth) {
  gl::GenRenderbuffers(1, &colour);
  gl::BindRenderbuffer(GL_RENDERBUFFER, colour);
  gl::RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl::GenRenderbuffers(1, &depth);
  gl::BindRenderbuffer(GL_RENDERBUFFER, depth);
  gl::RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  GLuint fbo = 0;
  gl::GenFramebuffers(1, &fbo);
  gl::BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL framebuffer is incomplete");
  return fbo;
}

// Copies colour and depth, pixel for pixel, from framebuffer `from` to `to`, and leaves `to`
// bound for drawing and reading.
void copy_framebuffer(GLuint from, GLuint to, int width, int height) {
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, from);
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  gl::BlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  gl::BindFramebuffer(GL_FRAMEBUFFER, to);
}

}  // namespace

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
  g.fbo = make_framebuffer(width, height, g.colour, g.depth);
}

GlContext::~GlContext() { gl::OSMesaDestroyContext(impl_->context); }

void GlContext::begin_frame(float r, float g, float b) {
  gl::BindFramebuffer(GL_FRAMEBUFFER, impl_->fbo);
  gl::Viewport(0, 0, width_, height_);
  gl::Enable(GL_DEPTH_TEST);
  gl::ClearColor(r, g, b, 1.0f);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void GlContext::keep_backdrop() {
  Impl& g = *impl_;
  // Made at the first backdrop: frames that keep none (a camera following the body) need none.
  if (g.backdrop_fbo == 0)
    g.backdrop_fbo = make_framebuffer(width_, height_, g.backdrop_colour, g.backdrop_depth);
  copy_framebuffer(g.fbo, g.backdrop_fbo, width_, height_);
  gl::BindFramebuffer(GL_FRAMEBUFFER, g.fbo);
}

void GlContext::begin_frame_on_backdrop() {
  copy_framebuffer(impl_->backdrop_fbo, impl_->fbo, width_, height_);
  gl::Viewport(0, 0, width_, height_);
  gl::Enable(GL_DEPTH_TEST);
}

std::vector<std::uint8_t> GlContext::end_frame() {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width_) * height_ * 4);
  gl::ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // OpenGL's rows run bottom-up; images run top-down: FXAA turns them as it copies them.
  return fxaa(rgba, width_, height_, true);
}

}  // namespace occsim::render
