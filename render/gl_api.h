// The OpenGL 4.5 core and OSMesa entry points occsim draws with, loaded at run time from Mesa's
// libOSMesa.so.8 (dlopen, then dlsym: OSMesa exports every GL function it implements). Linking
// OSMesa instead loads Mesa and LLVM into every occsim process, drawing or not: 80 ms at start
// on the 2-core machine, more than the rest of a run's outputs.
//
// gl::Name is glName (the pointer has the prototype of the header's declaration); the constants
// stay GL_... from <GL/gl.h> and <GL/glext.h>.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// clang-format off
#include <GL/gl.h>
#include <GL/glext.h>
// clang-format on

namespace occsim::render::gl {

// X(name) for every function used: glName, or OSMesaName for the OSMesa ones.
// clang-format off
#define OCCSIM_GL_FUNCTIONS(X)                                                                   \
  X(AttachShader) X(BindBuffer) X(BindFramebuffer) X(BindRenderbuffer) X(BindVertexArray)        \
  X(BlitFramebuffer) X(BufferData) X(CheckFramebufferStatus) X(Clear) X(ClearColor)              \
  X(CompileShader) X(CreateProgram) X(CreateShader) X(DrawElements) X(Enable)                    \
  X(EnableVertexAttribArray) X(FramebufferRenderbuffer) X(GenBuffers) X(GenFramebuffers)         \
  X(GenRenderbuffers) X(GenVertexArrays) X(GetProgramiv) X(GetShaderInfoLog) X(GetShaderiv)      \
  X(GetUniformLocation) X(LinkProgram) X(ReadPixels) X(RenderbufferStorage) X(ShaderSource)      \
  X(Uniform3fv) X(UniformMatrix4fv) X(UseProgram) X(VertexAttribPointer) X(Viewport)
// clang-format on
#define OCCSIM_OSMESA_FUNCTIONS(X) X(CreateContextAttribs) X(DestroyContext) X(MakeCurrent)

#define OCCSIM_GL_POINTER(name) inline decltype(&::gl##name) name = nullptr;
OCCSIM_GL_FUNCTIONS(OCCSIM_GL_POINTER)
#undef OCCSIM_GL_POINTER
#define OCCSIM_OSMESA_POINTER(name) inline decltype(&::OSMesa##name) OSMesa##name = nullptr;
OCCSIM_OSMESA_FUNCTIONS(OCCSIM_OSMESA_POINTER)
#undef OCCSIM_OSMESA_POINTER

// Loads libOSMesa.so.8 and every entry point above, once per process (thread-safe); throws
// std::runtime_error naming the library or the missing function.
void load();

}  // namespace occsim::render::gl
