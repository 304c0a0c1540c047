// Shared libraries loaded at run time (dlopen) and kept for the rest of the process. Every library
// a program links is loaded and relocated when the process starts, used or not; the parts of
// occsim whose libraries are slow to load are loaded only by the runs that use them: OSMesa with
// Mesa and LLVM (80 ms, render/gl_api.h), assimp (4 ms: 44,000 relocations, render/assimp_module.h)
// and OpenMPI (3 ms, app/sweep_mpi.h), against a whole frontal_belted run of 110 ms.
#pragma once

#include <string>

namespace occsim::io {

class SharedLibrary {
 public:
  // Loads the library at `path` (or a name the dynamic loader looks up); throws
  // std::runtime_error with the loader's reason and `advice` (how to get it). `global`: its
  // symbols serve the libraries it loads in turn (OpenMPI's components need libmpi's).
  SharedLibrary(std::string path, bool global, const std::string& advice);
  // Returns the address of the named symbol; throws std::runtime_error naming the library and
  // the symbol if it has none.
  void* symbol(const std::string& name) const;
  // Returns the named function as a pointer of type F*.
  template <class F>
  F* function(const std::string& name) const {
    return reinterpret_cast<F*>(symbol(name));
  }

 private:
  std::string path_;
  void* handle_ = nullptr;  // never closed: what it defines may be in use until the process ends
};

}  // namespace occsim::io
