#include "render/gl_api.h"

#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace occsim::render::gl {
namespace {

constexpr const char* kLibrary = "libOSMesa.so.8";

template <typename Pointer>
void resolve(void* library, Pointer& pointer, const std::string& name) {
  pointer = reinterpret_cast<Pointer>(::dlsym(library, name.c_str()));
  if (pointer == nullptr)
    throw std::runtime_error(std::string(kLibrary) + " lacks " + name + " (Mesa 22 has it)");
}

void load_once() {
  // Kept loaded for the rest of the process: contexts may be made at any time.
  void* library = ::dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr)
    throw std::runtime_error(std::string("cannot load ") + kLibrary + ": " + ::dlerror() +
                             " (apt-get install libosmesa6)");
#define OCCSIM_RESOLVE_GL(name) resolve(library, name, "gl" #name);
  OCCSIM_GL_FUNCTIONS(OCCSIM_RESOLVE_GL)
#undef OCCSIM_RESOLVE_GL
#define OCCSIM_RESOLVE_OSMESA(name) resolve(library, OSMesa##name, "OSMesa" #name);
  OCCSIM_OSMESA_FUNCTIONS(OCCSIM_RESOLVE_OSMESA)
#undef OCCSIM_RESOLVE_OSMESA
}

}  // namespace

void load() {
  static std::once_flag once;
  std::call_once(once, load_once);
}

}  // namespace occsim::render::gl
