#define GL_GLEXT_PROTOTYPES 1
#include "render/gl_context.h"

#include <GL/osmesa.h>
// clang-format off
#include <GL/gl.h>
#include <GL/glext.h>
// clang-format on

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace occsim::render {
namespace {

// 4x multisampling: smooth silhouettes for print at about 15 ms per 1280x720 frame.
constexpr int kSamples = 4;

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
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0;
};

GlContext::GlContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  sanitize_gallium_driver();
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
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->context == nullptr)
    throw std::runtime_error("OSMesa could not create an OpenGL 4.5 core context");
  impl_->dummy.resize(4);
  if (!OSMesaMakeCurrent(impl_->context, impl_->dummy.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw std::runtime_error("OSMesa could not make its context current");
  Impl& g = *impl_;
  glGenRenderbuffers(1, &g.msaa_color);
  glBindRenderbuffer(GL_RENDERBUFFER, g.msaa_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &g.msaa_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, g.msaa_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &g.msaa_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.msaa_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.msaa_color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.msaa_depth);
  glGenRenderbuffers(1, &g.resolve_color);
  glBindRenderbuffer(GL_RENDERBUFFER, g.resolve_color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &g.resolve_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.resolve_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.resolve_color);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL framebuffer is incomplete");
}

GlContext::~GlContext() { OSMesaDestroyContext(impl_->context); }

void GlContext::begin_frame(float r, float g, float b) {
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->msaa_fbo);
  glViewport(0, 0, width_, height_);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_MULTISAMPLE);
  glClearColor(r, g, b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::vector<std::uint8_t> GlContext::end_frame() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, impl_->resolve_fbo);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->resolve_fbo);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width_) * height_ * 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  // OpenGL's rows run bottom-up; images run top-down.
  std::vector<std::uint8_t> top_down(bottom_up.size());
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::memcpy(&top_down[y * row], &bottom_up[(height_ - 1 - y) * row], row);
  return top_down;
}

}  // namespace occsim::render
