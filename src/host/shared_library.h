#pragma once
// A system library opened when a context is first made, not at start-up: the commands that draw
// nothing (info, validate, --help, --version) then never map libOSMesa and its LLVM (53 MiB and 0.08 s
// of every start: docs/PERFORMANCE.md, "Start-up without the GL libraries").
#include <string>

namespace quatview {

class SharedLibrary {
 public:
  // Throws SystemError naming the library and the Debian package that provides it. Never closed: Mesa
  // keeps threads and state until the process ends.
  SharedLibrary(const char* soname, const char* package);

  // The named function, or nullptr when the library has none.
  template <typename Function>
  Function find(const char* name) const {
    return reinterpret_cast<Function>(symbol(name));
  }
  // The named function; throws SystemError when the library has none (a library that does not fit).
  template <typename Function>
  Function get(const char* name) const {
    return reinterpret_cast<Function>(requiredSymbol(name));
  }

 private:
  void* symbol(const char* name) const;
  void* requiredSymbol(const char* name) const;

  void* handle_;
  std::string soname_;
};

}  // namespace quatview
