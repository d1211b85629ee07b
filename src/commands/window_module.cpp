#include "commands/window_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "commands/resources.h"
#include "core/error.h"

namespace quatview {

int runViewModule(const ViewOptions& options) {
  constexpr const char* kName = "quatview-window.so";
  const std::string directory = executableDirectory();
  if (directory.empty()) throw SystemError("cannot find the quatview executable (/proc/self/exe)");
  const std::filesystem::path folder = directory;
  std::error_code error;
  const std::vector<std::filesystem::path> candidates = {folder / kName,
                                                         folder.parent_path() / "lib" / "quatview" / kName};
  for (const std::filesystem::path& path : candidates) {
    if (!std::filesystem::exists(path, error)) continue;
    // Every symbol now: a module that does not fit this executable fails here, not halfway through a session.
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) throw SystemError("cannot load the window module " + path.string() + ": " + dlerror());
    const auto entry = reinterpret_cast<WindowModuleEntry>(dlsym(module, kWindowModuleEntry));
    if (!entry) throw SystemError("the window module " + path.string() + " has no " + kWindowModuleEntry);
    return entry(&options);  // never unloaded: GLFW and Mesa keep state until exit
  }
  throw SystemError("the window module is missing: no " + candidates[0].string() + " or " + candidates[1].string() +
                    " (`quatview render` works without it)");
}

}  // namespace quatview
