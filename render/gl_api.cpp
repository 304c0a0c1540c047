#include "render/gl_api.h"

#include <mutex>
#include <string>

#include "io/shared_library.h"

namespace occsim::render::gl {
namespace {

template <typename Pointer>
void resolve(const io::SharedLibrary& library, Pointer& pointer, const std::string& name) {
  pointer = reinterpret_cast<Pointer>(library.symbol(name));
}

void load_once() {
  // Kept loaded for the rest of the process: contexts may be made at any time.
  const io::SharedLibrary library("libOSMesa.so.8", false, "apt-get install libosmesa6");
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
