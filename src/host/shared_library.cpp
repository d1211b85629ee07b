#include "host/shared_library.h"

#include <dlfcn.h>

#include "core/error.h"

namespace quatview {

SharedLibrary::SharedLibrary(const char* soname, const char* package) : soname_(soname) {
  handle_ = dlopen(soname, RTLD_LAZY | RTLD_LOCAL);
  if (!handle_) {
    const char* why = dlerror();
    throw SystemError("cannot load " + soname_ + " (Debian package " + package + "): " + (why ? why : "unknown"));
  }
}

void* SharedLibrary::symbol(const char* name) const { return dlsym(handle_, name); }

void* SharedLibrary::requiredSymbol(const char* name) const {
  if (void* found = symbol(name)) return found;
  throw SystemError(soname_ + " has no " + name);
}

}  // namespace quatview
