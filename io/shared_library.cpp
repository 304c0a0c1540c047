#include "io/shared_library.h"

#include <dlfcn.h>

#include <stdexcept>

namespace occsim::io {

SharedLibrary::SharedLibrary(std::string path, bool global, const std::string& advice)
    : path_(std::move(path)),
      handle_(::dlopen(path_.c_str(), RTLD_NOW | (global ? RTLD_GLOBAL : RTLD_LOCAL))) {
  if (handle_ == nullptr)
    throw std::runtime_error("cannot load " + path_ + ": " + ::dlerror() + " (" + advice + ")");
}

void* SharedLibrary::symbol(const std::string& name) const {
  void* address = ::dlsym(handle_, name.c_str());
  if (address == nullptr) throw std::runtime_error(path_ + " lacks " + name);
  return address;
}

}  // namespace occsim::io
